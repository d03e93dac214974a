// hmloco bench env: physics only vs the full env step, on the same model, terrain and threads.
// Rounds alternate the two (each from a fresh Reset, so both see the same mix of standing and
// falling robots) so that the shared host's changing core share hits both alike. With
// --baseline-source NAME a second env, the same config with heightmap.source NAME, runs full-step
// rounds in the same alternation: e.g. the eds source's step against the ground truth's.
#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/commands/solver_load.h"
#include "app/env_factory.h"
#include "app/run_directory.h"
#include "envs/random.h"
#include "envs/sphere_heightfield_collision.h"

namespace hmloco::app {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchEnvOptions {
  ConfigOptions config;
  int envs = 64;
  double seconds = 10.0;
  int round_steps = 50;
  bool analytic_ab = false;
  std::string baseline_source;  // empty: none
  bool json = false;
};

void RunBenchEnv(const BenchEnvOptions& o) {
  AppConfig config = o.config.Load();
  config.env.num_envs = o.envs;
  const RunDirectory run = RunDirectory::Create("bench-env", config.doc);
  auto env = MakeVecEnv(config);
  const int n = env->num_envs(), a = env->action_dim();
  std::unique_ptr<VecEnv> baseline;
  if (!o.baseline_source.empty()) {
    AppConfig b = config;
    b.env.heightmap.source = o.baseline_source;
    baseline = MakeVecEnv(b);
    baseline->Reset();
  }

  // A pool of random actions drawn before timing (N(0, 0.5), as an untrained policy's).
  Rng rng(config.env.seed);
  std::vector<Eigen::MatrixXf> pool(16, Eigen::MatrixXf(a, n));
  for (auto& m : pool) {
    for (int k = 0; k < m.size(); ++k) m.data()[k] = static_cast<float>(rng.Normal(0.0, 0.5));
  }

  double physics_s = 0, full_s = 0, other_s = 0, baseline_s = 0;
  SolverLoad solver;  // over the physics rounds' control steps
  long physics_steps = 0, full_steps = 0, other_steps = 0, baseline_steps = 0;
  if (baseline) baseline->Step(pool[0]);  // warm-up
  env->Reset();
  env->Step(pool[0]);  // warm-up
  env->ClearTimings();
  const auto start = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - start).count() < o.seconds) {
    env->Reset();
    auto t0 = Clock::now();
    for (int s = 0; s < o.round_steps; ++s) env->Step(pool[s % pool.size()]);
    full_s += std::chrono::duration<double>(Clock::now() - t0).count();
    full_steps += static_cast<long>(o.round_steps) * n;

    env->Reset();
    double round_s = 0;
    for (int s = 0; s < o.round_steps; ++s) {
      t0 = Clock::now();
      env->StepPhysicsOnly(pool[s % pool.size()]);
      round_s += std::chrono::duration<double>(Clock::now() - t0).count();
      solver.Sample(*env);  // outside the timed part
    }
    physics_s += round_s;
    physics_steps += static_cast<long>(o.round_steps) * n;

    if (baseline) {
      baseline->Reset();
      t0 = Clock::now();
      for (int s = 0; s < o.round_steps; ++s) baseline->Step(pool[s % pool.size()]);
      baseline_s += std::chrono::duration<double>(Clock::now() - t0).count();
      baseline_steps += static_cast<long>(o.round_steps) * n;
    }

    if (o.analytic_ab) {  // the same physics with the other sphere-heightfield collision
      InstallSphereHeightfieldCollision(!config.env.sim.analytic_sphere_hfield);
      env->Reset();
      t0 = Clock::now();
      for (int s = 0; s < o.round_steps; ++s) env->StepPhysicsOnly(pool[s % pool.size()]);
      other_s += std::chrono::duration<double>(Clock::now() - t0).count();
      other_steps += static_cast<long>(o.round_steps) * n;
      InstallSphereHeightfieldCollision(config.env.sim.analytic_sphere_hfield);
    }
  }
  const double physics_rate = physics_steps / physics_s;
  const double env_rate = full_steps / full_s;
  const StepTimings& t = env->timings();
  // Parts inside the per-env loop are summed worker time; scale them to the loop's wall share.
  const double worker = t.physics + t.state + t.rewards + t.resets;
  const double serial = t.heightmap + t.observations;
  const double loop_wall = std::max(0.0, t.total - serial);
  auto share = [&](double part) { return worker > 0 ? part / worker * loop_wall / t.total : 0.0; };
  nlohmann::json result = {
      {"physics_only_steps_per_s", physics_rate},
      {"env_steps_per_s", env_rate},
      {"ratio", env_rate / physics_rate},
      {"num_envs", n},
      {"threads", env->threads()},
      {"seconds", o.seconds},
      {"terrain", config.env.terrain.mode},
      {"heightmap_points",
       env->spec().heightmap_enabled ? env->spec().heightmap_grid.num_points() : 0},
      {"us_per_mj_step_per_thread",
       1e6 * physics_s * env->threads() / (physics_steps * env->spec().decimation)},
      {"split",
       {{"physics", share(t.physics)},
        {"state_and_terminations", share(t.state)},
        {"rewards", share(t.rewards)},
        {"resets_and_commands", share(t.resets)},
        {"heightmap", t.heightmap / t.total},
        {"observations", t.observations / t.total}}},
  };
  // The physics' load under the random actions' mix of walking and falling.
  result.update(solver.Json());
  if (o.analytic_ab) {
    const double other_rate = other_steps / other_s;
    const bool analytic = config.env.sim.analytic_sphere_hfield;
    const double analytic_rate = analytic ? physics_rate : other_rate;
    const double mujoco_rate = analytic ? other_rate : physics_rate;
    result["physics_only_mujoco_sphere_hfield_steps_per_s"] = mujoco_rate;
    result["physics_only_analytic_sphere_hfield_steps_per_s"] = analytic_rate;
    result["analytic_over_mujoco"] = analytic_rate / mujoco_rate;
  }
  if (baseline) {
    const double baseline_rate = baseline_steps / baseline_s;
    result["heightmap_source"] = config.env.heightmap.source;
    result["baseline_source"] = o.baseline_source;
    result["baseline_env_steps_per_s"] = baseline_rate;
    result["step_cost_over_baseline"] = baseline_rate / env_rate;
  }
  std::ofstream(run.File("bench_env.json")) << result.dump(2) << "\n";
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
  } else {
    spdlog::info(
        "physics only: {:.0f} env steps/s; full env: {:.0f} env steps/s; ratio {:.3f} "
        "({} envs, {} threads)",
        physics_rate, env_rate, env_rate / physics_rate, n, env->threads());
    spdlog::info(
        "physics load per env: {:.1f} contacts, {:.1f} constraint rows, {:.1f} solver "
        "iterations per mj_step",
        result["contacts_per_env"].get<double>(), result["constraint_rows_per_env"].get<double>(),
        result["solver_iterations_per_mj_step"].get<double>());
    spdlog::info(
        "full step split: physics {:.1f}%, state {:.1f}%, rewards {:.1f}%, resets "
        "{:.1f}%, heightmap {:.1f}%, observations {:.1f}%",
        100 * share(t.physics), 100 * share(t.state), 100 * share(t.rewards), 100 * share(t.resets),
        100 * t.heightmap / t.total, 100 * t.observations / t.total);
    if (baseline) {
      spdlog::info(
          "heightmap source {}: {:.0f} env steps/s, source {} (baseline): {:.0f}; an "
          "env step costs {:.2f}x the baseline's",
          config.env.heightmap.source, env_rate, o.baseline_source,
          result["baseline_env_steps_per_s"].get<double>(),
          result["step_cost_over_baseline"].get<double>());
    }
    if (o.analytic_ab) {
      spdlog::info(
          "physics only, sphere-heightfield contacts: MuJoCo's {:.0f}, analytic {:.0f} "
          "env steps/s (x{:.2f})",
          result["physics_only_mujoco_sphere_hfield_steps_per_s"].get<double>(),
          result["physics_only_analytic_sphere_hfield_steps_per_s"].get<double>(),
          result["analytic_over_mujoco"].get<double>());
    }
  }
}

}  // namespace

void AddBenchEnvCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("env", "env step cost against physics alone");
  auto o = std::make_shared<BenchEnvOptions>();
  AddConfigOptions(cmd, &o->config, DefaultEnvConfigPath());
  cmd->add_option("--baseline-source", o->baseline_source,
                  "also time full steps with this heightmap source (e.g. ground_truth), same run");
  cmd->add_option("--envs", o->envs, "number of envs")
      ->capture_default_str()
      ->check(InRange(1, 65536));
  cmd->add_option("--seconds", o->seconds, "measuring time")
      ->capture_default_str()
      ->check(Positive());
  cmd->add_option("--round-steps", o->round_steps, "steps per alternating round")
      ->capture_default_str()
      ->check(InRange(1, 1e9));
  cmd->add_flag("--analytic-ab", o->analytic_ab,
                "also time physics with the other sphere-heightfield collision, alternating");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunBenchEnv(*o); });
}

}  // namespace hmloco::app
