// Batched EDS inference for the environment's heightmap source: one model, E envs, each with
// its own GRU state and previous prediction. Step runs once per sensor frame (10 Hz); envs whose
// episode ended are reset first (their GRU state and previous prediction set to zero), so a
// reset env's output equals a fresh model's on the same input.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "perception/eds/eds_model.h"

namespace hmloco::eds {

class EdsInference {
 public:
  // Loads the model file (EdsModel::Load errors name it); all envs start reset.
  EdsInference(const std::string& model_file, int num_envs);
  // Takes an already built model (tests, benchmarks).
  EdsInference(std::unique_ptr<EdsModel> model, int num_envs);

  // depth (depth.raw_dim x E; 19200 for 1 x 120 x 160) and lidar (lidar.raw_dim x E; range
  // rows then mask rows with the mask channel) may be null for an unused modality; state
  // (state_dim x E); reset: E flags (non-zero = reset this env before the step) or empty.
  // Returns the heightmaps (num_points x E, metres, point order of heightmap_grid.h), valid
  // until the next Step. Allocates nothing after the first call.
  const Matrix& Step(const Matrix* depth, const Matrix* lidar, const Matrix& state,
                     std::span<const uint8_t> reset = {});

  void Reset(int env);  // zero one env's GRU state and previous prediction
  void ResetAll();

  // The last prediction (num_points x E), held between frames.
  const Matrix& heightmap() const { return prev_; }
  const Matrix& gru_state() const { return gru_state_; }  // (layers*hidden x E)
  const EdsConfig& config() const { return model_->config(); }
  EdsModel& model() { return *model_; }
  int num_envs() const { return static_cast<int>(prev_.cols()); }
  int num_points() const { return model_->num_points(); }

 private:
  std::unique_ptr<EdsModel> model_;
  Matrix gru_state_;  // (layers*hidden x E)
  Matrix prev_;       // (num_points x E) metres
};

}  // namespace hmloco::eds
