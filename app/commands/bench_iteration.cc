// hmloco bench iteration: where a training iteration's time goes (physics, heightmap, the rest of
// the env step, policy inference and storage, the PPO update), for a config and a baseline
// config in the same run, iterations alternating so that the shared host's changing core share
// hits both alike. Default: the terrain recipe against the flat one (the same networks), the
// ratio the terrain-walker work tracks. --init-from / --baseline-init-from start either from a
// trained policy (train's warm start), so that walkers, not random networks, drive the physics.
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/atomic_file.h"
#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/commands/solver_load.h"
#include "app/env_factory.h"
#include "app/policy_contract.h"
#include "app/run_directory.h"
#include "envs/scene.h"
#include "rl/runner.h"
#include "rl/warm_start.h"

namespace hmloco::app {
namespace {

struct BenchIterationOptions {
  ConfigOptions config;
  std::string baseline;
  std::string init_from, baseline_init_from;  // empty: the runner's random initialisation
  int iterations = 5;
  bool json = false;
};

// One config's env and runner, and its summed timings.
struct Subject {
  std::string name;
  AppConfig config;
  std::unique_ptr<VecEnv> env;
  std::unique_ptr<rl::OnPolicyRunner> runner;
  double iteration_s = 0, collect_s = 0, update_s = 0;
  StepTimings env_timings;
  int iterations = 0;
  int64_t env_steps = 0;
  SolverLoad solver;  // sampled at the end of each measured iteration

  void Run(bool measured) {
    env->ClearTimings();
    const auto t0 = std::chrono::steady_clock::now();
    const rl::IterationLog log = runner->RunIteration();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!measured) return;
    iteration_s += wall;
    collect_s += log.collection_s;
    update_s += log.update_s;
    env_steps += log.iteration_env_steps;
    const StepTimings& t = env->timings();
    env_timings.physics += t.physics;
    env_timings.state += t.state;
    env_timings.rewards += t.rewards;
    env_timings.resets += t.resets;
    env_timings.heightmap += t.heightmap;
    env_timings.observations += t.observations;
    env_timings.total += t.total;
    ++iterations;
    solver.Sample(*env);
  }

  // Seconds per iteration of each part. The per-env parts are summed worker time: scaled to the
  // wall time of the parallel loop they ran in.
  nlohmann::json Split() const {
    const double n = iterations;
    const StepTimings& t = env_timings;
    const double worker = t.physics + t.state + t.rewards + t.resets;
    const double loop_wall = std::max(0.0, t.total - t.heightmap - t.observations);
    auto wall = [&](double part) { return worker > 0 ? part / worker * loop_wall / n : 0.0; };
    nlohmann::json split = {
        {"iteration_s", iteration_s / n},
        {"env_steps_per_s", env_steps / iteration_s},
        {"physics_s", wall(t.physics)},
        {"env_other_s", wall(t.state + t.rewards + t.resets) + t.observations / n},
        {"heightmap_s", t.heightmap / n},
        {"inference_and_storage_s", (collect_s - t.total) / n},
        {"update_s", update_s / n}};
    split.update(solver.Json());
    return split;
  }
};

Subject MakeSubject(const std::string& name, AppConfig config, const std::string& init_from) {
  Subject s;
  s.name = name;
  s.config = std::move(config);
  s.env = MakeVecEnv(s.config);
  s.runner = std::make_unique<rl::OnPolicyRunner>(s.env.get(), s.config.policy, s.config.ppo,
                                                  s.config.runner.seed);
  if (!init_from.empty()) {
    rl::InitFromPolicy(init_from, MakePolicyContract(*s.env), name, &s.runner->actor_critic());
  }
  return s;
}

void RunBenchIteration(const BenchIterationOptions& o) {
  for (const std::string& path : {o.init_from, o.baseline_init_from}) {
    if (!path.empty() && !std::filesystem::exists(path)) {
      throw std::runtime_error(path + ": no such file (--init-from / --baseline-init-from)");
    }
  }
  AppConfig config = o.config.Load();
  AppConfig baseline_config = LoadAppConfig(o.baseline, o.config.overrides);
  const RunDirectory run = RunDirectory::Create("bench-iteration", config.doc);
  Subject subject =
      MakeSubject(o.config.config.empty() ? "config" : o.config.config, config, o.init_from);
  Subject baseline = MakeSubject(o.baseline, baseline_config, o.baseline_init_from);
  subject.Run(false);  // warm-up: first reset, buffers
  baseline.Run(false);
  for (int i = 0; i < o.iterations; ++i) {
    subject.Run(true);
    baseline.Run(true);
  }
  const nlohmann::json a = subject.Split(), b = baseline.Split();
  nlohmann::json result = {
      {"config", subject.name},
      {"baseline", baseline.name},
      {"iterations", o.iterations},
      {"init_from", {o.init_from, o.baseline_init_from}},
      {"num_envs", {subject.env->num_envs(), baseline.env->num_envs()}},
      {"actor_hidden_dims",
       {subject.config.policy.actor_hidden_dims, baseline.config.policy.actor_hidden_dims}},
      {"threads", subject.env->threads()},
      {"split", a},
      {"baseline_split", b},
      {"iteration_ratio", a["iteration_s"].get<double>() / b["iteration_s"].get<double>()},
  };
  WriteTextAtomically(run.File("bench_iteration.json"), result.dump(2) + "\n");
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
    return;
  }
  for (const auto& [name, s] : {std::pair{subject.name, a}, std::pair{baseline.name, b}}) {
    spdlog::info(
        "{}: {:.3f} s per iteration ({:.0f} env steps/s): physics {:.3f}, heightmap "
        "{:.3f}, rest of the env {:.3f}, inference + storage {:.3f}, update {:.3f}; per env "
        "{:.1f} contacts, {:.1f} constraint rows, {:.1f} solver iterations",
        name, s["iteration_s"].get<double>(), s["env_steps_per_s"].get<double>(),
        s["physics_s"].get<double>(), s["heightmap_s"].get<double>(),
        s["env_other_s"].get<double>(), s["inference_and_storage_s"].get<double>(),
        s["update_s"].get<double>(), s["contacts_per_env"].get<double>(),
        s["constraint_rows_per_env"].get<double>(),
        s["solver_iterations_per_mj_step"].get<double>());
  }
  spdlog::info("iteration ratio {:.2f} ({} iterations each, alternating)",
               result["iteration_ratio"].get<double>(), o.iterations);
}

}  // namespace

void AddBenchIterationCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("iteration",
                                   "a training iteration's split, against a baseline "
                                   "config in the same run");
  auto o = std::make_shared<BenchIterationOptions>();
  AddConfigOptions(cmd, &o->config, ResolveRepoPath("configs/train/terrain.yaml"));
  o->baseline = ResolveRepoPath("configs/train/flat.yaml");
  cmd->add_option("--baseline", o->baseline, "baseline config (--set applies to both)")
      ->capture_default_str();
  cmd->add_option("--init-from", o->init_from, "start the config's policy from this one");
  cmd->add_option("--baseline-init-from", o->baseline_init_from,
                  "start the baseline's policy from this one");
  cmd->add_option("--iterations", o->iterations, "measured iterations of each")
      ->capture_default_str()
      ->check(InRange(1, 1e6));
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunBenchIteration(*o); });
}

}  // namespace hmloco::app
