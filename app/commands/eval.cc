// hmloco eval: the deterministic policy (action mean) on N envs, one episode each, so short
// (failed) episodes are not over-counted. Reports mean return, episode length, fall rate, mean
// linear and angular velocity tracking errors and the terrain level reached, with 95 % intervals
// (Wilson for the fall rate, normal for the means), per terrain type and per episode. A robot
// that walks off the tile grid ends its episode as a truncation: counted as off_terrain, not as
// a fall. Fixed-terrain evaluation is a config: --set terrain.types=[stairs_up]
// --set terrain.step_min=0.15 --set terrain.step_max=0.15 --set terrain.curriculum=false.
#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/atomic_file.h"
#include "app/checkpoint_config.h"
#include "app/commands/command.h"
#include "app/env_factory.h"
#include "app/run_directory.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

struct EvalOptions {
  std::string checkpoint;
  std::string config;
  std::vector<std::string> overrides;
  int episodes = 20;
  bool json = false;
  std::string out;
};

struct EpisodeRow {
  int env = 0;
  std::string terrain;  // terrain type of the env's column ("flat" on the plane)
  int level = 0;        // curriculum level the episode ran on
  int level_after = 0;  // after the curriculum's promote/demote
  double return_sum = 0, length_s = 0, lin_err = 0, ang_err = 0;
  bool fell = false;         // ended by a termination
  bool off_terrain = false;  // walked off the tile grid (a truncation, not a fall)
};

// Rounded to `digits` significant digits: the JSON shows what the episode count supports.
double Round(double v, int digits = 4) {
  if (v == 0.0 || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(v))));
  return std::round(v * scale) / scale;
}

// Wilson score interval of a proportion at 95 %.
std::pair<double, double> Wilson95(double successes, double n) {
  const double z = 1.96, p = successes / n, z2n = z * z / n;
  const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + 0.25 * z2n / n) / (1.0 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

// Mean and its 95 % interval (normal approximation: mean +- 1.96 s / sqrt(n)).
nlohmann::json MeanWithInterval(const std::vector<double>& v) {
  const double n = static_cast<double>(v.size());
  double mean = 0.0, m2 = 0.0;
  for (double x : v) mean += x / n;
  for (double x : v) m2 += (x - mean) * (x - mean);
  const double half = v.size() > 1 ? 1.96 * std::sqrt(m2 / (n - 1) / n) : 0.0;
  return {{"mean", Round(mean)}, {"ci95", {Round(mean - half), Round(mean + half)}}};
}

nlohmann::json Summarize(const std::vector<const EpisodeRow*>& rows) {
  std::vector<double> lin, ang, length, ret;
  double falls = 0, off = 0, level = 0;
  for (const EpisodeRow* r : rows) {
    lin.push_back(r->lin_err);
    ang.push_back(r->ang_err);
    length.push_back(r->length_s);
    ret.push_back(r->return_sum);
    falls += r->fell;
    off += r->off_terrain;
    level += r->level;
  }
  const double n = static_cast<double>(rows.size());
  const auto [lo, hi] = Wilson95(falls, n);
  return {{"episodes", rows.size()},
          {"fall_rate", Round(falls / n)},
          {"fall_rate_ci95", {Round(lo), Round(hi)}},
          {"off_terrain", static_cast<int>(off)},
          {"lin_vel_error", MeanWithInterval(lin)},
          {"ang_vel_error", MeanWithInterval(ang)},
          {"episode_length_s", MeanWithInterval(length)},
          {"return", MeanWithInterval(ret)},
          {"level", Round(level / n)}};
}

// The terrain as the env built it: what a fixed-terrain evaluation ran on.
nlohmann::json TerrainJson(const TerrainConfig& t) {
  nlohmann::json j = {{"mode", t.mode}};
  if (t.mode == "plane") return j;
  j.update({{"types", t.types},
            {"num_levels", t.num_levels},
            {"curriculum", t.curriculum},
            {"max_init_level", t.max_init_level},
            {"seed", t.seed},
            {"slope_rise", {t.slope_rise_min, t.slope_rise_max}},
            {"rough", {t.rough_min, t.rough_max}},
            {"step", {t.step_min, t.step_max}},
            {"tread", t.tread},
            {"box", {t.box_min, t.box_max}},
            {"tile_size", t.tile_size},
            {"platform", t.platform}});
  return j;
}

void RunEval(const EvalOptions& o) {
  AppConfig config = LoadCheckpointConfig(o.checkpoint, o.config, o.overrides);
  config.env.num_envs = o.episodes;
  rl::CheckpointInfo info;
  auto policy = rl::LoadPolicy(o.checkpoint, &info);
  auto env = MakeVecEnv(config);
  if (policy->actor_obs_dim() != env->policy_obs_dim() ||
      policy->action_dim() != env->action_dim()) {
    throw std::runtime_error(o.checkpoint + ": policy expects " +
                             std::to_string(policy->actor_obs_dim()) + " observations and " +
                             std::to_string(policy->action_dim()) + " actions, the env gives " +
                             std::to_string(env->policy_obs_dim()) + " and " +
                             std::to_string(env->action_dim()));
  }
  const RunDirectory run = RunDirectory::Create("eval", config.doc, o.out);
  const int n = env->num_envs();
  env->Reset();
  std::vector<EpisodeRow> rows(n);
  for (int i = 0; i < n; ++i) {
    rows[i].env = i;
    const int column = env->curriculum().column(i);
    rows[i].terrain = env->terrain().is_plane() ? "flat" : env->spec().terrain.types[column];
    rows[i].level = env->curriculum().level(i);
  }
  std::vector<char> finished(n, 0);
  // The policy's heightmap against the ground truth, cell by cell, on every live step: what a
  // noisy or EDS source costs in the closed loop (0 for the ground-truth source).
  const bool has_heightmap = env->spec().heightmap_enabled;
  const double max_length_s = env->max_episode_steps() * env->step_dt();
  double heightmap_abs_sum = 0.0, heightmap_sum = 0.0;
  int64_t heightmap_cells = 0;
  int remaining = n;
  for (int step = 0; remaining > 0 && step <= env->max_episode_steps() + 1; ++step) {
    // Errors of the step about to be taken are measured on the state it produces; the terminal
    // step's state is replaced by the reset, so it is measured on the step before.
    env->Step(policy->ActInference(env->policy_obs()));
    for (int i = 0; i < n; ++i) {
      if (finished[i]) continue;
      EpisodeRow& r = rows[i];
      r.return_sum += env->rewards()[i];
      r.length_s += env->step_dt();
      if (env->dones()[i] > 0) {
        finished[i] = 1;
        --remaining;
        r.fell = env->time_outs()[i] == 0;
        r.off_terrain = !r.fell && r.length_s < max_length_s - 0.5 * env->step_dt();
        r.level_after = env->curriculum().level(i);
        continue;
      }
      if (has_heightmap) {
        const auto diff = env->heightmap().col(i) - env->heightmap_ground_truth().col(i);
        heightmap_abs_sum += diff.cwiseAbs().sum();
        heightmap_sum += diff.sum();
        heightmap_cells += diff.size();
      }
      const RobotState& s = env->state(i);
      r.lin_err += env->step_dt() * std::hypot(s.command.vx - s.base_lin_vel_b.x(),
                                               s.command.vy - s.base_lin_vel_b.y());
      r.ang_err += env->step_dt() * std::abs(s.command.wz - s.base_ang_vel_b.z());
    }
  }
  // Time averages over the measured steps (all but the terminal one).
  for (EpisodeRow& r : rows) {
    const double measured = std::max(r.length_s - env->step_dt(), env->step_dt());
    r.lin_err /= measured;
    r.ang_err /= measured;
  }

  std::vector<const EpisodeRow*> all;
  std::map<std::string, std::vector<const EpisodeRow*>> by_terrain;
  for (const EpisodeRow& r : rows) {
    all.push_back(&r);
    by_terrain[r.terrain].push_back(&r);
  }
  const nlohmann::json summary = Summarize(all);
  double level_after = 0.0;
  for (const EpisodeRow& r : rows) level_after += r.level_after;
  nlohmann::json result = {
      {"checkpoint", o.checkpoint},
      {"iteration", info.iteration},
      {"env_steps_trained", info.total_env_steps},
      {"episodes", n},
      {"episode_length_s_max", max_length_s},
      {"mean_return", summary["return"]["mean"]},
      {"mean_episode_length_s", summary["episode_length_s"]["mean"]},
      {"fall_rate", summary["fall_rate"]},
      {"fall_rate_ci95", summary["fall_rate_ci95"]},
      {"off_terrain", summary["off_terrain"]},
      {"lin_vel_error", summary["lin_vel_error"]["mean"]},
      {"lin_vel_error_ci95", summary["lin_vel_error"]["ci95"]},
      {"ang_vel_error", summary["ang_vel_error"]["mean"]},
      {"ang_vel_error_ci95", summary["ang_vel_error"]["ci95"]},
      {"terrain_level", Round(level_after / n)},
      {"terrain", config.env.terrain.mode},
      {"terrain_params", TerrainJson(config.env.terrain)},
      {"heightmap_source", env->spec().heightmap_source},
      {"observation_noise", config.env.policy_obs.noise},
  };
  if (has_heightmap && heightmap_cells > 0) {
    result["heightmap_mae_cm"] = Round(100.0 * heightmap_abs_sum / heightmap_cells);
    result["heightmap_bias_cm"] = Round(100.0 * heightmap_sum / heightmap_cells);
  }
  nlohmann::json per_terrain = nlohmann::json::object();
  for (const auto& [terrain, subset] : by_terrain) per_terrain[terrain] = Summarize(subset);
  result["by_terrain"] = per_terrain;
  nlohmann::json episodes = nlohmann::json::array();
  for (const EpisodeRow& r : rows) {
    episodes.push_back({{"env", r.env},
                        {"terrain", r.terrain},
                        {"level", r.level},
                        {"fell", r.fell},
                        {"off_terrain", r.off_terrain},
                        {"length_s", Round(r.length_s)},
                        {"return", Round(r.return_sum)},
                        {"lin_vel_error", Round(r.lin_err)},
                        {"ang_vel_error", Round(r.ang_err)}});
  }
  result["per_episode"] = episodes;
  WriteTextAtomically(run.File("eval.json"), result.dump(2) + "\n");
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
  } else {
    spdlog::info("{} episodes: return {:.2f}, length {:.1f} s, fall rate {:.1f}% ({} off the "
                 "terrain, not counted), lin vel error {:.3f} m/s, ang vel error {:.3f} rad/s, "
                 "terrain level {:.2f}",
                 n, result["mean_return"].get<double>(),
                 result["mean_episode_length_s"].get<double>(),
                 100 * result["fall_rate"].get<double>(), result["off_terrain"].get<int>(),
                 result["lin_vel_error"].get<double>(), result["ang_vel_error"].get<double>(),
                 result["terrain_level"].get<double>());
    for (const auto& [terrain, s] : per_terrain.items()) {
      spdlog::info("  {:<12} {:>3} episodes: fall rate {:.1f}% [{:.1f}, {:.1f}], lin {:.3f}, "
                   "ang {:.3f}",
                   terrain, s["episodes"].get<int>(), 100 * s["fall_rate"].get<double>(),
                   100 * s["fall_rate_ci95"][0].get<double>(),
                   100 * s["fall_rate_ci95"][1].get<double>(),
                   s["lin_vel_error"]["mean"].get<double>(),
                   s["ang_vel_error"]["mean"].get<double>());
    }
  }
  spdlog::info("eval: {}", run.File("eval.json"));
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "evaluate a policy checkpoint");
  auto o = std::make_shared<EvalOptions>();
  cmd->add_option("--checkpoint", o->checkpoint, "policy checkpoint (.h5)")->required();
  cmd->add_option("--config", o->config, "config file (default: the checkpoint's own)");
  cmd->add_option("--set", o->overrides, "override a config value: dotted.key=value")->take_all();
  cmd->add_option("--episodes", o->episodes, "episodes (one per env)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--out", o->out, "output directory (default runs/eval-<timestamp>)");
  cmd->callback([o]() { RunEval(*o); });
}

}  // namespace hmloco::app
