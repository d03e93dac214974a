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
};

// Returns the number of failed runs.
int RunSweep(const SweepSpec& spec, const SweepOptions& options);

// The command lines of a run (for --dry-run), one per line.
std::string DescribeRun(const SweepSpec& spec, const SweepRun& run, const SweepOptions& options);

// Re-reads every run's result.json under options.out and writes summary.csv, summary.md and
// summary.png.
void WriteSweepSummary(const SweepSpec& spec, const SweepOptions& options);

}  // namespace hmloco::app
