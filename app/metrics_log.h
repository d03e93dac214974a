// metrics.csv of a training run: one row per iteration, flushed as written, so a crash loses at
// most the row being written (the plot reader ignores a truncated last line).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "rl/runner.h"

namespace hmloco::app {

class MetricsLog {
 public:
  // A new run (resumed_iteration 0) starts a new file. A resume at iteration N keeps the rows
  // of iterations 1..N of an existing file with the same header (or the same columns in another
  // order: those rows are rewritten in the new order) and appends after them; rows
  // written after the checkpoint (a run killed between two saves, or a resume from an older
  // model_N.h5) are dropped from it, so no iteration appears twice. Whatever is replaced (an
  // existing file of another header, or the rows dropped) is kept whole as metrics.csv.old (or
  // .old.1, .old.2, ...: never overwritten).
  // Columns: the fixed ones, then the episode names, then the env's gauge names.
  MetricsLog(const std::string& path, const std::vector<std::string>& episode_names,
             const std::vector<std::string>& gauge_names = {}, int resumed_iteration = 0);
  ~MetricsLog();
  MetricsLog(const MetricsLog&) = delete;
  MetricsLog& operator=(const MetricsLog&) = delete;

  void Write(const rl::IterationLog& log);
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
};

}  // namespace hmloco::app
