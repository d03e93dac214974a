// hmloco plot RUN_DIR [--out DIR]: PNG training curves from RUN_DIR/metrics.csv.
#include <iostream>
#include <memory>
#include <string>

#include "app/commands/command.h"
#include "app/plot/training_figures.h"

namespace hmloco::app {

void AddPlotCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("plot", "PNG training curves from RUN_DIR/metrics.csv");
  auto run_dir = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>();
  cmd->add_option("run_dir", *run_dir, "training run directory (holds metrics.csv)")->required();
  cmd->add_option("--out", *out_dir, "directory for the PNGs (default: RUN_DIR)");
  cmd->callback([run_dir, out_dir]() {
    const std::string out = out_dir->empty() ? *run_dir : *out_dir;
    for (const std::string& path : plot::WriteTrainingFigures(*run_dir, out)) {
      std::cout << path << "\n";
    }
    std::cout << std::flush;
  });
}

}  // namespace hmloco::app
