// hmloco sweep: trains and evaluates every variant of a sweep file (app/sweep/sweep_spec.h),
// N runs at a time, skipping runs that finished before, and writes summary.csv / .md / .png.
// Every variant's config is checked before anything trains. Exit code: 0 when every run
// finished, 1 when some failed (each failure is recorded in its result.json).
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/sweep/sweep_runner.h"
#include "app/sweep/sweep_spec.h"

namespace hmloco::app {
namespace {

struct SweepCommandOptions {
  std::string config;
  std::string out;
  int jobs = 1;
  bool dry_run = false;
  std::string binary;
};

int RunSweepCommand(const SweepCommandOptions& o) {
  const SweepSpec spec = LoadSweepSpec(o.config);
  ValidateSweep(spec);
  SweepOptions options{o.out, o.jobs, o.binary};
  if (options.out.empty()) {
    options.out = "runs/sweep-" + std::filesystem::path(o.config).stem().string();
  }
  if (o.dry_run) {
    for (const SweepRun& run : spec.runs) {
      std::cout << "# " << run.name << "\n" << DescribeRun(spec, run, options);
    }
    return 0;
  }
  const int failed = RunSweep(spec, options);
  spdlog::info("sweep: {} of {} runs finished; {}/summary.md", spec.runs.size() - failed,
               spec.runs.size(), options.out);
  return failed > 0 ? 1 : 0;
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "train and evaluate every variant of a sweep file");
  auto o = std::make_shared<SweepCommandOptions>();
  cmd->add_option("--config", o->config, "sweep file (configs/sweeps/*.yaml)")->required();
  cmd->add_option("--out", o->out, "sweep directory (default runs/sweep-<file name>)");
  cmd->add_option("--jobs", o->jobs, "runs at a time")->capture_default_str()->check(
      InRange(1, 256));
  cmd->add_flag("--dry-run", o->dry_run, "print the expanded runs' commands and exit");
  cmd->add_option("--binary", o->binary, "hmloco executable for the runs (default: this one)");
  cmd->callback([o]() {
    const int rc = RunSweepCommand(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace hmloco::app
