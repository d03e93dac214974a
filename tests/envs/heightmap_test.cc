// Heightmap grid arithmetic, the ground-truth sampler (against mj_ray and analytic ramps), the
// noisy source's statistics and the source registry.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/heightmap/heightmap_source.h"
#include "envs/heightmap/noisy_heightmap_source.h"
#include "envs/scene.h"
#include "tests/envs/env_test_config.h"

namespace hmloco {
namespace {

HeightmapConfig GridConfig(double length, double width, double resolution, double offset_x) {
  HeightmapConfig c;
  c.length = length;
  c.width = width;
  c.resolution = resolution;
  c.offset_x = offset_x;
  return c;
}

TEST(HeightmapGrid, DefaultIs15By11) {
  const HeightmapGrid g = HeightmapGrid::FromConfig(HeightmapConfig{});
  EXPECT_EQ(g.nx, 15);
  EXPECT_EQ(g.ny, 11);
  EXPECT_EQ(g.num_points(), 165);
  EXPECT_EQ(g.points.cols(), 165);
}

TEST(HeightmapGrid, PointsPerAxisRoundExtentOverResolution) {
  struct Case {
    double length, width, resolution;
    int nx, ny;
  };
  const Case cases[] = {
      {0.98, 0.70, 0.05, 21, 15},                             // 19.6 -> 20 cells, 14 cells
      {0.98, 0.70, 0.07, 15, 11}, {0.98, 0.70, 0.10, 11, 8},  // 9.8 -> 10, 7
      {1.00, 0.76, 0.07, 15, 12},                             // 14.29 -> 14, 10.86 -> 11
      {1.62, 1.04, 0.10, 17, 11},                             // 16.2 -> 16, 10.4 -> 10
      {0.30, 0.12, 0.05, 7, 3},                               // 2.4 -> 2
  };
  for (const Case& k : cases) {
    const HeightmapGrid g =
        HeightmapGrid::FromConfig(GridConfig(k.length, k.width, k.resolution, 0));
    EXPECT_EQ(g.nx, k.nx) << k.length << " at " << k.resolution;
    EXPECT_EQ(g.ny, k.ny) << k.width << " at " << k.resolution;
    EXPECT_NEAR(g.length, (k.nx - 1) * k.resolution, 1e-12);
    EXPECT_NEAR(g.width, (k.ny - 1) * k.resolution, 1e-12);
  }
}

TEST(HeightmapGrid, PointOrderAndPositions) {
  for (double res : {0.05, 0.07, 0.1}) {
    const HeightmapGrid g = HeightmapGrid::FromConfig(GridConfig(0.98, 0.70, res, 0.2));
    // index = iy * nx + ix; ix forward from the rear edge, iy left from the right edge.
    EXPECT_NEAR(g.points(0, 0), 0.2 - 0.5 * g.length, 1e-12);
    EXPECT_NEAR(g.points(1, 0), -0.5 * g.width, 1e-12);
    EXPECT_NEAR(g.points(0, 1) - g.points(0, 0), res, 1e-12);
    EXPECT_NEAR(g.points(1, 1), g.points(1, 0), 1e-12);
    EXPECT_NEAR(g.points(1, g.nx) - g.points(1, 0), res, 1e-12);
    EXPECT_NEAR(g.points(0, g.nx), g.points(0, 0), 1e-12);
    EXPECT_NEAR(g.points(0, g.num_points() - 1), 0.2 + 0.5 * g.length, 1e-12);
    EXPECT_NEAR(g.points(1, g.num_points() - 1), 0.5 * g.width, 1e-12);
    const Eigen::Vector2d centroid = g.points.rowwise().mean();
    EXPECT_NEAR(centroid.x(), 0.2, 1e-12);
    EXPECT_NEAR(centroid.y(), 0.0, 1e-12);
  }
}

TEST(HeightmapGrid, RejectsNonPositiveExtents) {
  for (auto [config, path] : {std::pair{GridConfig(0.98, 0.7, 0.0, 0), "heightmap.resolution"},
                              std::pair{GridConfig(-1, 0.7, 0.07, 0), "heightmap.length"},
                              std::pair{GridConfig(0.98, 0.0, 0.07, 0), "heightmap.width"}}) {
    try {
      HeightmapGrid::FromConfig(config);
      ADD_FAILURE() << "accepted " << path;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), path);
    }
  }
}

TerrainConfig SlopeTerrain() {
  TerrainConfig c;
  c.types = {"slope_up", "flat"};
  c.num_levels = 2;
  c.tile_size = 8.0;
  c.resolution = 0.05;
  c.border = 0.5;
  return c;
}

TEST(GroundTruthHeightmap, ValuesAreRelativeToTheBaseAndClipped) {
  const TerrainMap terrain(SlopeTerrain());
  const HeightmapConfig config;
  const HeightmapGrid grid = HeightmapGrid::FromConfig(config);
  const Eigen::Vector2d flat = terrain.TileCenter(1, 1);
  Eigen::VectorXd out(grid.num_points());
  SampleGroundTruthHeightmap(terrain, grid, config, {flat.x(), flat.y(), 0.78}, 0.3, out.data());
  EXPECT_NEAR(out.cwiseAbs().maxCoeff(), 0.0, 1e-12);  // standing at the nominal height reads 0
  SampleGroundTruthHeightmap(terrain, grid, config, {flat.x(), flat.y(), 0.5}, 0.3, out.data());
  EXPECT_NEAR(out.minCoeff(), 0.28, 1e-12);
  EXPECT_NEAR(out.maxCoeff(), 0.28, 1e-12);
  SampleGroundTruthHeightmap(terrain, grid, config, {flat.x(), flat.y(), 9.0}, 0.3, out.data());
  EXPECT_EQ(out.maxCoeff(), -config.clip);
}

// The slope_up pit at difficulty 1 rises at 0.4 m/m towards -x on its west side. Yawed 0 the
// robot sees it rise backwards (along -x); yawed +90 deg (facing +y) its left, +y, is world -x.
TEST(GroundTruthHeightmap, GridTurnsWithTheBaseYaw) {
  const TerrainMap terrain(SlopeTerrain());
  const HeightmapConfig config;
  const HeightmapGrid grid = HeightmapGrid::FromConfig(config);
  const Eigen::Vector2d c = terrain.TileCenter(1, 0);
  const Eigen::Vector3d base(c.x() - 2.5, c.y(), terrain.Height(c.x() - 2.5, c.y()) + 0.78);
  const double rise = 0.4 * config.resolution;  // per grid step
  Eigen::VectorXd yaw0(grid.num_points()), yaw90(grid.num_points());
  SampleGroundTruthHeightmap(terrain, grid, config, base, 0.0, yaw0.data());
  SampleGroundTruthHeightmap(terrain, grid, config, base, M_PI / 2, yaw90.data());
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      const int i = iy * grid.nx + ix;
      if (ix + 1 < grid.nx) {
        EXPECT_NEAR(yaw0[i] - yaw0[i + 1], rise, 1e-6);  // rises backwards
        EXPECT_NEAR(yaw90[i + 1], yaw90[i], 1e-6);
      }
      if (iy + 1 < grid.ny) {
        EXPECT_NEAR(yaw0[i + grid.nx], yaw0[i], 1e-6);           // level sideways
        EXPECT_NEAR(yaw90[i + grid.nx] - yaw90[i], rise, 1e-6);  // rises to the left
      }
    }
  }
  // Under the base itself the value is base_offset - 0.78 + (height there - height under base).
  const double x_back = grid.points(0, 0);
  EXPECT_NEAR(yaw0[0], -0.4 * x_back, 1e-6);
}

// Vertical mj_ray from above each grid point of robots at random poses on a mixed terrain.
TEST(GroundTruthHeightmap, AgreesWithMjRay) {
  const TerrainConfig tc = testing::MixedTerrainConfig(2, 4.0, 5);
  const TerrainMap terrain(tc);
  RobotConfig robot;
  robot.mjcf = "tests/data/tiny_robot.xml";
  const MjModelPtr m = BuildSceneModel(robot, SimConfig{}, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const mjtByte terrain_group[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  const HeightmapConfig config;
  const HeightmapGrid grid = HeightmapGrid::FromConfig(config);
  std::mt19937_64 rng(3);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  Eigen::VectorXd out(grid.num_points());
  double worst = 0.0;
  int off_level = 0;  // points between two step levels of a stairs tile (on risers)
  for (int pose = 0; pose < 60; ++pose) {
    const int level = pose % 2, column = (pose / 2) % 4;
    const Eigen::Vector2d c = terrain.TileCenter(level, column);
    const Eigen::Vector3d base(c.x() + uniform(-1.3, 1.3), c.y() + uniform(-1.3, 1.3),
                               uniform(0.4, 1.0));
    const double yaw = uniform(-M_PI, M_PI);
    SampleGroundTruthHeightmap(terrain, grid, config, base, yaw, out.data());
    for (int i = 0; i < grid.num_points(); ++i) {
      const Eigen::Vector2d p = base.head<2>() + Eigen::Rotation2Dd(yaw) * grid.points.col(i);
      const mjtNum pnt[3] = {p.x(), p.y(), 3.0}, vec[3] = {0, 0, -1};
      int geom = -1;  // 2.2.2's mj_ray writes it unconditionally
      const mjtNum dist = mj_ray(m.get(), d.get(), pnt, vec, terrain_group, 1, -1, &geom);
      ASSERT_GE(geom, 0);
      const double expected = std::clamp(3.0 - dist - base.z() + config.base_offset, -1.0, 1.0);
      worst = std::max(worst, std::abs(out[i] - expected));
      if (column == 0 || column == 3) {
        const double steps = (3.0 - dist) / (level == 0 ? tc.step_min : tc.step_max);
        off_level += std::abs(steps - std::round(steps)) > 0.05;
      }
    }
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(off_level, 50);
}

// A flat world, num_envs robots at the nominal height: the ground truth is 0 everywhere, so
// the noisy source's output is pure noise.
struct FlatWorld {
  explicit FlatWorld(int num_envs, HeightmapNoiseConfig noise, unsigned seed = 1) {
    terrain_config.mode = "plane";
    terrain = std::make_unique<TerrainMap>(terrain_config);
    config.noise = noise;
    config.missing_value = -0.5;
    grid = HeightmapGrid::FromConfig(config);
    states.resize(num_envs);
    for (int i = 0; i < num_envs; ++i) {
      states[i].base_pos_w = {0.3 * i, -0.1 * i, 0.78};
      states[i].base_yaw = 0.1 * i;
    }
    context.terrain = terrain.get();
    context.grid = &grid;
    context.config = &config;
    context.states = &states;
    context.num_envs = num_envs;
    context.seed = seed;
    out.setZero(grid.num_points(), num_envs);
  }
  std::unique_ptr<HeightmapSource> Make(const std::string& name) {
    std::unique_ptr<HeightmapSource> s = MakeHeightmapSource(name, context);
    s->Allocate(context);
    return s;
  }

  TerrainConfig terrain_config;
  std::unique_ptr<TerrainMap> terrain;
  HeightmapConfig config;
  HeightmapGrid grid;
  std::vector<RobotState> states;
  HeightmapContext context;
  Eigen::MatrixXd out;  // (num_points x num_envs)
};

TEST(GroundTruthSource, FillsEveryEnvFromItsState) {
  TerrainConfig tc = SlopeTerrain();
  const TerrainMap terrain(tc);
  FlatWorld w(8, {});
  w.context.terrain = &terrain;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2d c = terrain.TileCenter(i % 2, 0);
    w.states[i].base_pos_w = {c.x() + 0.4 * i - 1.5, c.y() + 0.2 * i, 0.9};
  }
  auto source = w.Make("ground_truth");
  source->Compute(w.out);
  Eigen::VectorXd expected(w.grid.num_points());
  for (int i = 0; i < 8; ++i) {
    SampleGroundTruthHeightmap(terrain, w.grid, w.config, w.states[i].base_pos_w,
                               w.states[i].base_yaw, expected.data());
    EXPECT_EQ(w.out.col(i), expected) << "env " << i;
  }
}

TEST(NoisySource, PerCellNoiseHasTheConfiguredStd) {
  HeightmapNoiseConfig noise;
  noise.std = 0.03;
  FlatWorld w(64, noise);
  auto source = w.Make("noisy");
  double sum = 0, sum2 = 0;
  long n = 0;
  for (int step = 0; step < 10; ++step) {
    source->Compute(w.out);
    sum += w.out.sum();
    sum2 += w.out.squaredNorm();
    n += w.out.size();
  }
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(std, 0.03, 0.03 * 0.03);
}

TEST(NoisySource, DropoutsAndOutliersHaveTheConfiguredShare) {
  HeightmapNoiseConfig noise;
  noise.dropout_prob = 0.2;
  noise.outlier_prob = 0.1;
  noise.outlier_scale = 0.2;
  FlatWorld w(64, noise);
  auto source = w.Make("noisy");
  long missing = 0, outliers = 0, n = 0;
  double outlier_abs = 0;
  for (int step = 0; step < 10; ++step) {
    source->Compute(w.out);
    for (Eigen::Index i = 0; i < w.out.size(); ++i) {
      const double v = w.out.data()[i];
      ++n;
      if (v == -0.5) {
        ++missing;
      } else if (v != 0.0) {
        ++outliers;
        outlier_abs += std::abs(v);
        ASSERT_LE(std::abs(v), 0.2);
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(missing) / n, 0.2, 0.01);
  // Outliers survive where no dropout replaced them: 0.1 x 0.8.
  EXPECT_NEAR(static_cast<double>(outliers) / n, 0.08, 0.01);
  EXPECT_NEAR(outlier_abs / outliers, 0.1, 0.01);  // uniform in +-0.2
}

TEST(NoisySource, OffsetIsConstantWithinAnEpisodeAndRedrawnAtReset) {
  HeightmapNoiseConfig noise;
  noise.offset_std = 0.1;
  const int num_envs = 400;
  FlatWorld w(num_envs, noise);
  auto source = w.Make("noisy");
  source->Compute(w.out);
  const Eigen::MatrixXd first = w.out;
  for (int env = 0; env < num_envs; ++env) {
    // One value per env, over all its cells.
    EXPECT_NEAR(first.col(env).maxCoeff(), first.col(env).minCoeff(), 1e-15);
  }
  const double std = std::sqrt(first.row(0).squaredNorm() / num_envs);
  EXPECT_NEAR(std, 0.1, 0.015);
  for (int step = 0; step < 5; ++step) source->Compute(w.out);
  EXPECT_EQ(w.out, first);  // no drift configured: constant through the episode
  source->Reset(7);
  source->Compute(w.out);
  EXPECT_NE(w.out(0, 7), first(0, 7));
  for (int env = 0; env < num_envs; ++env) {
    if (env != 7) {
      EXPECT_EQ(w.out.col(env), first.col(env)) << env;
    }
  }
}

TEST(NoisySource, DriftIsARandomWalkOfTheOffset) {
  HeightmapNoiseConfig noise;
  noise.drift_std = 0.01;
  const int num_envs = 400, steps = 100;
  FlatWorld w(num_envs, noise);
  auto source = w.Make("noisy");
  for (int step = 0; step < steps; ++step) source->Compute(w.out);
  // After k steps the offset has std drift_std * sqrt(k).
  const double std = std::sqrt(w.out.row(0).squaredNorm() / num_envs);
  EXPECT_NEAR(std, 0.01 * std::sqrt(steps), 0.015);
  source->Compute(w.out);
  const Eigen::MatrixXd before = w.out;
  source->Compute(w.out);
  const double step_std = std::sqrt((w.out.row(0) - before.row(0)).squaredNorm() / num_envs);
  EXPECT_NEAR(step_std, 0.01, 0.0015);
}

// The shift samples the exact heights at grid points displaced in the robot's plane: on a slope
// the values are the ground truth at the displaced base, exactly; the displacement is per
// episode (drawn at Reset) with the configured std, and the jitter moves it every step.
TEST(NoisySource, ShiftSamplesTheTerrainAtADisplacedGrid) {
  const TerrainMap terrain(SlopeTerrain());
  HeightmapNoiseConfig noise;
  noise.shift_std = 0.05;
  const int num_envs = 400;
  FlatWorld w(num_envs, noise);
  w.context.terrain = &terrain;
  const Eigen::Vector2d slope = terrain.TileCenter(1, 0);  // slope_up (column 0), top level
  for (int i = 0; i < num_envs; ++i) {
    w.states[i].base_pos_w = {slope.x() + 1.0 + 0.002 * i, slope.y() - 0.5, 0.9};
    w.states[i].base_yaw = 0.01 * i;
  }
  auto source = w.Make("noisy");
  auto* noisy = dynamic_cast<NoisyHeightmapSource*>(source.get());
  ASSERT_NE(noisy, nullptr);
  source->Compute(w.out);
  const Eigen::MatrixXd first = w.out;
  Eigen::VectorXd expected(w.grid.num_points()), exact(w.grid.num_points());
  double sum2 = 0.0;
  int differs = 0;
  for (int i = 0; i < num_envs; ++i) {
    const RobotState& st = w.states[i];
    const Eigen::Vector2d d = noisy->shift(i);
    sum2 += d.squaredNorm();
    const double c = std::cos(st.base_yaw), s = std::sin(st.base_yaw);
    const Eigen::Vector3d at = st.base_pos_w + Eigen::Vector3d(c * d.x() - s * d.y(),
                                                               s * d.x() + c * d.y(), 0.0);
    SampleGroundTruthHeightmap(terrain, w.grid, w.config, at, st.base_yaw, expected.data());
    EXPECT_LT((w.out.col(i) - expected).cwiseAbs().maxCoeff(), 1e-12) << "env " << i;
    SampleGroundTruthHeightmap(terrain, w.grid, w.config, st.base_pos_w, st.base_yaw,
                               exact.data());
    differs += (w.out.col(i) - exact).cwiseAbs().maxCoeff() > 1e-6;
  }
  EXPECT_NEAR(std::sqrt(sum2 / (2 * num_envs)), 0.05, 0.005);  // per axis
  // On the slope a displaced grid reads other heights (a grid wholly on the flat top does not).
  EXPECT_GT(differs, num_envs / 2);
  source->Compute(w.out);
  EXPECT_EQ(w.out, first);  // no jitter: the same displacement all episode
  const Eigen::Vector2d before = noisy->shift(3);
  source->Reset(3);
  EXPECT_NE(noisy->shift(3), before);

  w.config.noise.shift_std = 0.0;
  w.config.noise.shift_jitter_std = 0.03;
  auto jittered = w.Make("noisy");
  jittered->Compute(w.out);
  const Eigen::MatrixXd a = w.out;
  jittered->Compute(w.out);
  EXPECT_NE(w.out, a);  // a new displacement every step
}

TEST(NoisySource, SameSeedSameValuesAnyThreadCount) {
  HeightmapNoiseConfig noise;
  noise.std = 0.02;
  noise.offset_std = 0.05;
  noise.outlier_prob = 0.05;
  noise.dropout_prob = 0.05;
  noise.drift_std = 0.002;
  noise.shift_std = 0.03;
  noise.shift_jitter_std = 0.01;
  auto run = [&](int threads, unsigned seed) {
    omp_set_num_threads(threads);
    FlatWorld w(16, noise, seed);
    auto source = w.Make("noisy");
    for (int step = 0; step < 5; ++step) {
      source->Compute(w.out);
      source->Reset(step);
    }
    source->Compute(w.out);
    return Eigen::MatrixXd(w.out);
  };
  const int saved = omp_get_max_threads();
  const Eigen::MatrixXd one = run(1, 4), two = run(2, 4), other = run(2, 5);
  omp_set_num_threads(saved);
  EXPECT_EQ(one, two);
  EXPECT_NE(one, other);
}

TEST(NoisySource, RejectsInvalidNoise) {
  HeightmapNoiseConfig noise;
  noise.std = -0.1;
  FlatWorld w(2, noise);
  try {
    w.Make("noisy");
    ADD_FAILURE() << "negative std accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "heightmap.noise.std");
  }
  w.config.noise = {};
  w.config.noise.dropout_prob = 1.5;
  try {
    w.Make("noisy");
    ADD_FAILURE() << "probability 1.5 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "heightmap.noise.dropout_prob");
  }
}

TEST(HeightmapRegistry, UnknownNameListsKnownSources) {
  FlatWorld w(1, {});
  try {
    MakeHeightmapSource("lidar_magic", w.context);
    ADD_FAILURE() << "unknown source accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "heightmap.source");
    const std::string message = e.what();
    EXPECT_NE(message.find("'lidar_magic'"), std::string::npos);
    EXPECT_NE(message.find("ground_truth"), std::string::npos);
    EXPECT_NE(message.find("noisy"), std::string::npos);
  }
}

// A source registered from outside (as perception/ registers eds) is found by name.
class ConstantSource : public HeightmapSource {
 public:
  void Reset(int env) override {}
  void Compute(Eigen::Ref<Eigen::MatrixXd> out) override { out.setConstant(0.25); }
};

TEST(HeightmapRegistry, BuiltinsAndRegisteredSourcesAreBuilt) {
  EXPECT_EQ(HeightmapSourceRegistry().count("ground_truth"), 1u);
  EXPECT_EQ(HeightmapSourceRegistry().count("noisy"), 1u);
  RegisterHeightmapSource("constant_for_test", [](const HeightmapContext&) {
    return std::unique_ptr<HeightmapSource>(std::make_unique<ConstantSource>());
  });
  FlatWorld w(3, {});
  for (const auto& [name, factory] : HeightmapSourceRegistry()) {
    auto source = w.Make(name);
    source->Reset(0);
    w.out.setConstant(NAN);
    source->Compute(w.out);
    EXPECT_TRUE(w.out.allFinite()) << name;
  }
  w.Make("constant_for_test")->Compute(w.out);
  EXPECT_EQ(w.out(0, 0), 0.25);
}

}  // namespace
}  // namespace hmloco
