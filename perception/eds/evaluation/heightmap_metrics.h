// Error statistics of predicted against ground-truth heightmaps (docs/design.md, Perception: MAE and
// also RMSE, P95, per-terrain-type MAE, a per-cell error map and edge-band MAE), accumulated one
// frame at a time so `eval-eds` and the trainer's validation pass share one definition.
//
// Heightmaps are num_points vectors in metres in the point order of envs/heightmap/heightmap_grid.h
// (index iy * nx + ix); every statistic is reported in cm. The error of a cell is pred - target.
//   within_k:   share of cells with |error| <= k cm
//   P95:        nearest rank (the smallest e with at least 95 % of cells at |error| <= e), from a
//               histogram of 0.001 cm bins up to 50 cm (exact values beyond), so within 0.001 cm
//   edge band:  cells whose ground-truth height differs from a 4-neighbour's by more than
//               edge_threshold, together with that neighbour (EdgeBand)
//   time bins:  frames by time since their episode started, [edge_i, edge_{i+1}), the last bin
//               open-ended
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "envs/heightmap/grid_shape.h"

namespace hmloco::eds {

struct HeightmapMetricsOptions {
  GridShape grid;  // the dataset's
  double edge_threshold = 0.05;  // m
  // Lower edges of the time bins (s), ascending, starting at 0.
  std::vector<double> time_bin_edges = {0.0, 0.5, 1.0, 2.0, 3.2};
  // Terrain type (dataset column of terrain_types) -> name; other types are named "type_<k>".
  std::vector<std::string> terrain_names;
};

struct TimeBinMetrics {
  double t_min = 0.0, t_max = 0.0;  // s; t_max is +infinity for the last bin
  double mae_cm = 0.0;
  int64_t frames = 0;
};

struct TerrainMetrics {
  std::string name;
  double mae_cm = 0.0;
  int64_t frames = 0;
};

struct HeightmapMetricsSummary {
  int64_t frames = 0;
  int64_t cells = 0;  // frames * num_points
  double mae_cm = 0.0, rmse_cm = 0.0, p95_cm = 0.0, bias_cm = 0.0;  // bias: mean signed error
  double within_1cm = 0.0, within_2cm = 0.0, within_5cm = 0.0;      // shares in [0, 1]
  double edge_mae_cm = 0.0;     // over the edge-band cells; 0 when there were none
  int64_t edge_cells = 0;
  double edge_share = 0.0;      // edge-band cells / cells
  std::vector<TerrainMetrics> per_terrain;  // by terrain type, ascending; types seen only
  std::vector<TimeBinMetrics> by_time;      // one per bin, empty bins included (frames 0)
  Eigen::VectorXd cell_mae_cm;   // (num_points) per-cell MAE, grid order
  Eigen::VectorXd cell_bias_cm;  // (num_points) per-cell mean signed error
};

class HeightmapMetrics {
 public:
  // Throws std::invalid_argument for a non-positive grid or badly ordered time bins.
  explicit HeightmapMetrics(const HeightmapMetricsOptions& options);

  // One frame: pred and target (num_points, metres), the frame's terrain type and its time since
  // the episode started (s). Throws std::invalid_argument for a wrong size.
  void Add(const Eigen::Ref<const Eigen::VectorXf>& pred,
           const Eigen::Ref<const Eigen::VectorXf>& target, int terrain_type, double time_s);
  void Clear();

  HeightmapMetricsSummary Summary() const;
  int64_t frames() const { return frames_; }
  double mae_cm() const;  // running MAE, cheap (for validation logs)
  const HeightmapMetricsOptions& options() const { return options_; }

  // 1 for the edge-band cells of a ground-truth heightmap (num_points, grid order), else 0.
  static std::vector<uint8_t> EdgeBand(const Eigen::Ref<const Eigen::VectorXf>& target, int nx,
                                       int ny, double threshold);

 private:
  struct Sum {
    double abs = 0.0;
    int64_t cells = 0, frames = 0;
  };
  int TimeBin(double time_s) const;

  HeightmapMetricsOptions options_;
  int num_points_ = 0;
  int64_t frames_ = 0, cells_ = 0;
  double abs_sum_ = 0.0, sq_sum_ = 0.0, signed_sum_ = 0.0;
  int64_t within_[3] = {0, 0, 0};  // 1, 2, 5 cm
  Sum edge_;
  std::map<int, Sum> terrain_;
  std::vector<Sum> time_;                   // (bins)
  Eigen::VectorXd cell_abs_, cell_signed_;  // (num_points) sums in metres
  std::vector<int64_t> histogram_;          // |error| in kHistogramBin bins up to kHistogramMax
  std::vector<double> overflow_;            // |error| beyond kHistogramMax, metres
  std::vector<uint8_t> band_;               // (num_points) scratch
};

}  // namespace hmloco::eds
