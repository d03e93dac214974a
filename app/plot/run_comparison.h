// Several training runs on one figure (hmloco plot RUN_A RUN_B ...): one panel per metric that
// the runs share, one curve per run in its own colour, on a common x axis (env steps, wall-clock
// or iterations) so runs are compared at equal budget. The curriculum gets one panel per
// terrain type (level/<type>), so a lever that helps stairs and not slopes shows as such.
#pragma once

#include <string>
#include <vector>

#include "app/plot/line_chart.h"
#include "app/plot/metrics_csv.h"

namespace hmloco::plot {

struct ComparedRun {
  std::string label;  // legend entry
  MetricsTable table;
};

// "env_steps" (default), "elapsed_s" or "iteration". Throws std::invalid_argument otherwise.
std::vector<Panel> ComparisonPanels(const std::vector<ComparedRun>& runs, const std::string& x);

// The run's metrics: RUN_DIR/metrics.csv, or the CSV file itself. Label: the directory's name
// (or the file's stem). Throws std::runtime_error naming the path when there is no metrics file.
ComparedRun ReadComparedRun(const std::string& run);

// Writes the comparison of `runs` (labels: `labels` when given, one per run) to out_png.
void WriteComparisonFigure(const std::vector<std::string>& runs,
                           const std::vector<std::string>& labels, const std::string& x,
                           const std::string& out_png);

}  // namespace hmloco::plot
