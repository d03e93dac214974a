// hmloco bench <what>: benchmarks that print figures, each measured against a baseline in the
// same run.
#include "app/commands/command.h"

namespace hmloco::app {

void AddBenchCommand(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "benchmarks (each reports ratios to a baseline "
                                            "measured in the same run)");
  bench->require_subcommand(1);
  AddBenchEnvCommand(*bench);
  AddBenchEdsCommand(*bench);
  AddBenchSensorsCommand(*bench);
  AddBenchPpoCommand(*bench);
  AddBenchIterationCommand(*bench);
  AddBenchMpiCommand(*bench);
}

}  // namespace hmloco::app
