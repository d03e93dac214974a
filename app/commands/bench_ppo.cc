// hmloco bench ppo: PPO update throughput and GEMM efficiency beside Eigen's GEMM peak on the same
// shapes, and one training iteration split into collection and update, on the train config's
// env and networks.
#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/commands/command.h"
#include "app/env_factory.h"
#include "app/run_directory.h"
#include "rl/ppo_benchmark.h"

namespace hmloco::app {
namespace {

struct BenchPpoOptions {
  ConfigOptions config;
  int repeats = 10;
  bool json = false;
};

void RunBenchPpo(const BenchPpoOptions& o) {
  AppConfig config = o.config.Load();
  const RunDirectory run = RunDirectory::Create("bench-ppo", config.doc);
  auto env = MakeVecEnv(config);
  rl::PpoBenchmarkConfig bench{config.policy, config.ppo, o.repeats, 1,
                               static_cast<uint64_t>(config.runner.seed)};
  const rl::PpoBenchmarkResult r = rl::RunPpoBenchmark(*env, bench);
  nlohmann::json result = {
      {"update_samples_per_s", r.update_samples_per_s},
      {"gflops", r.gflops},
      {"gemm_peak_gflops", r.gemm_peak_gflops},
      {"gemm_efficiency", r.gflops / r.gemm_peak_gflops},
      {"forward_backward_gflops", r.forward_backward_gflops},
      {"collect_s", r.collect_s},
      {"update_s", r.update_s},
      {"iteration_env_steps", r.iteration_env_steps},
      {"iteration_steps_per_s", r.iteration_steps_per_s},
      {"minibatch_size", r.minibatch_size},
      {"flops_per_sample", r.flops_per_sample},
      {"threads", r.threads},
      {"num_envs", env->num_envs()},
      {"minibatch_split_s",
       {{"gather", r.gather_s},
        {"forward", r.forward_s},
        {"loss", r.loss_s},
        {"backward", r.backward_s},
        {"optimizer", r.optimizer_s}}},
  };
  std::ofstream(run.File("bench_ppo.json")) << result.dump(2) << "\n";
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
  } else {
    spdlog::info("update: {:.0f} samples/s, {:.1f} GFLOP/s = {:.0f}% of Eigen's GEMM peak {:.1f} "
                 "GFLOP/s on the same shapes; iteration: collect {:.2f} s, update {:.2f} s",
                 r.update_samples_per_s, r.gflops, 100 * r.gflops / r.gemm_peak_gflops,
                 r.gemm_peak_gflops, r.collect_s, r.update_s);
  }
}

}  // namespace

void AddBenchPpoCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("ppo", "PPO update throughput and GEMM efficiency");
  auto o = std::make_shared<BenchPpoOptions>();
  AddConfigOptions(cmd, &o->config, ResolveTrainConfigPath());
  cmd->add_option("--repeats", o->repeats, "timed minibatch steps")->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunBenchPpo(*o); });
}

}  // namespace hmloco::app
