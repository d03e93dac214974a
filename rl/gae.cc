#include "rl/gae.h"

#include <cmath>
#include <stdexcept>

namespace hmloco::rl {

void ComputeGae(const Eigen::MatrixXf& rewards, const Eigen::MatrixXf& values,
                const Eigen::MatrixXf& dones, const Eigen::MatrixXf& time_outs,
                const Eigen::VectorXf& last_values, float gamma, float lambda,
                Eigen::MatrixXf* advantages, Eigen::MatrixXf* returns) {
  const Eigen::Index num_envs = rewards.rows();
  const Eigen::Index num_steps = rewards.cols();
  if (values.rows() != num_envs || values.cols() != num_steps || dones.rows() != num_envs ||
      dones.cols() != num_steps || time_outs.rows() != num_envs || time_outs.cols() != num_steps ||
      last_values.size() != num_envs) {
    throw std::invalid_argument("ComputeGae: buffer shapes differ");
  }
  advantages->resize(num_envs, num_steps);
  returns->resize(num_envs, num_steps);
  for (Eigen::Index e = 0; e < num_envs; ++e) {
    float advantage = 0.0f;
    for (Eigen::Index t = num_steps - 1; t >= 0; --t) {
      const float next_value = t == num_steps - 1 ? last_values[e] : values(e, t + 1);
      const float not_done = 1.0f - dones(e, t);
      const float reward = rewards(e, t) + gamma * values(e, t) * time_outs(e, t);
      const float delta = reward + not_done * gamma * next_value - values(e, t);
      advantage = delta + not_done * gamma * lambda * advantage;
      (*advantages)(e, t) = advantage;
      (*returns)(e, t) = advantage + values(e, t);
    }
  }
}

void NormalizeAdvantages(Eigen::MatrixXf* advantages) {
  const Eigen::Index n = advantages->size();
  if (n == 0) return;
  double sum = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) sum += advantages->data()[i];
  const double mean = sum / static_cast<double>(n);
  double sum_sq = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = advantages->data()[i] - mean;
    sum_sq += d * d;
  }
  const double std = n > 1 ? std::sqrt(sum_sq / static_cast<double>(n - 1)) : 0.0;
  NormalizeAdvantages(advantages, mean, std);
}

void NormalizeAdvantages(Eigen::MatrixXf* advantages, double mean, double std) {
  const float m = static_cast<float>(mean);
  const float inv = static_cast<float>(1.0 / (std + 1e-8));
  advantages->array() = (advantages->array() - m) * inv;
}

}  // namespace hmloco::rl
