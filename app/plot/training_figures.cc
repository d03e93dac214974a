#include "app/plot/training_figures.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "app/plot/ticks.h"
#include "envs/vec_env_interface.h"

namespace hmloco::plot {
namespace {

struct CurveSpec {
  const char* column;
  const char* legend;  // empty for a single-series panel
};

struct PanelSpec {
  const char* title;
  const char* y_label;
  std::vector<CurveSpec> curves;
  bool smooth = true;
};

bool AnyFinite(const std::vector<double>& v) {
  for (double x : v) {
    if (std::isfinite(x)) return true;
  }
  return false;
}

Panel MakePanel(const MetricsTable& table, const RunAxis& axis, const std::string& title,
                const std::string& y_label,
                const std::vector<std::pair<std::string, std::string>>& curves, bool smooth) {
  Panel panel{title, axis.label, y_label, {}};
  for (size_t i = 0; i < curves.size(); ++i) {
    panel.series.push_back({curves[i].second, SeriesColor(static_cast<int>(i)), axis.values,
                            table.Column(curves[i].first)});
  }
  panel.smoothing = smooth ? AutoSmoothing(table.rows()) : 0.0;
  return panel;
}

std::string RunTitle(const std::string& run_dir, const MetricsTable& table) {
  std::string name = std::filesystem::path(run_dir).lexically_normal().filename().string();
  if (name.empty() || name == ".") name = std::filesystem::absolute(run_dir).filename().string();
  std::string title = name + ": " + std::to_string(table.rows()) + " iterations";
  if (table.Has("env_steps")) {
    const std::vector<double>& steps = table.Column("env_steps");
    for (size_t i = steps.size(); i-- > 0;) {
      if (std::isfinite(steps[i])) {
        title += ", " + FormatValue(steps[i]) + " env steps";
        break;
      }
    }
  }
  return title;
}

}  // namespace

RunAxis TrainingAxis(const MetricsTable& table) {
  for (const char* name : {"env_steps", "iteration"}) {
    if (table.Has(name) && AnyFinite(table.Column(name))) {
      return {name == std::string("env_steps") ? "env steps" : "iteration", table.Column(name)};
    }
  }
  RunAxis axis{"row", {}};
  for (size_t i = 0; i < table.rows(); ++i) axis.values.push_back(static_cast<double>(i));
  return axis;
}

std::vector<Panel> TrainingPanels(const MetricsTable& table) {
  const RunAxis axis = TrainingAxis(table);
  const std::vector<PanelSpec> specs = {
      {"mean reward", "return per episode", {{"mean_reward", ""}}},
      {"episode length", "s", {{"mean_episode_length_s", ""}}},
      {"velocity tracking error",
       "error",
       {{kLinVelErrorStat, "lin vel [m/s]"}, {kAngVelErrorStat, "ang vel [rad/s]"}}},
      {"terrain level", "mean level", {{"terrain_level", ""}}},
      {"fall rate", "share of episodes", {{"fall_rate", ""}}},
      {"surrogate loss", "loss", {{"loss/surrogate", ""}}},
      {"value loss", "loss", {{"loss/value", ""}}},
      {"KL divergence", "kl", {{"kl", ""}}},
      {"learning rate", "lr", {{"lr", ""}}, false},
      {"action std", "std", {{"action_std", ""}}, false},
      {"iteration time", "s", {{"collect_s", "collect"}, {"update_s", "update"}}},
      {"throughput", "env steps / s", {{"steps_per_s", ""}}},
  };
  std::vector<Panel> panels;
  for (const PanelSpec& spec : specs) {
    std::vector<std::pair<std::string, std::string>> curves;
    for (const CurveSpec& c : spec.curves) {
      if (table.Has(c.column)) curves.emplace_back(c.column, c.legend);
    }
    if (curves.empty()) continue;
    // A lone curve of a two-curve panel keeps its legend name in the title instead.
    std::string title = spec.title;
    if (curves.size() == 1 && spec.curves.size() > 1) {
      title += " (" + curves[0].second + ")";
      curves[0].second.clear();
    }
    panels.push_back(MakePanel(table, axis, title, spec.y_label, curves, spec.smooth));
  }
  // The curriculum per terrain type: one curve per level/<type> column, with the mean.
  std::vector<std::pair<std::string, std::string>> levels;
  for (const std::string& name : table.NamesWithPrefix("level/"))
    levels.emplace_back(name, name.substr(6));
  if (!levels.empty()) {
    if (table.Has("terrain_level")) levels.emplace_back("terrain_level", "mean");
    panels.push_back(MakePanel(table, axis, "terrain level per type", "level", levels, false));
  }
  // Why episodes end: one curve per end/<reason> column.
  std::vector<std::pair<std::string, std::string>> ends;
  for (const std::string& name : table.NamesWithPrefix("end/"))
    ends.emplace_back(name, name.substr(4));
  if (!ends.empty()) {
    panels.push_back(MakePanel(table, axis, "episode ends", "share of episodes", ends, true));
  }
  return panels;
}

std::vector<Panel> RewardPanels(const MetricsTable& table) {
  const RunAxis axis = TrainingAxis(table);
  std::vector<Panel> panels;
  for (const std::string& name : table.NamesWithPrefix("reward/")) {
    panels.push_back(MakePanel(table, axis, name.substr(7), "per episode", {{name, ""}}, true));
    panels.back().series[0].color = SeriesColor(static_cast<int>(panels.size()) - 1);
  }
  return panels;
}

std::vector<std::string> WriteTrainingFigures(const std::string& run_dir,
                                              const std::string& out_dir) {
  namespace fs = std::filesystem;
  const std::string csv = (fs::path(run_dir) / "metrics.csv").string();
  if (!fs::is_regular_file(csv)) {
    throw std::runtime_error(csv + ": not found (expected the metrics of a training run)");
  }
  const MetricsTable table = ReadMetricsCsv(csv);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create directory (" + ec.message() + ")");

  std::vector<std::string> written;
  LineFigureOptions options;
  options.title = RunTitle(run_dir, table);
  options.columns = 4;
  options.panel_width = 560;
  options.panel_height = 390;
  const std::string training = (fs::path(out_dir) / "training.png").string();
  RenderLineFigure(TrainingPanels(table), options).SavePng(training);
  written.push_back(training);

  const std::vector<Panel> rewards = RewardPanels(table);
  if (!rewards.empty()) {
    options.title += ": reward terms";
    const std::string path = (fs::path(out_dir) / "rewards.png").string();
    RenderLineFigure(rewards, options).SavePng(path);
    written.push_back(path);
  }
  return written;
}

}  // namespace hmloco::plot
