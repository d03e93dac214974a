// One video frame of a robot rollout: the scene seen by a follow camera, with the velocity
// arrows and up to two heightmap layers (envs/render/robot_overlay.h). What `hmloco render`
// draws; also the entry point for other code that wants to show heights in the scene, e.g.
// predicted against true heightmaps:
//
//   RolloutRenderer renderer(env.model(), env.spec().heightmap_grid,
//                            env.config().heightmap.base_offset, RolloutRenderConfig());
//   renderer.ResetCamera(env.state(0));
//   ... each control step:
//   const HeightmapLayer layers[] = {{predicted.col(0).data(), 0}, {truth.col(0).data(), 1}};
//   const auto& rgb = renderer.RenderFrame(env.data(0), env.state(0), layers, env.step_dt());
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <span>
#include <vector>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/render/follow_camera.h"
#include "envs/render/offscreen_renderer.h"
#include "envs/render/robot_overlay.h"
#include "envs/render/terrain_window.h"
#include "envs/robot_state.h"

namespace hmloco {

struct RolloutRenderConfig {
  RenderConfig render;
  FollowCameraConfig camera;
  RobotOverlayConfig overlay;
  bool draw_velocity = true;
};

// Heights of one heightmap (num_points values in the grid's order), drawn in color 0 or 1.
struct HeightmapLayer {
  const double* values = nullptr;
  int color = 0;
};

class RolloutRenderer {
 public:
  // `grid` and `base_offset` describe the heightmaps passed to RenderFrame (the env's
  // spec().heightmap_grid and config().heightmap.base_offset).
  RolloutRenderer(const mjModel* model, const HeightmapGrid& grid, double base_offset,
                  const RolloutRenderConfig& config);

  // Snaps the camera to the robot: call at the start and when an episode restarts.
  void ResetCamera(const RobotState& state);

  // Moves the camera dt seconds towards the robot, draws `data` with the overlays and returns the
  // frame, (height x width x 3) RGB, top row first; valid until the next call.
  const std::vector<unsigned char>& RenderFrame(const mjData* data, const RobotState& state,
                                                std::span<const HeightmapLayer> layers, double dt);

  // Draws `window`'s terrain instead of the whole map (the renderer must have been built with
  // window->model(); null: the model's own terrain). The window must outlive the renderer.
  void set_terrain_window(TerrainWindow* window) { window_ = window; }

  int width() const { return renderer_.width(); }
  int height() const { return renderer_.height(); }
  OffscreenRenderer& renderer() { return renderer_; }
  FollowCamera& camera() { return camera_; }

 private:
  RolloutRenderConfig config_;
  HeightmapGrid grid_;
  double base_offset_;
  OffscreenRenderer renderer_;
  FollowCamera camera_;
  TerrainWindow* window_ = nullptr;
  Eigen::Matrix3Xd points_;         // (3 x num_points) world positions of one layer
  std::vector<unsigned char> rgb_;  // (height x width x 3)
};

}  // namespace hmloco
