#include "app/plot/run_comparison.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "envs/vec_env_interface.h"

namespace hmloco::plot {
namespace {

namespace fs = std::filesystem;

struct MetricSpec {
  const char* column;
  const char* title;
  const char* y_label;
  bool smooth;
};

// The metrics worth comparing, in panel order; panels for columns no run has are left out.
constexpr MetricSpec kMetrics[] = {
    {"mean_reward", "mean reward", "return per episode", true},
    {"mean_episode_length_s", "episode length", "s", true},
    {kLinVelErrorStat, "linear velocity error", "m/s", true},
    {kAngVelErrorStat, "angular velocity error", "rad/s", true},
    {"fall_rate", "fall rate", "share of ended episodes", true},
    {"terrain_level", "terrain level (mean over envs)", "level", false},
    {"kl", "KL divergence", "kl", true},
    {"lr", "learning rate", "lr", false},
    {"action_std", "action std", "std", false},
    {"steps_per_s", "throughput", "env steps / s", true},
};

std::string AxisLabel(const std::string& x) {
  if (x == "env_steps") return "env steps";
  if (x == "elapsed_s") return "wall-clock (s)";
  if (x == "iteration") return "iteration";
  throw std::invalid_argument("plot: --x must be env_steps, elapsed_s or iteration, got '" + x +
                              "'");
}

Panel RunsPanel(const std::vector<ComparedRun>& runs, const std::string& x,
                const std::string& column, const std::string& title, const std::string& y_label,
                bool smooth) {
  Panel panel{title, AxisLabel(x), y_label, {}};
  size_t rows = 0;
  for (size_t r = 0; r < runs.size(); ++r) {
    const MetricsTable& t = runs[r].table;
    if (!t.Has(column) || !t.Has(x)) continue;
    panel.series.push_back(
        {runs[r].label, SeriesColor(static_cast<int>(r)), t.Column(x), t.Column(column)});
    rows = std::max(rows, t.rows());
  }
  panel.smoothing = smooth ? AutoSmoothing(rows) : 0.0;
  return panel;
}

}  // namespace

std::vector<Panel> ComparisonPanels(const std::vector<ComparedRun>& runs, const std::string& x) {
  AxisLabel(x);  // validates x
  std::vector<Panel> panels;
  for (const MetricSpec& m : kMetrics) {
    Panel p = RunsPanel(runs, x, m.column, m.title, m.y_label, m.smooth);
    if (!p.series.empty()) panels.push_back(std::move(p));
  }
  // One panel per terrain type any run logged, in first-seen order.
  std::vector<std::string> types;
  std::set<std::string> seen;
  for (const ComparedRun& run : runs) {
    for (const std::string& name : run.table.NamesWithPrefix("level/")) {
      if (seen.insert(name).second) types.push_back(name);
    }
  }
  for (const std::string& name : types) {
    Panel p = RunsPanel(runs, x, name, "level: " + name.substr(6), "level", false);
    if (!p.series.empty()) panels.push_back(std::move(p));
  }
  return panels;
}

ComparedRun ReadComparedRun(const std::string& run) {
  const fs::path path(run);
  const bool is_file = fs::is_regular_file(path);
  const fs::path csv = is_file ? path : path / "metrics.csv";
  if (!fs::is_regular_file(csv)) {
    throw std::runtime_error(csv.string() + ": not found (give a run directory or its metrics.csv)");
  }
  std::string label = is_file ? path.stem().string()
                              : path.lexically_normal().filename().string();
  if (label.empty() || label == ".") label = fs::absolute(path).filename().string();
  return {label, ReadMetricsCsv(csv.string())};
}

void WriteComparisonFigure(const std::vector<std::string>& runs,
                           const std::vector<std::string>& labels, const std::string& x,
                           const std::string& out_png) {
  if (!labels.empty() && labels.size() != runs.size()) {
    throw std::invalid_argument("plot: --labels has " + std::to_string(labels.size()) +
                                " entries for " + std::to_string(runs.size()) + " runs");
  }
  std::vector<ComparedRun> compared;
  for (size_t i = 0; i < runs.size(); ++i) {
    compared.push_back(ReadComparedRun(runs[i]));
    if (!labels.empty()) compared.back().label = labels[i];
  }
  const std::vector<Panel> panels = ComparisonPanels(compared, x);
  if (panels.empty()) {
    throw std::runtime_error("plot: the runs share no metric with a '" + x + "' column");
  }
  LineFigureOptions options;
  options.title = std::to_string(runs.size()) + " runs against " + AxisLabel(x);
  options.columns = 4;
  options.panel_width = 560;
  options.panel_height = 390;
  if (const fs::path parent = fs::path(out_png).parent_path(); !parent.empty()) {
    fs::create_directories(parent);
  }
  RenderLineFigure(panels, options).SavePng(out_png);
}

}  // namespace hmloco::plot
