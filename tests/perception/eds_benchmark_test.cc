// RunEdsBenchmark on a tiny architecture: every figure is positive and finite, the FLOP counts
// equal a hand count of the tiny model's layers, and bad sizes are rejected.
#include "perception/eds/eds_benchmark.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/perception/tiny_eds_config.h"

namespace hmloco::eds {
namespace {

using testing::TinyConfig;

EdsBenchmarkConfig TinyBenchmark() {
  EdsBenchmarkConfig b;
  b.model = TinyConfig();
  b.batch_envs = 3;
  b.seq_len = 4;
  b.seq_batch = 2;
  b.single_repeats = 2;
  b.batch_repeats = 1;
  b.train_repeats = 1;
  b.gemm_repeats = 1;
  b.blocks = 1;
  return b;
}

void ExpectPositiveFinite(double v, const char* name) {
  EXPECT_TRUE(std::isfinite(v)) << name;
  EXPECT_GT(v, 0.0) << name;
}

TEST(EdsBenchmark, TinyRunGivesPositiveFiniteFigures) {
  const EdsBenchmarkResult r = RunEdsBenchmark(TinyBenchmark());
  EXPECT_GE(r.threads, 1);
  ExpectPositiveFinite(r.encoder_macs_per_frame, "encoder_macs_per_frame");
  ExpectPositiveFinite(r.infer_ms_single, "infer_ms_single");
  ExpectPositiveFinite(r.infer_ms_single_wall, "infer_ms_single_wall");
  ExpectPositiveFinite(r.infer_ms_batch, "infer_ms_batch");
  ExpectPositiveFinite(r.infer_ms_batch_wall, "infer_ms_batch_wall");
  ExpectPositiveFinite(r.train_step_ms, "train_step_ms");
  ExpectPositiveFinite(r.train_step_ms_wall, "train_step_ms_wall");
  ExpectPositiveFinite(r.train_samples_per_s, "train_samples_per_s");
  ExpectPositiveFinite(r.gflops, "gflops");
  ExpectPositiveFinite(r.executed_gflops, "executed_gflops");
  ExpectPositiveFinite(r.gemm_peak_gflops, "gemm_peak_gflops");
  ExpectPositiveFinite(r.gemm_square_gflops, "gemm_square_gflops");
  // Sequences per second and GFLOP/s come from the same step time.
  EXPECT_NEAR(r.train_samples_per_s, 2 / r.train_step_ms * 1e3, 1e-9 * r.train_samples_per_s);
  EXPECT_NEAR(r.gflops, r.train_flops_per_sequence * r.train_samples_per_s * 1e-9,
              1e-9 * r.gflops);
}

TEST(EdsBenchmark, FlopCountMatchesHandCount) {
  const EdsBenchmarkResult r = RunEdsBenchmark(TinyBenchmark());
  // Fusion: in = 6 + 5 latents + 15 state + 12 previous heights = 38, out 8.
  const double fusion = 38 * 8;
  // GRU, 3 gates: layer 0 (8 in + 7 recurrent), layer 1 (7 + 7), hidden 7.
  const double gru = 3 * 7 * (8 + 7) + 3 * 7 * (7 + 7);
  // Head: 7 -> 9 -> 12.
  const double head = 7 * 9 + 9 * 12;
  EXPECT_DOUBLE_EQ(r.reconstructor_macs_per_frame, fusion + gru + head);  // 1084
  // Forward 2, dW 2, dX 2 FLOPs per multiply-add, 4 frames per sequence.
  EXPECT_DOUBLE_EQ(r.train_flops_per_sequence, 6.0 * 1084 * 4);
  // The backward's recomputed forward of fusion and head, 2 FLOPs per multiply-add.
  EXPECT_DOUBLE_EQ(r.executed_train_flops_per_sequence, 6.0 * 1084 * 4 + 2.0 * (304 + 171) * 4);
}

TEST(EdsBenchmark, RejectsNonPositiveSizes) {
  EdsBenchmarkConfig b = TinyBenchmark();
  b.seq_len = 0;
  EXPECT_THROW(RunEdsBenchmark(b), std::invalid_argument);
  b = TinyBenchmark();
  b.blocks = -1;
  EXPECT_THROW(RunEdsBenchmark(b), std::invalid_argument);
}

}  // namespace
}  // namespace hmloco::eds
