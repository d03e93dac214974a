#include "envs/render/rollout_renderer.h"

#include <stdexcept>
#include <string>

namespace hmloco {

RolloutRenderer::RolloutRenderer(const mjModel* model, const HeightmapGrid& grid,
                                 double base_offset, const RolloutRenderConfig& config)
    : config_(config),
      grid_(grid),
      base_offset_(base_offset),
      renderer_(model, config.render),
      camera_(config.camera),
      points_(3, grid.num_points()),
      rgb_(static_cast<size_t>(config.render.width) * config.render.height * 3) {}

void RolloutRenderer::ResetCamera(const RobotState& state) {
  camera_.Reset(state.base_pos_w, state.base_yaw);
}

const std::vector<unsigned char>& RolloutRenderer::RenderFrame(
    const mjData* data, const RobotState& state, std::span<const HeightmapLayer> layers,
    double dt) {
  camera_.Update(state.base_pos_w, state.base_yaw, dt);
  if (window_ && window_->Follow(state.base_pos_w.x(), state.base_pos_w.y())) {
    renderer_.UploadHeightfield(window_->hfield_id());
  }
  renderer_.UpdateScene(data, camera_.camera());
  mjvScene* scene = renderer_.scene();
  if (window_) window_->PlaceTerrainGeom(scene);
  if (config_.draw_velocity) AddVelocityArrows(scene, state, config_.overlay);
  for (const HeightmapLayer& layer : layers) {
    if (layer.values == nullptr) continue;
    if (layer.color < 0 || layer.color > 1) {
      throw std::invalid_argument("heightmap layer color must be 0 or 1, got " +
                                  std::to_string(layer.color));
    }
    HeightmapPointsWorld(grid_, base_offset_, state.base_pos_w, state.base_yaw, layer.values,
                         &points_);
    AddSpheres(scene, points_, config_.overlay.point_radius,
               config_.overlay.heightmap_rgba[layer.color]);
  }
  renderer_.Render();
  renderer_.ReadPixels(rgb_.data(), nullptr);
  return rgb_;
}

}  // namespace hmloco
