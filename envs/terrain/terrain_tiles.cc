#include "envs/terrain/terrain_tiles.h"

#include <algorithm>
#include <cmath>

#include "envs/terrain/uniform_rng.h"

namespace hmloco {
namespace {

// Node coordinates are multiples of the resolution; the tolerance keeps a node lying exactly on a
// ring or platform edge on the same side whatever the rounding.
constexpr double kEps = 1e-9;
// Share of the area outside the platform covered by box footprints (before overlaps).
constexpr double kBoxCoverage = 0.35;

double Lerp(double lo, double hi, double t) { return lo + t * (hi - lo); }

// Calls f(r, c, u, v) for every node of the tile: (u, v) = local (x, y) from the tile centre.
template <typename F>
void ForEachNode(int cells, double resolution, F&& f) {
  const double half_cells = 0.5 * cells;
  for (int c = 0; c <= cells; ++c) {
    const double u = (c - half_cells) * resolution;
    for (int r = 0; r <= cells; ++r) f(r, c, u, (r - half_cells) * resolution);
  }
}

double Chebyshev(double u, double v) { return std::max(std::abs(u), std::abs(v)); }

void Slope(bool up, double rise, double half, double platform_half, int cells, double resolution,
           Eigen::Ref<Eigen::MatrixXf> out) {
  const double depth = rise * (half - platform_half);  // platform below (up) or above the edge
  ForEachNode(cells, resolution, [&](int r, int c, double u, double v) {
    const double outward = std::max(0.0, Chebyshev(u, v) - platform_half);
    out(r, c) = static_cast<float>(up ? -depth + rise * outward : depth - rise * outward);
  });
}

void Stairs(bool up, double step, double tread, double half, double platform_half, int cells,
            double resolution, Eigen::Ref<Eigen::MatrixXf> out) {
  const int num_steps = static_cast<int>(std::floor((half - platform_half) / tread + kEps));
  ForEachNode(cells, resolution, [&](int r, int c, double u, double v) {
    const double outward = Chebyshev(u, v) - platform_half;
    // Ring k covers outward in ((k - 1) tread, k tread]; the outermost ring runs to the edge.
    const int ring = outward <= kEps
                         ? 0
                         : std::min(num_steps, static_cast<int>(std::ceil(outward / tread - kEps)));
    out(r, c) = static_cast<float>((up ? ring - num_steps : num_steps - ring) * step);
  });
}

void Rough(double peak_to_peak, double lattice, double half, double platform_half, int cells,
           double resolution, UniformRng& rng, Eigen::Ref<Eigen::MatrixXf> out) {
  const int n = static_cast<int>(std::ceil(2.0 * half / lattice - kEps)) + 1;  // lattice points
  Eigen::MatrixXd noise(n, n);  // (n along y x n along x)
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) noise(i, j) = rng.Uniform(-0.5, 0.5) * peak_to_peak;
  }
  ForEachNode(cells, resolution, [&](int r, int c, double u, double v) {
    if (Chebyshev(u, v) <= platform_half + kEps) {
      out(r, c) = 0.0f;
      return;
    }
    const double gx = (u + half) / lattice, gy = (v + half) / lattice;
    const int j = std::clamp(static_cast<int>(gx), 0, n - 2);
    const int i = std::clamp(static_cast<int>(gy), 0, n - 2);
    const double fx = gx - j, fy = gy - i;
    const double h = (1 - fy) * ((1 - fx) * noise(i, j) + fx * noise(i, j + 1)) +
                     fy * ((1 - fx) * noise(i + 1, j) + fx * noise(i + 1, j + 1));
    out(r, c) = static_cast<float>(h);
  });
}

void Boxes(const TerrainConfig& config, double max_height, double half, double platform_half,
           int cells, double resolution, UniformRng& rng, Eigen::Ref<Eigen::MatrixXf> out) {
  out.setZero();
  const double mean_edge = 0.5 * (config.box_size_min + config.box_size_max);
  const double free_area = 4.0 * (half * half - platform_half * platform_half);
  const int count =
      static_cast<int>(std::lround(kBoxCoverage * free_area / (mean_edge * mean_edge)));
  // The heightfield ramps a box's side over one cell: keep that ramp off the platform.
  const double clearance = platform_half + resolution;
  const double half_cells = 0.5 * cells;
  for (int b = 0; b < count; ++b) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double hx = 0.5 * rng.Uniform(config.box_size_min, config.box_size_max);
      const double hy = 0.5 * rng.Uniform(config.box_size_min, config.box_size_max);
      if (hx >= half || hy >= half) break;  // boxes larger than the tile are left out
      const double cx = rng.Uniform(-half + hx, half - hx);
      const double cy = rng.Uniform(-half + hy, half - hy);
      const double height = rng.Uniform(0.5, 1.0) * max_height;
      if (std::abs(cx) - hx <= clearance && std::abs(cy) - hy <= clearance) continue;
      // Nodes inside the footprint; overlapping boxes keep the taller top.
      const int c0 = std::max(0, static_cast<int>(std::ceil((cx - hx) / resolution + half_cells)));
      const int c1 =
          std::min(cells, static_cast<int>(std::floor((cx + hx) / resolution + half_cells)));
      const int r0 = std::max(0, static_cast<int>(std::ceil((cy - hy) / resolution + half_cells)));
      const int r1 =
          std::min(cells, static_cast<int>(std::floor((cy + hy) / resolution + half_cells)));
      for (int c = c0; c <= c1; ++c) {
        for (int r = r0; r <= r1; ++r) out(r, c) = std::max(out(r, c), static_cast<float>(height));
      }
      break;
    }
  }
}

}  // namespace

TileParams TileParams::At(const TerrainConfig& config, double difficulty) {
  TileParams p;
  p.slope_rise = Lerp(config.slope_rise_min, config.slope_rise_max, difficulty);
  p.rough = Lerp(config.rough_min, config.rough_max, difficulty);
  p.step = Lerp(config.step_min, config.step_max, difficulty);
  p.box = Lerp(config.box_min, config.box_max, difficulty);
  return p;
}

void GenerateTile(TerrainType type, const TerrainConfig& config, const TileParams& params,
                  int cells, double resolution, uint64_t seed, Eigen::Ref<Eigen::MatrixXf> out) {
  const double half = 0.5 * cells * resolution;
  const double platform_half = 0.5 * config.platform;
  UniformRng rng(seed);
  switch (type) {
    case TerrainType::kFlat:
      out.setZero();
      break;
    case TerrainType::kSlopeUp:
    case TerrainType::kSlopeDown:
      Slope(type == TerrainType::kSlopeUp, params.slope_rise, half, platform_half, cells,
            resolution, out);
      break;
    case TerrainType::kStairsUp:
    case TerrainType::kStairsDown:
      Stairs(type == TerrainType::kStairsUp, params.step, config.tread, half, platform_half, cells,
             resolution, out);
      break;
    case TerrainType::kRough:
      Rough(params.rough, config.rough_cell, half, platform_half, cells, resolution, rng, out);
      break;
    case TerrainType::kBoxes:
      Boxes(config, params.box, half, platform_half, cells, resolution, rng, out);
      break;
  }
}

}  // namespace hmloco
