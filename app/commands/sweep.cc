// hmloco sweep: trains and evaluates every variant of a sweep file (app/sweep/sweep_spec.h),
// N runs at a time, skipping runs that finished before, and writes summary.csv / .md / .png.
// Every variant's config is checked before anything trains. Exit code: 0 when every run
// finished, 1 when some failed (each failure is recorded in its result.json).
// On a cluster: --slurm FILE writes a job-array script whose task i runs `--run i`, and
// --summary-only writes the summary once the array has ended.
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "app/atomic_file.h"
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
  int threads = 0;
  int run = -1;
  bool summary_only = false;
  SlurmOptions slurm;
};

int RunSweepCommand(const SweepCommandOptions& o) {
  const SweepSpec spec = LoadSweepSpec(o.config);
  ValidateSweep(spec);
  SweepOptions options{o.out, o.jobs, o.binary, o.threads};
  if (options.out.empty()) {
    options.out = "runs/sweep-" + std::filesystem::path(o.config).stem().string();
  }
  if (!o.slurm.script.empty()) {
    SlurmOptions slurm = o.slurm;
    slurm.sweep_file = o.config;
    WriteTextAtomically(slurm.script, SlurmArrayScript(spec, options, slurm));
    spdlog::info("sweep: {} written ({} array tasks); submit it with: sbatch {}", slurm.script,
                 spec.runs.size(), slurm.script);
    return 0;
  }
  if (o.summary_only) {
    WriteSweepSummary(spec, options);
    spdlog::info("sweep: {}/summary.md", options.out);
    return 0;
  }
  if (o.run >= 0) return RunSweepRun(spec, o.run, options);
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
  cmd->add_option("--threads", o->threads, "env.threads of each run (default: cores / jobs)")
      ->check(InRange(1, 1024));
  cmd->add_option("--run", o->run, "run only the run of this index (0-based; a Slurm array "
                                   "task), without the summary")
      ->check(InRange(0, 1e6));
  cmd->add_flag("--summary-only", o->summary_only,
                "write summary.csv/.md/.png from the finished runs (after a Slurm array)");
  cmd->add_option("--slurm", o->slurm.script,
                  "write a Slurm job-array script (one task per run) to this file and exit");
  cmd->add_option("--slurm-cpus", o->slurm.cpus_per_task, "cpus per array task (= env.threads)")
      ->capture_default_str()
      ->check(InRange(1, 1024));
  cmd->add_option("--slurm-time", o->slurm.time, "time limit per array task")
      ->capture_default_str();
  cmd->add_option("--slurm-partition", o->slurm.partition, "partition (default: the cluster's)");
  cmd->callback([o]() {
    const int rc = RunSweepCommand(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace hmloco::app
