#include "perception/eds/evaluation/heightmap_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hmloco::eds {
namespace {

constexpr double kCm = 100.0;
constexpr double kHistogramBin = 1e-5;  // m (0.001 cm)
constexpr double kHistogramMax = 0.5;   // m
constexpr int kHistogramBins = 50000;   // kHistogramMax / kHistogramBin
constexpr double kWithin[3] = {0.01, 0.02, 0.05};  // m

double Mean(double sum, int64_t n) { return n > 0 ? sum / static_cast<double>(n) : 0.0; }

}  // namespace

HeightmapMetrics::HeightmapMetrics(const HeightmapMetricsOptions& options) : options_(options) {
  if (options_.grid.nx <= 0 || options_.grid.ny <= 0) {
    throw std::invalid_argument("HeightmapMetrics: grid " + std::to_string(options_.grid.nx) +
                                " x " + std::to_string(options_.grid.ny) + " is empty");
  }
  const std::vector<double>& edges = options_.time_bin_edges;
  if (edges.empty() || edges[0] != 0.0 || !std::is_sorted(edges.begin(), edges.end()) ||
      std::adjacent_find(edges.begin(), edges.end()) != edges.end()) {
    throw std::invalid_argument(
        "HeightmapMetrics: time_bin_edges must start at 0 and increase strictly");
  }
  num_points_ = options_.grid.nx * options_.grid.ny;
  Clear();
}

void HeightmapMetrics::Clear() {
  frames_ = cells_ = 0;
  abs_sum_ = sq_sum_ = signed_sum_ = 0.0;
  std::fill(std::begin(within_), std::end(within_), 0);
  edge_ = {};
  terrain_.clear();
  time_.assign(options_.time_bin_edges.size(), Sum{});
  cell_abs_.setZero(num_points_);
  cell_signed_.setZero(num_points_);
  histogram_.assign(kHistogramBins, 0);
  overflow_.clear();
}

int HeightmapMetrics::TimeBin(double time_s) const {
  const std::vector<double>& edges = options_.time_bin_edges;
  // The last edge not above time_s; times before 0 (not expected) count into the first bin.
  const auto it = std::upper_bound(edges.begin(), edges.end(), time_s);
  return std::max(0, static_cast<int>(it - edges.begin()) - 1);
}

std::vector<uint8_t> HeightmapMetrics::EdgeBand(const Eigen::Ref<const Eigen::VectorXf>& target,
                                                int nx, int ny, double threshold) {
  if (target.size() != static_cast<Eigen::Index>(nx) * ny) {
    throw std::invalid_argument("HeightmapMetrics::EdgeBand: " + std::to_string(target.size()) +
                                " heights for a " + std::to_string(nx) + " x " +
                                std::to_string(ny) + " grid");
  }
  std::vector<uint8_t> band(target.size(), 0);
  auto pair = [&](int a, int b) {
    if (std::abs(static_cast<double>(target[a]) - target[b]) > threshold) band[a] = band[b] = 1;
  };
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const int i = iy * nx + ix;
      if (ix + 1 < nx) pair(i, i + 1);   // forward neighbour
      if (iy + 1 < ny) pair(i, i + nx);  // left neighbour
    }
  }
  return band;
}

void HeightmapMetrics::Add(const Eigen::Ref<const Eigen::VectorXf>& pred,
                           const Eigen::Ref<const Eigen::VectorXf>& target, int terrain_type,
                           double time_s) {
  if (pred.size() != num_points_ || target.size() != num_points_) {
    throw std::invalid_argument("HeightmapMetrics::Add: pred has " + std::to_string(pred.size()) +
                                " and target " + std::to_string(target.size()) +
                                " values for a grid of " + std::to_string(num_points_));
  }
  band_ = EdgeBand(target, options_.grid.nx, options_.grid.ny, options_.edge_threshold);
  double frame_abs = 0.0, edge_abs = 0.0;
  int64_t edge_cells = 0;
  for (int i = 0; i < num_points_; ++i) {
    const double e = static_cast<double>(pred[i]) - static_cast<double>(target[i]);
    const double a = std::abs(e);
    frame_abs += a;
    sq_sum_ += e * e;
    signed_sum_ += e;
    cell_abs_[i] += a;
    cell_signed_[i] += e;
    for (int k = 0; k < 3; ++k) within_[k] += a <= kWithin[k];
    if (band_[i]) {
      edge_abs += a;
      ++edge_cells;
    }
    if (a < kHistogramMax) {
      ++histogram_[std::min(static_cast<int>(a / kHistogramBin), kHistogramBins - 1)];
    } else {
      overflow_.push_back(a);
    }
  }
  abs_sum_ += frame_abs;
  cells_ += num_points_;
  ++frames_;
  edge_.abs += edge_abs;
  edge_.cells += edge_cells;
  edge_.frames += edge_cells > 0;
  for (Sum* s : {&terrain_[terrain_type], &time_[TimeBin(time_s)]}) {
    s->abs += frame_abs;
    s->cells += num_points_;
    ++s->frames;
  }
}

double HeightmapMetrics::mae_cm() const { return kCm * Mean(abs_sum_, cells_); }

HeightmapMetricsSummary HeightmapMetrics::Summary() const {
  HeightmapMetricsSummary s;
  s.frames = frames_;
  s.cells = cells_;
  s.mae_cm = mae_cm();
  s.rmse_cm = kCm * std::sqrt(Mean(sq_sum_, cells_));
  s.bias_cm = kCm * Mean(signed_sum_, cells_);
  s.within_1cm = Mean(static_cast<double>(within_[0]), cells_);
  s.within_2cm = Mean(static_cast<double>(within_[1]), cells_);
  s.within_5cm = Mean(static_cast<double>(within_[2]), cells_);
  s.edge_mae_cm = kCm * Mean(edge_.abs, edge_.cells);
  s.edge_cells = edge_.cells;
  s.edge_share = Mean(static_cast<double>(edge_.cells), cells_);

  if (cells_ > 0) {
    // Nearest rank: the k-th smallest |error|, k = ceil(0.95 n); a bin reports its upper edge.
    const int64_t rank = static_cast<int64_t>(std::ceil(0.95 * static_cast<double>(cells_)));
    int64_t seen = 0;
    bool found = false;
    for (int b = 0; b < kHistogramBins && !found; ++b) {
      seen += histogram_[b];
      if (seen >= rank) {
        s.p95_cm = kCm * (b + 1) * kHistogramBin;
        found = true;
      }
    }
    if (!found) {
      std::vector<double> rest = overflow_;
      std::sort(rest.begin(), rest.end());
      s.p95_cm = kCm * rest[static_cast<size_t>(rank - seen - 1)];
    }
  }

  for (const auto& [type, sum] : terrain_) {
    const bool named = type >= 0 && type < static_cast<int>(options_.terrain_names.size());
    s.per_terrain.push_back({named ? options_.terrain_names[type] : "type_" + std::to_string(type),
                             kCm * Mean(sum.abs, sum.cells), sum.frames});
  }
  const std::vector<double>& edges = options_.time_bin_edges;
  for (size_t b = 0; b < edges.size(); ++b) {
    const double t_max =
        b + 1 < edges.size() ? edges[b + 1] : std::numeric_limits<double>::infinity();
    s.by_time.push_back({edges[b], t_max, kCm * Mean(time_[b].abs, time_[b].cells),
                         time_[b].frames});
  }
  const double frames = static_cast<double>(std::max<int64_t>(frames_, 1));
  s.cell_mae_cm = cell_abs_ * (kCm / frames);
  s.cell_bias_cm = cell_signed_ * (kCm / frames);
  return s;
}

}  // namespace hmloco::eds
