// Headless MuJoCo rendering: an OSMesa context, MuJoCo's render context (mjrContext) and an
// abstract scene (mjvScene), drawing into MuJoCo's offscreen framebuffer. Frames are read back
// top row first (OpenGL gives bottom row first). Each renderer owns its GL context, so one
// renderer per thread; two renderers on one thread take turns (each call makes its own current).
//
// Use: UpdateScene(data, camera) -> append overlay geoms to scene() (envs/render/overlay_geoms.h)
// -> Render() -> ReadPixels(rgb, depth).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "envs/render/osmesa_context.h"

namespace hmloco {

struct RenderConfig {
  int width = 640, height = 480;  // at most the model's <visual><global offwidth offheight>
  // Effects cost ~3x in llvmpipe (docs/design.md); depth-only users turn them off.
  bool shadows = true, reflections = true, skybox = true;
  // Geom groups drawn, bit g = group g. MuJoCo's default is groups 0-2: the terrain (0) and the
  // G1's visual geoms (1), not its collision geoms (3).
  unsigned geom_groups = 0b111;
  unsigned site_groups = 0b111;  // sites drawn, bit g = group g (depth users: 0)
  int max_geoms = 5000;          // model geoms + overlay geoms the scene can hold
  // llvmpipe rasterizer threads (LP_NUM_THREADS) if the user did not set them; 0 leaves Mesa's
  // default (one per core). Applies only before the process's first GL context.
  int rasterizer_threads = 0;
};

class OffscreenRenderer {
 public:
  // Throws std::invalid_argument when the size exceeds the model's offscreen buffer (MuJoCo
  // would silently crop) and std::runtime_error when no GL context can be created.
  OffscreenRenderer(const mjModel* model, const RenderConfig& config);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int width() const { return config_.width; }
  int height() const { return config_.height; }
  const mjModel* model() const { return model_; }

  // Rebuilds the scene of `data` seen from `camera` (any mjvCamera: free, tracking, or a model
  // camera via mjCAMERA_FIXED). Geoms appended to scene() afterwards are drawn by Render().
  // `data` is only read (MuJoCo uses its stack as scratch; do not step it concurrently).
  void UpdateScene(const mjData* data, mjvCamera* camera);
  mjvScene* scene() { return &scene_; }
  mjvOption* option() { return &option_; }

  // Draws the scene into the offscreen buffer.
  void Render();
  // Sends the model's heightfield `hfield_id` to the GL context again after its data changed
  // (MuJoCo uploads heightfields once, when the context is made).
  void UploadHeightfield(int hfield_id);
  // Reads the last Render(); either pointer may be null. Top row first.
  //   rgb   (height x width x 3) bytes
  //   depth (height x width) distance along the optical axis in metres; the far plane where
  //         nothing was hit.
  void ReadPixels(unsigned char* rgb, float* depth);

  // Near and far clip distances (m) of the last UpdateScene's camera.
  double near_plane() const { return scene_.camera[0].frustum_near; }
  double far_plane() const { return scene_.camera[0].frustum_far; }

 private:
  const mjModel* model_;
  RenderConfig config_;
  std::unique_ptr<OsMesaContext> gl_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> rgb_rows_;  // (height x width x 3) bottom row first
  std::vector<float> depth_rows_;        // (height x width) bottom row first, buffer z in [0, 1]
};

}  // namespace hmloco
