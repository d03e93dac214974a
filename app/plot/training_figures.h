// The figures of a training run, from its metrics.csv: training.png (reward, episode length,
// tracking errors, terrain level, fall rate, losses, KL, learning rate, action std, episode ends,
// timing) and rewards.png (one panel per reward term). Panels appear only for present columns.
#pragma once

#include <string>
#include <vector>

#include "app/plot/line_chart.h"
#include "app/plot/metrics_csv.h"

namespace hmloco::plot {

// The x axis of a run's curves: env_steps, else iteration, else the row number.
struct RunAxis {
  std::string label;
  std::vector<double> values;
};
RunAxis TrainingAxis(const MetricsTable& table);

std::vector<Panel> TrainingPanels(const MetricsTable& table);
// One panel per "reward/<term>" column, titled <term>.
std::vector<Panel> RewardPanels(const MetricsTable& table);

// Reads run_dir/metrics.csv and writes training.png, and rewards.png when the run logged reward
// terms, into out_dir (created when missing). Returns the paths written. Throws
// std::runtime_error naming run_dir/metrics.csv when it is missing or malformed.
std::vector<std::string> WriteTrainingFigures(const std::string& run_dir,
                                              const std::string& out_dir);

}  // namespace hmloco::plot
