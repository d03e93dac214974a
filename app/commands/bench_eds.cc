// hmloco bench eds: the EDS's single-frame and batched inference cost, and its stage-2 training
// throughput beside Eigen's GEMM speed on the same shapes (RunEdsBenchmark), on the default
// fused architecture with random weights.
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/run_directory.h"
#include "envs/heightmap/heightmap_grid.h"
#include "perception/eds/eds_benchmark.h"

namespace hmloco::app {
namespace {

constexpr int kBatchEnvs = 64;  // infer_ms_batch64

struct BenchEdsOptions {
  int seq_len = 32;
  int seq_batch = 32;
  uint64_t seed = 1;
  bool json = false;
};

void RunBenchEds(const BenchEdsOptions& o) {
  eds::EdsBenchmarkConfig bench;
  const HeightmapGrid grid = HeightmapGrid::FromConfig(HeightmapConfig{});  // the default env's
  bench.model.grid = {grid.nx, grid.ny};
  bench.batch_envs = kBatchEnvs;
  bench.seq_len = o.seq_len;
  bench.seq_batch = o.seq_batch;
  bench.seed = o.seed;
  const std::string settings = fmt::format(
      "bench_eds:\n  model: default EdsConfig (fused depth + lidar), randomly initialized\n"
      "  batch_envs: {}\n  seq_len: {}\n  seq_batch: {}\n  seed: {}\n",
      kBatchEnvs, o.seq_len, o.seq_batch, o.seed);
  const RunDirectory run =
      RunDirectory::Create("bench-eds", YamlDocument::FromString(settings, "bench eds"));
  const eds::EdsBenchmarkResult r = eds::RunEdsBenchmark(bench);
  nlohmann::json result = {
      {"model", "default EdsConfig (fused depth + lidar), randomly initialized weights"},
      {"clock", "thread CPU time, best of blocks; *_wall: wall clock of the same blocks"},
      {"threads", r.threads},
      {"encoder_macs_per_frame", r.encoder_macs_per_frame},
      {"reconstructor_macs_per_frame", r.reconstructor_macs_per_frame},
      {"infer_ms_single", r.infer_ms_single},
      {"infer_ms_single_wall", r.infer_ms_single_wall},
      {"infer_ms_batch64", r.infer_ms_batch},
      {"infer_ms_batch64_wall", r.infer_ms_batch_wall},
      {"infer_ms_per_env_batch64", r.infer_ms_batch / kBatchEnvs},
      {"train_seq_len", o.seq_len},
      {"train_seq_batch", o.seq_batch},
      {"train_step_ms", r.train_step_ms},
      {"train_step_ms_wall", r.train_step_ms_wall},
      {"train_samples_per_s", r.train_samples_per_s},
      {"train_flops_per_sequence", r.train_flops_per_sequence},
      {"gflops", r.gflops},
      {"executed_gflops", r.executed_gflops},
      {"gemm_peak_gflops", r.gemm_peak_gflops},
      {"gemm_efficiency", r.gflops / r.gemm_peak_gflops},
      {"gemm_512_gflops", r.gemm_square_gflops},
  };
  std::ofstream(run.File("bench_eds.json")) << result.dump(2) << "\n";
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
  } else {
    spdlog::info("EDS, default fused config, random weights, {} thread(s), thread CPU time:",
                 r.threads);
    spdlog::info("inference: one frame {:.3f} ms; {} envs {:.2f} ms per batch ({:.3f} ms per env)",
                 r.infer_ms_single, kBatchEnvs, r.infer_ms_batch, r.infer_ms_batch / kBatchEnvs);
    spdlog::info("training (frozen encoders, T={} B={}): {:.1f} sequences/s, {:.1f} GFLOP/s = "
                 "{:.0f}% of Eigen's GEMM {:.1f} GFLOP/s on the same shapes (512^3: {:.1f})",
                 o.seq_len, o.seq_batch, r.train_samples_per_s, r.gflops,
                 100 * r.gflops / r.gemm_peak_gflops, r.gemm_peak_gflops, r.gemm_square_gflops);
  }
}

}  // namespace

void AddBenchEdsCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("eds", "EDS inference latency and training throughput");
  auto o = std::make_shared<BenchEdsOptions>();
  cmd->add_option("--seq-len", o->seq_len, "training sequence length")
      ->capture_default_str()
      ->check(InRange(1, 100000));
  cmd->add_option("--seq-batch", o->seq_batch, "training sequences per step")
      ->capture_default_str()
      ->check(InRange(1, 65536));
  cmd->add_option("--seed", o->seed, "weight and input seed")->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunBenchEds(*o); });
}

}  // namespace hmloco::app
