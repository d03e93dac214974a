// Generalized advantage estimation (Schulman et al. 2016) over a rollout, rsl_rl's variant:
// a time-out is not a failure, so its reward is bootstrapped with gamma * V(s_t) (the state
// before the step; the final observation is lost to the auto-reset), and the return chain is
// cut at every episode end (time-out or termination).
#pragma once

#include <Eigen/Core>

namespace hmloco::rl {

// Scalar rollout buffers are (num_envs x num_steps) column-major: column t holds step t, so the
// flat index t * num_envs + e matches the sample columns of the observation buffers.
//   rewards, values, dones, time_outs: (num_envs x num_steps); dones and time_outs are 0/1 and
//     a time-out is also a done.
//   last_values: (num_envs) V of the observation after the last step.
//   advantages, returns: outputs, resized to (num_envs x num_steps).
void ComputeGae(const Eigen::MatrixXf& rewards, const Eigen::MatrixXf& values,
                const Eigen::MatrixXf& dones, const Eigen::MatrixXf& time_outs,
                const Eigen::VectorXf& last_values, float gamma, float lambda,
                Eigen::MatrixXf* advantages, Eigen::MatrixXf* returns);

// In place: (a - mean(a)) / (std(a) + 1e-8) over all entries, std with Bessel's correction
// (as torch.std in rsl_rl). Accumulates in double.
void NormalizeAdvantages(Eigen::MatrixXf* advantages);
// (a - mean) / (std + 1e-8) with given moments (a data-parallel job's, over every rank).
void NormalizeAdvantages(Eigen::MatrixXf* advantages, double mean, double std);

}  // namespace hmloco::rl
