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
  // Appends to an existing file when its header equals this run's (a resume); otherwise writes
  // a new file (an existing one with another header is kept as metrics.csv.old).
  // Columns: the fixed ones, then the episode names, then the env's gauge names.
  MetricsLog(const std::string& path, const std::vector<std::string>& episode_names,
             const std::vector<std::string>& gauge_names = {});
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
