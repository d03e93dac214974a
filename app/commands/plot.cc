// hmloco plot RUN_DIR [--out DIR]: PNG training curves from RUN_DIR/metrics.csv.
// hmloco plot RUN_A RUN_B ... [--labels a,b,..] [--x env_steps|elapsed_s|iteration] [--out DIR]:
// the runs overlaid, one curve per run, in DIR/comparison.png.
// hmloco plot EVAL_A [EVAL_B ...] [--labels a,b,..] [--out DIR]: evaluation directories (hmloco
// eval --out) instead of runs: where in the grid each one's heightmap source erred, one row of
// per-cell MAE and bias per evaluation, in DIR/cell_errors.png.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands/command.h"
#include "app/plot/eval_cell_errors.h"
#include "app/plot/run_comparison.h"
#include "app/plot/training_figures.h"

namespace hmloco::app {

void AddPlotCommand(CLI::App& app) {
  struct Options {
    std::vector<std::string> runs;
    std::string out;
    std::vector<std::string> labels;
    std::string x = "env_steps";
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "plot", "PNG training curves from RUN_DIR/metrics.csv, or several runs overlaid");
  cmd->add_option("runs", o->runs,
                  "run directories (or metrics.csv files; two or more overlay), or evaluation "
                  "directories (eval.json: per-cell heightmap errors)")
      ->required();
  cmd->add_option("--out", o->out,
                  "directory for the PNGs (default: RUN_DIR; for several runs the current one)");
  cmd->add_option("--labels", o->labels, "legend names of the runs (default: their names)")
      ->delimiter(',');
  cmd->add_option("--x", o->x, "x axis of an overlay: env_steps, elapsed_s or iteration")
      ->capture_default_str();
  cmd->callback([o]() {
    if (plot::IsEvalOutput(o->runs[0])) {
      const std::string png =
          (std::filesystem::path(o->out.empty() ? "." : o->out) / "cell_errors.png").string();
      plot::WriteCellErrorComparison(o->runs, o->labels, png);
      std::cout << png << "\n" << std::flush;
      return;
    }
    if (o->runs.size() == 1) {
      const std::string out = o->out.empty() ? o->runs[0] : o->out;
      for (const std::string& path : plot::WriteTrainingFigures(o->runs[0], out)) {
        std::cout << path << "\n";
      }
    } else {
      const std::string png =
          (std::filesystem::path(o->out.empty() ? "." : o->out) / "comparison.png").string();
      plot::WriteComparisonFigure(o->runs, o->labels, o->x, png);
      std::cout << png << "\n";
    }
    std::cout << std::flush;
  });
}

}  // namespace hmloco::app
