// hmloco robustness: one policy evaluated under heightmap noise of increasing level, per noise
// kind, through the `noisy` heightmap source (or any source given with --set, e.g. eds, as a
// reference row). Per kind and level: fall rate with its 95 % Wilson interval, tracking errors
// with 95 % intervals, the closed-loop heightmap error, and per terrain type; robustness.json and
// robustness.png (fall rate and tracking error against the level, one curve per kind).
//
// Kinds and what a level means (heightmap.noise.* fields, docs/terrain.md):
//   gaussian  per-cell std (m)                          noise.std
//   offset    per-episode constant offset std (m)       noise.offset_std
//   drift     random-walk std after 1 s (m)             noise.drift_std = level / sqrt(steps per s)
//   dropout   probability that a cell is missing        noise.dropout_prob
//   outlier   probability of a +-outlier_scale outlier  noise.outlier_prob
//   shift     per-episode planar grid displacement (m)  noise.shift_std (edges that many m off)
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "app/atomic_file.h"
#include "app/checkpoint_config.h"
#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/plot/line_chart.h"
#include "app/policy_evaluation.h"
#include "app/run_directory.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

struct RobustnessOptions {
  std::string checkpoint;
  std::string config;
  std::vector<std::string> overrides;
  std::vector<std::string> kinds = {"gaussian", "offset", "dropout"};
  std::vector<std::string> levels;  // KIND=v1,v2,...; default per kind below
  int episodes = 70;
  std::string out;
  bool json = false;
};

const std::map<std::string, std::vector<double>>& DefaultLevels() {
  static const std::map<std::string, std::vector<double>> levels = {
      {"gaussian", {0.0, 0.01, 0.02, 0.03, 0.05}},
      {"offset", {0.0, 0.01, 0.02, 0.03, 0.05}},
      {"drift", {0.0, 0.01, 0.02, 0.03, 0.05}},
      {"dropout", {0.0, 0.1, 0.2, 0.3, 0.5}},
      {"outlier", {0.0, 0.02, 0.05, 0.1, 0.2}},
      {"shift", {0.0, 0.02, 0.04, 0.07, 0.1}},
  };
  return levels;
}

// Sets the noise field of `kind` to `level` (all other noise fields zero).
void ApplyNoise(const std::string& kind, double level, double step_dt, HeightmapConfig* h) {
  h->source = "noisy";
  h->noise = HeightmapNoiseConfig();
  if (kind == "gaussian") {
    h->noise.std = level;
  } else if (kind == "offset") {
    h->noise.offset_std = level;
  } else if (kind == "drift") {
    h->noise.drift_std = level * std::sqrt(step_dt);  // a random walk's std grows as sqrt(t)
  } else if (kind == "dropout") {
    h->noise.dropout_prob = level;
  } else if (kind == "outlier") {
    h->noise.outlier_prob = level;
  } else if (kind == "shift") {
    h->noise.shift_std = level;
  }
}

std::vector<double> ParseLevels(const std::string& text, const std::string& kind) {
  std::vector<double> values;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(v >= 0.0) || !std::isfinite(v)) {
      throw std::runtime_error("--levels " + kind + "=" + text + ": '" + item +
                               "' is not a non-negative number");
    }
    values.push_back(v);
  }
  if (values.empty()) throw std::runtime_error("--levels " + kind + "=: no levels");
  return values;
}

std::map<std::string, std::vector<double>> ResolveLevels(const RobustnessOptions& o) {
  std::map<std::string, std::vector<double>> levels;
  for (const std::string& kind : o.kinds) {
    auto it = DefaultLevels().find(kind);
    if (it == DefaultLevels().end()) {
      std::string known;
      for (const auto& [name, unused] : DefaultLevels()) known += (known.empty() ? "" : ", ") + name;
      throw std::runtime_error("--kinds: unknown noise kind '" + kind + "'; known: " + known);
    }
    levels[kind] = it->second;
  }
  for (const std::string& spec : o.levels) {
    const size_t eq = spec.find('=');
    const std::string kind = spec.substr(0, eq);
    if (eq == std::string::npos || !levels.count(kind)) {
      throw std::runtime_error("--levels " + spec + ": expected KIND=v1,v2,... for a kind of "
                               "--kinds");
    }
    levels[kind] = ParseLevels(spec.substr(eq + 1), kind);
  }
  return levels;
}

// The kinds whose level is a length (m); the others are per-cell probabilities.
bool LevelInMetres(const std::string& kind) {
  return kind == "gaussian" || kind == "offset" || kind == "drift" || kind == "shift";
}

// One panel of `key` against the level for the kinds of one unit (metres or probability), so a
// 0-5 cm axis is not squeezed by a 0-0.5 probability one. Colours follow the kind's order.
plot::Panel LevelPanel(const nlohmann::json& kinds, bool metres, const std::string& title,
                       const std::string& y_label, const std::string& key) {
  plot::Panel panel{title + (metres ? " (std / offset in m)" : " (per-cell probability)"),
                    metres ? "noise level (m)" : "noise level (probability)", y_label, {}, 0.0};
  int index = -1;
  for (const auto& [kind, rows] : kinds.items()) {
    ++index;
    if (LevelInMetres(kind) != metres) continue;
    plot::Series series{kind, plot::SeriesColor(index), {}, {}, {}, {}};
    for (const auto& row : rows) {
      series.x.push_back(row["level"].get<double>());
      const auto& v = row["all"][key];
      series.y.push_back(v.is_object() ? v["mean"].get<double>() : v.get<double>());
      // The 95 % interval as an error bar (Wilson for the fall rate, normal for the errors).
      const auto& ci = v.is_object() ? v["ci95"] : row["all"][key + "_ci95"];
      series.lower.push_back(ci.is_array() ? ci[0].get<double>() : NAN);
      series.upper.push_back(ci.is_array() ? ci[1].get<double>() : NAN);
    }
    panel.series.push_back(series);
  }
  return panel;
}

void RunRobustness(const RobustnessOptions& o) {
  const auto levels = ResolveLevels(o);
  AppConfig config = LoadCheckpointConfig(o.checkpoint, o.config, o.overrides);
  rl::CheckpointInfo info;
  auto policy = rl::LoadPolicy(o.checkpoint, &info);
  if (!config.env.heightmap.enabled) {
    throw std::runtime_error(o.checkpoint + ": a blind policy (heightmap.enabled is false) has "
                             "no heightmap to perturb");
  }
  const double step_dt = config.env.sim.dt * config.env.sim.decimation;
  nlohmann::json kinds = nlohmann::json::object();
  for (const auto& [kind, values] : levels) {
    for (double level : values) {
      AppConfig noisy = config;
      ApplyNoise(kind, level, step_dt, &noisy.env.heightmap);
      const PolicyEvaluation e =
          EvaluatePolicy(noisy, *policy, info.contract, o.episodes, o.checkpoint);
      nlohmann::json row = SummarizeByTerrain(e.episodes);
      row["level"] = level;
      if (e.has_heightmap_error()) {
        row["heightmap_mae_cm"] = Round(e.HeightmapMaeCm());
        row["heightmap_bias_cm"] = Round(e.HeightmapBiasCm());
      }
      const nlohmann::json& all = row["all"];
      spdlog::info("{} {:.3g}: fall rate {:.1f}% [{:.1f}, {:.1f}], lin {:.3f}, ang {:.3f}, "
                   "heightmap MAE {:.2f} cm ({} episodes)",
                   kind, level, 100 * all["fall_rate"].get<double>(),
                   100 * all["fall_rate_ci95"][0].get<double>(),
                   100 * all["fall_rate_ci95"][1].get<double>(),
                   all["lin_vel_error"]["mean"].get<double>(),
                   all["ang_vel_error"]["mean"].get<double>(),
                   row.value("heightmap_mae_cm", 0.0), o.episodes);
      kinds[kind].push_back(row);
    }
  }
  nlohmann::json result = {{"checkpoint", o.checkpoint},
                           {"iteration", info.iteration},
                           {"episodes_per_level", o.episodes},
                           {"terrain_params", TerrainJson(config.env.terrain)},
                           {"levels", "gaussian/offset: std (m); drift: random-walk std after 1 s "
                                      "(m); dropout/outlier: per-cell probability"},
                           {"kinds", kinds}};
  const RunDirectory run = RunDirectory::Create("robustness", config.doc, o.out);
  WriteTextAtomically(run.File("robustness.json"), result.dump(2) + "\n");
  plot::LineFigureOptions figure;
  figure.title = "heightmap noise robustness: " + o.checkpoint;
  figure.columns = 3;
  std::vector<plot::Panel> panels;
  for (bool metres : {true, false}) {
    bool any = false;
    for (const auto& [kind, rows] : kinds.items()) any = any || LevelInMetres(kind) == metres;
    if (!any) continue;
    panels.push_back(LevelPanel(kinds, metres, "fall rate", "share of episodes", "fall_rate"));
    panels.push_back(LevelPanel(kinds, metres, "linear velocity error", "m/s", "lin_vel_error"));
    panels.push_back(LevelPanel(kinds, metres, "angular velocity error", "rad/s",
                                "ang_vel_error"));
  }
  plot::RenderLineFigure(panels, figure).SavePng(run.File("robustness.png"));
  if (o.json) std::cout << result.dump(2) << std::endl;
  spdlog::info("robustness: {} and robustness.png", run.File("robustness.json"));
}

}  // namespace

void AddRobustnessCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("robustness", "fall rate and tracking error of a policy under "
                                               "heightmap noise of increasing level");
  auto o = std::make_shared<RobustnessOptions>();
  cmd->add_option("--checkpoint", o->checkpoint, "policy checkpoint (.h5)")->required();
  cmd->add_option("--config", o->config, "config file (default: the checkpoint's own)");
  cmd->add_option("--set", o->overrides, "override a config value: dotted.key=value")->take_all();
  cmd->add_option("--kinds", o->kinds, "noise kinds: gaussian, offset, drift, dropout, outlier")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--levels", o->levels,
                  "KIND=v1,v2,... (repeatable); defaults: std 0..0.05 m, dropout 0..0.5, "
                  "outlier 0..0.2");
  cmd->add_option("--episodes", o->episodes, "episodes per level (one per env)")
      ->capture_default_str()
      ->check(InRange(1, 1e6));
  cmd->add_option("--out", o->out, "output directory (default runs/robustness-<timestamp>)");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunRobustness(*o); });
}

}  // namespace hmloco::app
