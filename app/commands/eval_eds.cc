// hmloco eval-eds: an EDS model file over one split of a perception dataset (EvaluateEds), every
// episode from its first frame with the GRU reset at the start, against the dataset's
// ground-truth heightmaps. Writes into --out (default <model>_eval/ beside the model):
// metrics.json, error_map.png (per-cell MAE and bias over the grid), examples.png (true |
// predicted | |error| for the frames with the largest edge-band share); prints a table, or with
// --json the metrics.json object alone on stdout.
#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/plot/heightmap_error_plots.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/eds/evaluation/eds_evaluator.h"

namespace hmloco::app {
namespace {

struct EvalEdsOptions {
  std::string model;
  std::string dataset;
  std::string split = "test";
  std::string out;
  int batch = 16;
  int examples = 4;
  bool json = false;
};

// <dir>/<stem>_eval for <dir>/<stem>.h5.
std::string DefaultOutDir(const std::string& model) {
  std::filesystem::path p(model);
  return (p.parent_path() / (p.stem().string() + "_eval")).string();
}

std::string TerrainName(const eds::EdsEvaluation& r, int type) {
  return type >= 0 && type < static_cast<int>(r.terrain_names.size())
             ? r.terrain_names[type]
             : "type_" + std::to_string(type);
}

nlohmann::json ToJson(const eds::EdsEvaluation& r) {
  const eds::HeightmapMetricsSummary& m = r.metrics;
  nlohmann::json terrain = nlohmann::json::object(), terrain_frames = nlohmann::json::object();
  for (const eds::TerrainMetrics& t : m.per_terrain) {
    terrain[t.name] = t.mae_cm;
    terrain_frames[t.name] = t.frames;
  }
  nlohmann::json by_time = nlohmann::json::array();
  for (const eds::TimeBinMetrics& b : m.by_time) {
    by_time.push_back({{"t_min", b.t_min},
                       {"t_max", std::isfinite(b.t_max) ? nlohmann::json(b.t_max) : nullptr},
                       {"mae_cm", b.mae_cm},
                       {"frames", b.frames}});
  }
  nlohmann::json examples = nlohmann::json::array();
  for (const eds::EdsExampleFrame& e : r.examples) {
    examples.push_back({{"episode", e.episode},
                        {"frame", e.frame},
                        {"time_s", e.time_s},
                        {"terrain", TerrainName(r, e.terrain_type)},
                        {"edge_share", e.edge_share},
                        {"mae_cm", e.mae_cm}});
  }
  return {
      {"model", r.model},
      {"dataset", r.dataset},
      {"split", r.split},
      {"episodes", r.episodes},
      {"frames", r.frames},
      {"mae_cm", m.mae_cm},
      {"rmse_cm", m.rmse_cm},
      {"p95_cm", m.p95_cm},
      {"bias_cm", m.bias_cm},
      {"within_1cm", m.within_1cm},
      {"within_2cm", m.within_2cm},
      {"within_5cm", m.within_5cm},
      {"edge_mae_cm", m.edge_mae_cm},
      {"edge_share", m.edge_share},
      {"per_terrain_mae_cm", terrain},
      {"per_terrain_frames", terrain_frames},
      {"mae_by_time_cm", by_time},
      {"grid_nx", r.grid.nx},
      {"grid_ny", r.grid.ny},
      {"cell_mae_cm", std::vector<double>(m.cell_mae_cm.data(),
                                          m.cell_mae_cm.data() + m.cell_mae_cm.size())},
      {"examples", examples},
      {"seconds", r.seconds},
      {"frames_per_s", r.seconds > 0 ? r.frames / r.seconds : 0.0},
  };
}

void PrintTable(const eds::EdsEvaluation& r, const std::string& out_dir) {
  const eds::HeightmapMetricsSummary& m = r.metrics;
  std::cout << fmt::format("eval-eds: {} on {} (split {}): {} episodes, {} frames, {:.1f} s\n",
                           r.model, r.dataset, r.split, r.episodes, r.frames, r.seconds);
  std::cout << fmt::format("  {:<24}{:>10}\n", "metric", "value");
  auto row = [](const std::string& name, const std::string& value) {
    std::cout << fmt::format("  {:<24}{:>10}\n", name, value);
  };
  row("MAE (cm)", fmt::format("{:.3f}", m.mae_cm));
  row("RMSE (cm)", fmt::format("{:.3f}", m.rmse_cm));
  row("P95 |error| (cm)", fmt::format("{:.3f}", m.p95_cm));
  row("bias (cm)", fmt::format("{:+.3f}", m.bias_cm));
  row("within 1 cm", fmt::format("{:.1f}%", 100 * m.within_1cm));
  row("within 2 cm", fmt::format("{:.1f}%", 100 * m.within_2cm));
  row("within 5 cm", fmt::format("{:.1f}%", 100 * m.within_5cm));
  row("edge-band MAE (cm)", fmt::format("{:.3f}", m.edge_mae_cm));
  row("edge-band share", fmt::format("{:.1f}%", 100 * m.edge_share));
  std::cout << fmt::format("  {:<24}{:>10}{:>10}\n", "terrain", "MAE (cm)", "frames");
  for (const eds::TerrainMetrics& t : m.per_terrain) {
    std::cout << fmt::format("  {:<24}{:>10.3f}{:>10}\n", t.name, t.mae_cm, t.frames);
  }
  std::cout << fmt::format("  {:<24}{:>10}{:>10}\n", "time since start", "MAE (cm)", "frames");
  for (const eds::TimeBinMetrics& b : m.by_time) {
    const std::string bin = std::isfinite(b.t_max) ? fmt::format("{:g}-{:g} s", b.t_min, b.t_max)
                                                   : fmt::format(">{:g} s", b.t_min);
    std::cout << fmt::format("  {:<24}{:>10.3f}{:>10}\n", bin, b.mae_cm, b.frames);
  }
  std::cout << "  wrote " << out_dir << "/{metrics.json, error_map.png, examples.png}\n";
}

void RunEvalEds(const EvalEdsOptions& o) {
  eds::EdsEvaluationOptions options;
  options.split = o.split;
  options.batch_episodes = o.batch;
  options.example_frames = o.examples;
  if (std::filesystem::exists(o.dataset)) {
    const std::string note = DatasetReader(o.dataset).InterruptionNote();
    if (!note.empty()) spdlog::warn("{}", note);
  }
  const eds::EdsEvaluation r = eds::EvaluateEds(o.model, o.dataset, options);
  if (r.frames == 0) {
    throw std::runtime_error(o.dataset + ": split '" + o.split + "' has no frames");
  }

  const std::string out = o.out.empty() ? DefaultOutDir(o.model) : o.out;
  std::filesystem::create_directories(out);
  const nlohmann::json json = ToJson(r);
  const std::string json_file = (std::filesystem::path(out) / "metrics.json").string();
  {
    std::ofstream f(json_file);
    f << json.dump(2) << "\n";
    if (!f) throw std::runtime_error(json_file + ": cannot write");
  }
  plot::CellErrorFigure(r.metrics.cell_mae_cm, r.metrics.cell_bias_cm, r.grid.nx, r.grid.ny,
                        fmt::format("per-cell error, MAE {:.2f} cm", r.metrics.mae_cm))
      .SavePng((std::filesystem::path(out) / "error_map.png").string());
  std::vector<plot::HeightmapComparisonRow> rows;
  for (const eds::EdsExampleFrame& e : r.examples) {
    rows.push_back({fmt::format("ep {} t {:.1f} s {}", e.episode, e.time_s,
                                TerrainName(r, e.terrain_type)),
                    e.pred, e.target});
  }
  if (!rows.empty()) {
    plot::HeightmapComparisonFigure(rows, r.grid.nx, r.grid.ny,
                                    fmt::format("{}: frames with the most edge cells", r.split))
        .SavePng((std::filesystem::path(out) / "examples.png").string());
  }

  if (o.json) {
    std::cout << json.dump(2) << std::endl;
  } else {
    PrintTable(r, out);
  }
}

}  // namespace

void AddEvalEdsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "eval-eds", "EDS heightmap reconstruction errors on a dataset split (MAE, RMSE, P95, ...)");
  auto o = std::make_shared<EvalEdsOptions>();
  cmd->add_option("--model", o->model, "EDS model file (.h5)")->required();
  cmd->add_option("--dataset", o->dataset, "perception dataset (.h5, hmloco dataset)")
      ->required();
  cmd->add_option("--split", o->split, "episodes to evaluate")
      ->capture_default_str()
      ->check(CLI::IsMember({"test", "val", "train", "all"}));
  cmd->add_option("--out", o->out, "output directory (default: <model>_eval beside the model)");
  cmd->add_option("--batch", o->batch, "episodes run side by side")
      ->capture_default_str()
      ->check(InRange(1, 65536));
  cmd->add_option("--examples", o->examples, "frames in examples.png")
      ->capture_default_str()
      ->check(InRange(0, 1000));
  cmd->add_flag("--json", o->json, "print the metrics as one JSON object");
  cmd->callback([o]() { RunEvalEds(*o); });
}

}  // namespace hmloco::app
