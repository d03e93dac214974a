// TerrainMap: validation, layout, determinism and the analytic shape of every tile type.
#include <gtest/gtest.h>

#include <cmath>

#include "envs/terrain/terrain_map.h"

namespace hmloco {
namespace {

// Small and fast: 2 levels (difficulty 0 and 1) x every type, 4 m tiles.
TerrainConfig SmallConfig() {
  TerrainConfig c;
  c.mode = "curriculum";
  c.types = AllTerrainTypeNames();
  c.num_levels = 2;
  c.tile_size = 4.0;
  c.resolution = 0.05;
  c.border = 1.0;
  c.platform = 2.0;
  c.seed = 7;
  return c;
}

int Column(const TerrainMap& t, TerrainType type) {
  for (int i = 0; i < t.num_types(); ++i) {
    if (t.type_of_column(i) == type) return i;
  }
  return -1;
}

template <typename F>
void ExpectConfigError(F&& make, const std::string& path) {
  try {
    make();
    ADD_FAILURE() << "no ConfigError for " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
  }
}

TEST(TerrainTypes, NamesRoundTrip) {
  const std::vector<std::string> names = AllTerrainTypeNames();
  ASSERT_EQ(names.size(), 7u);
  for (const std::string& n : names) EXPECT_EQ(TerrainTypeName(TerrainTypeFromName(n)), n);
  ExpectConfigError([] { TerrainTypeFromName("lava"); }, "terrain.types");
}

TEST(TerrainMap, RejectsInvalidConfig) {
  auto with = [](auto change) {
    TerrainConfig c = SmallConfig();
    change(c);
    return c;
  };
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.mode = "moon"; })); },
                    "terrain.mode");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.num_levels = 0; })); },
                    "terrain.num_levels");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.types.clear(); })); },
                    "terrain.types");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.types = {"ice"}; })); },
                    "terrain.types");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.tile_size = -1; })); },
                    "terrain.tile_size");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.resolution = 0; })); },
                    "terrain.resolution");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.rough_min = 0.2; })); },
                    "terrain.rough_min");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.step_max = -0.1; })); },
                    "terrain.step_max");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.tread = 0; })); },
                    "terrain.tread");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.platform = 5; })); },
                    "terrain.platform");
  ExpectConfigError([&] { TerrainMap t(with([](TerrainConfig& c) { c.box_size_min = 2; })); },
                    "terrain.box_size_min");
}

TEST(TerrainMap, PlaneIsFlatEverywhere) {
  TerrainConfig c;
  c.mode = "plane";
  const TerrainMap t(c);
  EXPECT_TRUE(t.is_plane());
  EXPECT_EQ(t.Height(3.0, -100.0), 0.0);
  int level = -1, column = -1;
  EXPECT_TRUE(t.TileAt(55.0, 1.0, &level, &column));
  EXPECT_EQ(level, 0);
  EXPECT_EQ(column, 0);
}

TEST(TerrainMap, LayoutLevelsAlongXTypesAlongY) {
  const TerrainConfig c = SmallConfig();
  const TerrainMap t(c);
  ASSERT_FALSE(t.is_plane());
  EXPECT_EQ(t.num_levels(), 2);
  EXPECT_EQ(t.num_types(), 7);
  // 2 tiles of 80 cells plus 20 border cells on each side, along x; 7 tiles along y.
  EXPECT_EQ(t.ncol(), 2 * 80 + 2 * 20 + 1);
  EXPECT_EQ(t.nrow(), 7 * 80 + 2 * 20 + 1);
  EXPECT_NEAR(t.half_x(), 0.5 * (2 * 4.0 + 2 * 1.0), 1e-12);
  EXPECT_NEAR(t.half_y(), 0.5 * (7 * 4.0 + 2 * 1.0), 1e-12);
  for (int level = 0; level < 2; ++level) {
    for (int column = 0; column < 7; ++column) {
      const Eigen::Vector2d p = t.TileCenter(level, column);
      EXPECT_NEAR(p.x(), -t.half_x() + 1.0 + (level + 0.5) * 4.0, 1e-12);
      EXPECT_NEAR(p.y(), -t.half_y() + 1.0 + (column + 0.5) * 4.0, 1e-12);
      int l = -1, k = -1;
      // Near the corners of the tile, inside.
      for (double dx : {-1.99, 1.99}) {
        for (double dy : {-1.99, 1.99}) {
          ASSERT_TRUE(t.TileAt(p.x() + dx, p.y() + dy, &l, &k));
          EXPECT_EQ(l, level);
          EXPECT_EQ(k, column);
        }
      }
    }
  }
  int l, k;
  EXPECT_FALSE(t.TileAt(-t.half_x() + 0.5, 0.0, &l, &k));  // border
  EXPECT_FALSE(t.TileAt(0.0, t.half_y() + 3.0, &l, &k));   // outside the grid
  EXPECT_EQ(t.Height(t.half_x() + 1.0, 0.0), 0.0);
  EXPECT_EQ(t.Height(-t.half_x() + 0.3, 0.0), 0.0);  // flat border
}

TEST(TerrainMap, SameSeedSameHeightsOtherSeedDiffers) {
  TerrainConfig c = SmallConfig();
  const TerrainMap a(c), b(c);
  EXPECT_TRUE(a.heights() == b.heights());
  c.seed = 8;
  const TerrainMap d(c);
  EXPECT_FALSE(a.heights() == d.heights());
  // Seed-free types do not change with the seed.
  const int stairs = Column(a, TerrainType::kStairsUp);
  const Eigen::Vector2d p = a.TileCenter(1, stairs);
  EXPECT_EQ(a.Height(p.x() + 1.4, p.y()), d.Height(p.x() + 1.4, p.y()));
}

TEST(TerrainMap, HeightAtNodesEqualsGridAndExtremaMatch) {
  const TerrainMap t(SmallConfig());
  const Eigen::MatrixXf& h = t.heights();
  for (int r = 0; r < t.nrow(); r += 7) {
    for (int c = 0; c < t.ncol(); c += 5) {
      const double x = -t.half_x() + c * t.resolution(), y = -t.half_y() + r * t.resolution();
      EXPECT_NEAR(t.Height(x, y), h(r, c), 1e-6);
    }
  }
  EXPECT_EQ(t.min_height(), h.minCoeff());
  EXPECT_EQ(t.max_height(), h.maxCoeff());
  EXPECT_LT(t.min_height(), 0.0);  // the pits of slope_up and stairs_up
  EXPECT_GT(t.max_height(), 0.0);
}

// Height is linear on the triangles (r, c)-(r, c+1)-(r+1, c+1) and (r, c)-(r+1, c)-(r+1, c+1).
TEST(TerrainMap, InterpolatesOnMujocoTriangles) {
  const TerrainMap t(SmallConfig());
  const int rough = Column(t, TerrainType::kRough);
  const Eigen::Vector2d p = t.TileCenter(1, rough);
  const double res = t.resolution();
  const int c = static_cast<int>(std::lround((p.x() + 1.5 + t.half_x()) / res));
  const int r = static_cast<int>(std::lround((p.y() + 1.5 + t.half_y()) / res));
  const Eigen::MatrixXf& h = t.heights();
  const double x0 = -t.half_x() + c * res, y0 = -t.half_y() + r * res;
  // (u, v) = (0.7, 0.2): below the diagonal, on the triangle with node (r, c + 1).
  EXPECT_NEAR(t.Height(x0 + 0.7 * res, y0 + 0.2 * res),
              h(r, c) + 0.7 * (h(r, c + 1) - h(r, c)) + 0.2 * (h(r + 1, c + 1) - h(r, c + 1)),
              1e-6);
  // (u, v) = (0.2, 0.7): above it, on the triangle with node (r + 1, c).
  EXPECT_NEAR(t.Height(x0 + 0.2 * res, y0 + 0.7 * res),
              h(r, c) + 0.7 * (h(r + 1, c) - h(r, c)) + 0.2 * (h(r + 1, c + 1) - h(r + 1, c)),
              1e-6);
}

TEST(TerrainMap, EveryTileHasAFlatCentrePlatform) {
  const TerrainConfig c = SmallConfig();
  const TerrainMap t(c);
  for (int level = 0; level < t.num_levels(); ++level) {
    for (int column = 0; column < t.num_types(); ++column) {
      const Eigen::Vector2d p = t.TileCenter(level, column);
      const double h0 = t.Height(p.x(), p.y());
      for (double dx = -1.0; dx <= 1.0; dx += 0.0625) {
        for (double dy = -1.0; dy <= 1.0; dy += 0.0625) {
          ASSERT_NEAR(t.Height(p.x() + dx, p.y() + dy), h0, 1e-6)
              << TerrainTypeName(t.type_of_column(column)) << " level " << level;
        }
      }
    }
  }
}

TEST(TerrainMap, PyramidSlopesRiseAsConfigured) {
  const TerrainConfig c = SmallConfig();
  const TerrainMap t(c);
  for (int level = 0; level < 2; ++level) {
    const double rise = level == 0 ? c.slope_rise_min : c.slope_rise_max;
    for (TerrainType type : {TerrainType::kSlopeUp, TerrainType::kSlopeDown}) {
      const double sign = type == TerrainType::kSlopeUp ? 1.0 : -1.0;
      const Eigen::Vector2d p = t.TileCenter(level, Column(t, type));
      // Along +x, -y and a diagonal: the height changes by rise per metre beyond the platform.
      EXPECT_NEAR(t.Height(p.x() + 1.8, p.y()) - t.Height(p.x() + 1.1, p.y()), sign * rise * 0.7,
                  1e-5);
      EXPECT_NEAR(t.Height(p.x(), p.y() - 1.9) - t.Height(p.x(), p.y() - 1.3), sign * rise * 0.6,
                  1e-5);
      EXPECT_NEAR(t.Height(p.x() + 1.6, p.y() + 1.6) - t.Height(p.x() + 1.2, p.y() + 1.2),
                  sign * rise * 0.4, 1e-5);
      // The platform is the bottom (up) or the top (down); the tile edge is at 0.
      EXPECT_NEAR(t.Height(p.x(), p.y()), -sign * rise * (2.0 - 1.0), 1e-5);
      EXPECT_NEAR(t.Height(p.x() + 2.0, p.y() + 0.3), 0.0, 1e-5);
    }
  }
}

TEST(TerrainMap, PyramidStairsHaveTheConfiguredRiserAndTread) {
  const TerrainConfig c = SmallConfig();
  const TerrainMap t(c);
  const int num_steps = 3;  // floor((tile / 2 - platform / 2) / tread) = floor(1.0 / 0.3)
  for (int level = 0; level < 2; ++level) {
    const double step = level == 0 ? c.step_min : c.step_max;
    for (TerrainType type : {TerrainType::kStairsUp, TerrainType::kStairsDown}) {
      const double sign = type == TerrainType::kStairsUp ? 1.0 : -1.0;
      const Eigen::Vector2d p = t.TileCenter(level, Column(t, type));
      const double platform = t.Height(p.x(), p.y());
      EXPECT_NEAR(platform, -sign * num_steps * step, 1e-5);
      for (int k = 1; k <= num_steps; ++k) {
        // Middle of ring k (tread 0.3 starting at the platform edge, 1.0 m from the centre),
        // towards -x and +y.
        const double d = 1.0 + (k - 0.5) * c.tread;
        EXPECT_NEAR(t.Height(p.x() - d, p.y() + 0.1), platform + sign * k * step, 1e-5);
        EXPECT_NEAR(t.Height(p.x() + 0.2, p.y() + d), platform + sign * k * step, 1e-5);
        // The tread is flat over its width (the riser occupies the one cell before it).
        const double tread_start = 1.0 + (k - 1) * c.tread + t.resolution();
        EXPECT_NEAR(t.Height(p.x() - tread_start - 0.001, p.y()),
                    t.Height(p.x() - 1.0 - k * c.tread + 0.001, p.y()), 1e-5);
      }
      EXPECT_NEAR(t.Height(p.x() + 1.99, p.y()), 0.0, 1e-5);  // outermost ring at 0
    }
  }
}

TEST(TerrainMap, RoughStaysWithinItsPeakToPeak) {
  const TerrainConfig c = SmallConfig();
  const TerrainMap t(c);
  const int column = Column(t, TerrainType::kRough);
  for (int level = 0; level < 2; ++level) {
    const double amplitude = level == 0 ? c.rough_min : c.rough_max;
    const Eigen::Vector2d p = t.TileCenter(level, column);
    double lo = 1e9, hi = -1e9;
    for (double dx = -1.95; dx <= 1.95; dx += 0.037) {
      for (double dy = -1.95; dy <= 1.95; dy += 0.037) {
        if (std::max(std::abs(dx), std::abs(dy)) <= 1.1) continue;  // platform
        const double h = t.Height(p.x() + dx, p.y() + dy);
        lo = std::min(lo, h);
        hi = std::max(hi, h);
      }
    }
    EXPECT_GE(lo, -0.5 * amplitude - 1e-6);
    EXPECT_LE(hi, 0.5 * amplitude + 1e-6);
    EXPECT_GT(hi - lo, 0.7 * amplitude);  // hundreds of uniform lattice values fill the range
  }
}

TEST(TerrainMap, BoxesHaveConfiguredHeights) {
  const TerrainConfig c = SmallConfig();
  const TerrainMap t(c);
  const int column = Column(t, TerrainType::kBoxes);
  for (int level = 0; level < 2; ++level) {
    const double box = level == 0 ? c.box_min : c.box_max;
    const Eigen::Vector2d p = t.TileCenter(level, column);
    int on_box = 0, total = 0;
    for (double dx = -1.99; dx <= 1.99; dx += 0.05) {
      for (double dy = -1.99; dy <= 1.99; dy += 0.05) {
        const double h = t.Height(p.x() + dx, p.y() + dy);
        ASSERT_GE(h, -1e-6);
        ASSERT_LE(h, box + 1e-6);
        ++total;
        if (h > 0.5 * box - 1e-6) ++on_box;
      }
    }
    EXPECT_GT(on_box, total / 20);
    EXPECT_LT(on_box, total / 2);
  }
}

}  // namespace
}  // namespace hmloco
