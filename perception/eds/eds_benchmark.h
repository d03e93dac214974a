// `hmloco bench eds`: the EDS's cost on one thread, measured on a randomly initialized model of
// the given architecture (weights do not change the work done):
//   - inference latency of one frame (encoders + fusion + GRU step + head, EdsInference::Step),
//   - one batched inference step over batch_envs envs,
//   - stage-2 training (frozen encoders, so latents are precomputed inputs): ForwardSequence +
//     MSE + BackwardSequence + AdamW on seq_batch sequences of seq_len frames,
//   - Eigen's GEMM alone on the training step's GEMM shapes, run as often as the step runs them.
//
// FLOPs: 2 per multiply-add. Useful training FLOPs per frame are 6 x ReconstructorMacsPerFrame
// (forward 2, weight gradient 2, input gradient 2 per layer; the fusion layer's input gradient is
// computed because BackwardSequence returns dLoss/dlatents). BackwardSequence also recomputes the
// fusion and head forward passes over all steps; `executed_gflops` counts that extra work,
// `gflops` does not. Elementwise work (activations, LayerNorm, gates, AdamW) is not counted.
//
// Times are the calling thread's CPU time (CLOCK_THREAD_CPUTIME_ID), best of `blocks` timed
// blocks after a warm-up, so load from other processes on a shared machine does not inflate
// them; OpenMP is held to one thread for the run so all work is on this thread. Wall-clock
// figures of the same blocks are reported beside them.
#pragma once

#include <cstdint>

#include "perception/eds/eds_config.h"

namespace hmloco::eds {

struct EdsBenchmarkConfig {
  EdsConfig model;       // fused depth + LiDAR; the caller sets model.grid
  int batch_envs = 64;   // batched inference
  int seq_len = 32;      // training: T
  int seq_batch = 32;    // training: B
  int single_repeats = 100;  // steps per timed block
  int batch_repeats = 3;
  int train_repeats = 2;
  int gemm_repeats = 2;
  int blocks = 3;
  uint64_t seed = 1;
};

struct EdsBenchmarkResult {
  int threads = 1;  // Eigen::nbThreads() during the run
  double encoder_macs_per_frame = 0.0;
  double reconstructor_macs_per_frame = 0.0;
  // Inference, ms per Step call.
  double infer_ms_single = 0.0;
  double infer_ms_single_wall = 0.0;
  double infer_ms_batch = 0.0;  // batch_envs envs in one Step
  double infer_ms_batch_wall = 0.0;
  // Training, one step of seq_batch sequences.
  double train_step_ms = 0.0;
  double train_step_ms_wall = 0.0;
  double train_samples_per_s = 0.0;  // sequences per second
  double train_flops_per_sequence = 0.0;           // useful: 6 x reconstructor MACs x seq_len
  double executed_train_flops_per_sequence = 0.0;  // + backward's forward recompute
  double gflops = 0.0;                             // useful FLOPs / step time
  double executed_gflops = 0.0;
  double gemm_peak_gflops = 0.0;  // Eigen alone on the training step's GEMM shapes
  double gemm_square_gflops = 0.0;  // Eigen on one 512 x 512 x 512 product, for reference
};

// Runs the three measurements and the GEMM baseline; throws ConfigError for an invalid model
// config and std::invalid_argument for non-positive sizes or repeats.
EdsBenchmarkResult RunEdsBenchmark(const EdsBenchmarkConfig& config);

}  // namespace hmloco::eds
