// Runs an expanded sweep: each run trains (`hmloco train` as a child process, so a failing
// variant cannot take the others down) and is evaluated on every suite entry (`hmloco eval`),
// `jobs` runs at a time. A run's directory OUT/<run>/ holds train/ (the run directory), eval/
// <entry>/eval.json, log.txt (the children's output) and result.json, written last: a run whose
// result.json says "ok" is skipped by the next invocation, so a killed sweep resumes. A failed
// run's result.json records the failing step and the tail of its log. The summary: summary.csv
// (one row per run), summary.md (per variant: mean and seed range) and summary.png (against the
// swept value, one key swept).
#pragma once

#include <string>

#include "app/sweep/sweep_spec.h"

namespace hmloco::app {

struct SweepOptions {
  std::string out;     // the sweep directory
  int jobs = 1;        // runs at a time; each training gets env.threads = cores / jobs
  std::string binary;  // the hmloco executable the children run (default: this process's)
  int threads = 0;     // env.threads of each run (0: cores / jobs)
};

// Returns the number of failed runs.
int RunSweep(const SweepSpec& spec, const SweepOptions& options);
// Runs spec.runs[index] alone (a Slurm array task), unless it finished before; no summary.
// Returns 0 when it finished.
int RunSweepRun(const SweepSpec& spec, int index, const SweepOptions& options);

// Where a Slurm job array runs the sweep: one array task per run.
struct SlurmOptions {
  std::string script;          // the sbatch file to write
  int cpus_per_task = 4;       // each run's env.threads
  std::string time = "04:00:00";
  std::string partition;       // empty: the cluster's default
  std::string sweep_file;      // as given on the command line
};
// The sbatch script of a job array over the sweep's runs (`hmloco sweep --run $SLURM_ARRAY_TASK_ID`
// per task) with, in its header, the commands that submit it and the summary job after it.
std::string SlurmArrayScript(const SweepSpec& spec, const SweepOptions& options,
                             const SlurmOptions& slurm);

// The command lines of a run (for --dry-run), one per line.
std::string DescribeRun(const SweepSpec& spec, const SweepRun& run, const SweepOptions& options);

// Re-reads every run's result.json under options.out and writes summary.csv, summary.md and
// summary.png.
void WriteSweepSummary(const SweepSpec& spec, const SweepOptions& options);

}  // namespace hmloco::app
