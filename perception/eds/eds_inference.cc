#include "perception/eds/eds_inference.h"

#include <stdexcept>
#include <utility>

namespace hmloco::eds {

EdsInference::EdsInference(const std::string& model_file, int num_envs)
    : EdsInference(EdsModel::Load(model_file), num_envs) {}

EdsInference::EdsInference(std::unique_ptr<EdsModel> model, int num_envs)
    : model_(std::move(model)) {
  if (num_envs <= 0) {
    throw std::invalid_argument("EdsInference: num_envs must be positive, got " +
                                std::to_string(num_envs));
  }
  gru_state_.setZero(model_->state_dim(), num_envs);
  prev_.setZero(model_->num_points(), num_envs);
}

const Matrix& EdsInference::Step(const Matrix* depth, const Matrix* lidar, const Matrix& state,
                                 std::span<const uint8_t> reset) {
  if (!reset.empty()) {
    if (static_cast<int>(reset.size()) != num_envs()) {
      throw std::invalid_argument("EdsInference::Step: reset has " + std::to_string(reset.size()) +
                                  " flags for " + std::to_string(num_envs()) + " envs");
    }
    for (int e = 0; e < num_envs(); ++e) {
      if (reset[e] != 0) Reset(e);
    }
  }
  return model_->Step(depth, lidar, state, &gru_state_, &prev_);
}

void EdsInference::Reset(int env) {
  gru_state_.col(env).setZero();
  prev_.col(env).setZero();
}

void EdsInference::ResetAll() {
  gru_state_.setZero();
  prev_.setZero();
}

}  // namespace hmloco::eds
