// `hmloco bench ppo`: the cost of PPO's update on the env's dimensions, beside Eigen's own GEMM
// speed on the same matrix sizes, and one full training iteration split into collection and
// update.
//
// FLOPs are those of the GEMMs actually run, 2 m n k each, per Linear layer (in -> out) and
// sample: forward 2 in out, weight gradient 2 in out, input gradient 2 in out (skipped for the
// first layer of each network, whose input is an observation). Elementwise work (activations,
// bias, losses, Adam) is not counted as FLOPs; it is the time that separates `gflops` from
// `gemm_peak_gflops`, reported per phase below.
#pragma once

#include <cstdint>
#include <string>

#include "envs/vec_env_interface.h"
#include "policy/actor_critic.h"
#include "rl/ppo.h"

namespace hmloco::rl {

struct PpoBenchmarkConfig {
  ActorCriticConfig policy;
  PpoConfig ppo;               // num_steps_per_env and num_mini_batches set the minibatch size
  int minibatch_repeats = 10;  // timed minibatch steps (after one warm-up step)
  int warmup_iterations = 1;   // full iterations before the timed one (env reset, allocation)
  uint64_t seed = 1;
};

struct PpoBenchmarkResult {
  int threads = 1;  // Eigen::nbThreads()
  int minibatch_size = 0;
  double flops_per_sample = 0.0;  // forward + backward GEMM FLOPs, actor + critic
  // Full minibatch steps (gather, forward, losses, backward, clipping, Adam) per second.
  double update_samples_per_s = 0.0;
  double gflops = 0.0;            // GEMM FLOPs of those steps / their time
  double gemm_peak_gflops = 0.0;  // Eigen alone on the same GEMM shapes
  // Where a minibatch step's time goes (seconds per step).
  double gather_s = 0.0;
  double forward_s = 0.0;                // Evaluate: both networks + log-prob
  double loss_s = 0.0;                   // KL, surrogate, value loss
  double backward_s = 0.0;               // ZeroGrad + Backward
  double optimizer_s = 0.0;              // gradient clipping + Adam
  double forward_backward_gflops = 0.0;  // GEMM FLOPs / (forward_s + backward_s)
  // One training iteration.
  int64_t iteration_env_steps = 0;
  double collect_s = 0.0;
  double update_s = 0.0;
  double iteration_steps_per_s = 0.0;
};

// Builds a runner on env (trains it for warmup_iterations + 1 iterations).
PpoBenchmarkResult RunPpoBenchmark(VecEnvInterface& env, const PpoBenchmarkConfig& config);

}  // namespace hmloco::rl
