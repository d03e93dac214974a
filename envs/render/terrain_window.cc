#include "envs/render/terrain_window.h"

#include <algorithm>
#include <cmath>

namespace hmloco {

TerrainWindow::TerrainWindow(const RobotConfig& robot, const SimConfig& sim,
                             const TerrainMap& terrain, const TerrainWindowConfig& config)
    : terrain_(terrain), config_(config) {
  if (terrain.is_plane()) {
    model_ = BuildSceneModel(robot, sim, terrain);
    return;
  }
  dx_ = 2.0 * terrain.half_x() / (terrain.ncol() - 1);
  dy_ = 2.0 * terrain.half_y() / (terrain.nrow() - 1);
  const int want_col = static_cast<int>(std::lround(config.size_m / dx_)) + 1;
  const int want_row = static_cast<int>(std::lround(config.size_m / dy_)) + 1;
  model_ = BuildWindowSceneModel(robot, sim, terrain, want_row, want_col);
  geom_id_ = mj_name2id(model_.get(), mjOBJ_GEOM, "terrain");
  hfield_id_ = model_->geom_dataid[geom_id_];
  nrow_ = model_->hfield_nrow[hfield_id_];
  ncol_ = model_->hfield_ncol[hfield_id_];
}

bool TerrainWindow::Follow(double x, double y) {
  if (terrain_.is_plane()) return false;
  // Inside the current window by more than the margin: nothing to do.
  const double half_x = 0.5 * (ncol_ - 1) * dx_, half_y = 0.5 * (nrow_ - 1) * dy_;
  const double margin_x = std::min(config_.margin_m, 0.5 * half_x);
  const double margin_y = std::min(config_.margin_m, 0.5 * half_y);
  if (row0_ >= 0 && std::abs(x - center_.x()) < half_x - margin_x &&
      std::abs(y - center_.y()) < half_y - margin_y) {
    return false;
  }
  // The map cell under (x, y), the window centered on it and kept inside the map.
  const int c = static_cast<int>(std::lround((x + terrain_.half_x()) / dx_));
  const int r = static_cast<int>(std::lround((y + terrain_.half_y()) / dy_));
  const int col0 = std::clamp(c - (ncol_ - 1) / 2, 0, terrain_.ncol() - ncol_);
  const int row0 = std::clamp(r - (nrow_ - 1) / 2, 0, terrain_.nrow() - nrow_);
  if (col0 == col0_ && row0 == row0_) return false;  // clamped at the map's edge
  col0_ = col0;
  row0_ = row0;
  // The same normalization as the physics model's heightfield (scene.cc FillHeightfield).
  const double scale = 1.0 / HeightfieldElevation(terrain_), min = terrain_.min_height();
  const Eigen::MatrixXf& h = terrain_.heights();
  float* data = model_->hfield_data + model_->hfield_adr[hfield_id_];  // (nrow x ncol) row-major
  for (int i = 0; i < nrow_; ++i) {
    for (int j = 0; j < ncol_; ++j) {
      data[i * ncol_ + j] = static_cast<float>((h(row0 + i, col0 + j) - min) * scale);
    }
  }
  center_ = {-terrain_.half_x() + (col0 + 0.5 * (ncol_ - 1)) * dx_,
             -terrain_.half_y() + (row0 + 0.5 * (nrow_ - 1)) * dy_};
  return true;
}

void TerrainWindow::PlaceTerrainGeom(mjvScene* scene) const {
  if (geom_id_ < 0) return;
  for (int i = 0; i < scene->ngeom; ++i) {
    mjvGeom& g = scene->geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid == geom_id_) {
      g.pos[0] = static_cast<float>(center_.x());
      g.pos[1] = static_cast<float>(center_.y());
    }
  }
}

}  // namespace hmloco
