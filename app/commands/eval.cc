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
#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/plot/heightmap_error_plots.h"
#include "app/policy_evaluation.h"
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

nlohmann::json CellErrorJson(const CellErrorSums& cells) {
  nlohmann::json mae = nlohmann::json::array(), bias = nlohmann::json::array(),
                 large = nlohmann::json::array();
  const Eigen::VectorXd mae_cm = cells.MaeCm(), bias_cm = cells.BiasCm();
  const Eigen::VectorXd large_percent = cells.LargeErrorPercent();
  for (Eigen::Index k = 0; k < mae_cm.size(); ++k) {
    mae.push_back(Round(mae_cm[k], 3));
    bias.push_back(Round(bias_cm[k], 3));
    large.push_back(Round(large_percent[k], 3));
  }
  return {{"steps", cells.samples},
          {"mae_cm", mae},
          {"bias_cm", bias},
          {"large_error_percent", large},
          {"large_error_percent_mean", Round(large_percent.mean(), 3)}};
}

plot::CellErrorGroup Group(const std::string& label, const CellErrorSums& cells) {
  return {label, cells.MaeCm(), cells.BiasCm(), cells.LargeErrorPercent(),
          plot::LargeErrorTitle(kLargeHeightmapErrorM)};
}

// Where in the grid the source errs: per-cell MAE, bias and share of large errors over all
// episodes and per terrain type, in eval.json and as heightmap_error_cells.png (a row per type
// and one for all of them, on shared colour ranges).
void WriteCellErrors(const PolicyEvaluation& eval, const RunDirectory& run,
                     nlohmann::json* result) {
  nlohmann::json by_terrain = nlohmann::json::object();
  std::vector<plot::CellErrorGroup> groups;
  if (eval.cells_by_terrain.size() != 1) {  // one type: its row is the whole
    groups.push_back(Group("all", eval.cells));
  }
  for (const auto& [terrain, cells] : eval.cells_by_terrain) {
    by_terrain[terrain] = CellErrorJson(cells);
    groups.push_back(Group(terrain, cells));
  }
  (*result)["heightmap_error_cells"] = {
      {"nx", eval.grid_nx},
      {"ny", eval.grid_ny},
      {"order", "index iy * nx + ix: ix forward from the rear edge, iy leftward from the right edge"},
      {"large_error_m", kLargeHeightmapErrorM},
      {"all", CellErrorJson(eval.cells)},
      {"by_terrain", by_terrain}};
  plot::CellErrorGroupsFigure(groups, eval.grid_nx, eval.grid_ny,
                              fmt::format("{} - exact heights, per cell (forward up)",
                                          eval.heightmap_source))
      .SavePng(run.File("heightmap_error_cells.png"));
}

void RunEval(const EvalOptions& o) {
  AppConfig config = LoadCheckpointConfig(o.checkpoint, o.config, o.overrides);
  rl::CheckpointInfo info;
  auto policy = rl::LoadPolicy(o.checkpoint, &info);
  const PolicyEvaluation eval =
      EvaluatePolicy(config, *policy, info.contract, o.episodes, o.checkpoint);
  config.env.num_envs = o.episodes;
  const RunDirectory run = RunDirectory::Create("eval", config.doc, o.out);
  const std::vector<EpisodeRow>& rows = eval.episodes;
  const int n = static_cast<int>(rows.size());
  const double max_length_s = eval.max_length_s;
  const nlohmann::json summaries = SummarizeByTerrain(rows);
  const nlohmann::json& summary = summaries["all"];
  const nlohmann::json& per_terrain = summaries["by_terrain"];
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
      {"heightmap_source", eval.heightmap_source},
      {"observation_noise", config.env.policy_obs.noise},
  };
  if (config.env.heightmap.source == "eds") {
    result["eds_env_share"] = config.env.heightmap.eds_env_share;
  }
  if (eval.has_heightmap_error()) {
    result["heightmap_mae_cm"] = Round(eval.HeightmapMaeCm());
    result["heightmap_bias_cm"] = Round(eval.HeightmapBiasCm());
    WriteCellErrors(eval, run, &result);
  }
  result["by_terrain"] = per_terrain;
  nlohmann::json episodes = nlohmann::json::array();
  for (const EpisodeRow& r : rows) {
    episodes.push_back({{"env", r.env},
                        {"terrain", r.terrain},
                        {"level", r.level},
                        {"fell", r.fell},
                        {"off_terrain", r.off_terrain},
                        {"ended_by", r.ended_by},
                        {"length_s", Round(r.length_s)},
                        {"distance_m", Round(r.distance_m)},
                        {"rise_last_s_m", Round(r.rise_last_s_m)},
                        {"rise_second_before_m", Round(r.rise_second_before_m)},
                        {"return", Round(r.return_sum)},
                        {"lin_vel_error", Round(r.lin_err)},
                        {"ang_vel_error", Round(r.ang_err)},
                        {"command_speed", Round(r.command_speed)}});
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
  // The checkpoint's config keeps the training's observation noise: say so, as eval.json does.
  spdlog::info("observation noise {} (the policy group's noise as trained; "
               "--set observations.policy.noise={} to evaluate {})",
               config.env.policy_obs.noise ? "on" : "off",
               config.env.policy_obs.noise ? "false" : "true",
               config.env.policy_obs.noise ? "without it" : "with it");
  // A policy fine-tuned with part of its envs on the EDS keeps that share in its config.
  if (config.env.heightmap.source == "eds" && config.env.heightmap.eds_env_share < 1.0) {
    spdlog::warn("heightmap.eds_env_share {} (the training's): only that share of the episodes "
                 "read the EDS, the others the ground truth; --set heightmap.eds_env_share=1 "
                 "to evaluate every episode on the EDS",
                 config.env.heightmap.eds_env_share);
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
      ->check(InRange(1, 1e6));
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--out", o->out, "output directory (default runs/eval-<timestamp>)");
  cmd->callback([o]() { RunEval(*o); });
}

}  // namespace hmloco::app
