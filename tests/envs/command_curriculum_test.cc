// CommandSampler (ranges, standing share, heading mode, resampling period) and
// TerrainCurriculum (initial levels, promote, demote, past the top, plane mode).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "envs/mdp/command_sampler.h"
#include "envs/mdp/terrain_curriculum.h"
#include "envs/terrain/terrain_map.h"

namespace hmloco {
namespace {

CommandConfig Ranges() {
  CommandConfig c;
  c.vx_min = -0.3, c.vx_max = 1.2;
  c.vy_min = -0.4, c.vy_max = 0.1;
  c.wz_min = -0.8, c.wz_max = 0.6;
  c.standing_share = 0.1;
  return c;
}

TEST(CommandSampler, RangesAndStandingShare) {
  const CommandConfig c = Ranges();
  const CommandSampler sampler(c);
  Rng rng(2);
  const int n = 20000;
  int standing = 0;
  double vx_lo = 1e9, vx_hi = -1e9, sum_vx = 0;
  int moving = 0;
  for (int i = 0; i < n; ++i) {
    VelocityCommand cmd;
    sampler.Sample(&rng, &cmd);
    EXPECT_GE(cmd.heading, -M_PI);
    EXPECT_LE(cmd.heading, M_PI);
    if (cmd.standing) {
      ++standing;
      EXPECT_EQ(cmd.vx, 0.0);
      EXPECT_EQ(cmd.vy, 0.0);
      EXPECT_EQ(cmd.wz, 0.0);
      continue;
    }
    ++moving;
    ASSERT_GE(cmd.vx, c.vx_min);
    ASSERT_LT(cmd.vx, c.vx_max);
    ASSERT_GE(cmd.vy, c.vy_min);
    ASSERT_LT(cmd.vy, c.vy_max);
    ASSERT_GE(cmd.wz, c.wz_min);
    ASSERT_LT(cmd.wz, c.wz_max);
    vx_lo = std::min(vx_lo, cmd.vx);
    vx_hi = std::max(vx_hi, cmd.vx);
    sum_vx += cmd.vx;
  }
  // Binomial(n, 0.1): std = sqrt(n p (1 - p)) = 42.
  EXPECT_NEAR(standing, 0.1 * n, 5 * 42);
  EXPECT_NEAR(vx_lo, c.vx_min, 0.01);
  EXPECT_NEAR(vx_hi, c.vx_max, 0.01);
  EXPECT_NEAR(sum_vx / moving, 0.5 * (c.vx_min + c.vx_max), 0.02);
}

TEST(CommandSampler, NoStandingAndAllStanding) {
  CommandConfig c = Ranges();
  Rng rng(4);
  c.standing_share = 0.0;
  for (int i = 0; i < 2000; ++i) {
    VelocityCommand cmd;
    CommandSampler(c).Sample(&rng, &cmd);
    ASSERT_FALSE(cmd.standing);
  }
  c.standing_share = 1.0;
  for (int i = 0; i < 200; ++i) {
    VelocityCommand cmd;
    CommandSampler(c).Sample(&rng, &cmd);
    ASSERT_TRUE(cmd.standing);
  }
}

TEST(CommandSampler, HeadingModeGivesClippedProportionalYawRate) {
  CommandConfig c = Ranges();
  c.heading_mode = true;
  c.heading_stiffness = 0.5;
  const CommandSampler sampler(c);
  struct Case {
    double heading, yaw, wz;
  };
  const Case cases[] = {
      {0.4, 0.0, 0.2},                  // in range: 0.5 * 0.4
      {0.0, 0.4, -0.2},                 // negative error
      {3.0, 0.0, 0.6},                  // 1.5 clipped to wz_max
      {-3.0, 0.0, -0.8},                // -1.5 clipped to wz_min
      {3.0, -3.0, 0.5 * (6.0 - 2 * M_PI)},  // the error wraps to -0.283
      {-3.1, 3.1, 0.5 * (2 * M_PI - 6.2)},  // wraps to +0.083
  };
  for (const Case& k : cases) {
    VelocityCommand cmd;
    cmd.heading = k.heading;
    cmd.wz = 123.0;
    sampler.UpdateHeading(k.yaw, &cmd);
    EXPECT_NEAR(cmd.wz, k.wz, 1e-12) << k.heading << " " << k.yaw;
  }
  // A standing command stays at zero.
  VelocityCommand stand;
  stand.standing = true;
  stand.heading = 2.0;
  sampler.UpdateHeading(0.0, &stand);
  EXPECT_EQ(stand.wz, 0.0);
  // Without heading mode UpdateHeading leaves wz alone.
  c.heading_mode = false;
  VelocityCommand cmd;
  cmd.heading = 1.0;
  cmd.wz = 0.3;
  CommandSampler(c).UpdateHeading(0.0, &cmd);
  EXPECT_EQ(cmd.wz, 0.3);
}

TEST(CommandSampler, ResamplePeriodAndConfigErrors) {
  CommandConfig c = Ranges();
  c.resample_s = 10.0;
  EXPECT_EQ(CommandSampler(c).resample_steps(0.02), 500);
  c.resample_s = 0.001;
  EXPECT_EQ(CommandSampler(c).resample_steps(0.02), 1);
  auto expect_path = [](const CommandConfig& config, const std::string& path) {
    try {
      CommandSampler s(config);
      ADD_FAILURE() << "no error for " << path;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), path) << e.what();
    }
  };
  c = Ranges();
  c.vy_min = 1.0;
  expect_path(c, "commands.vy_min");
  c = Ranges();
  c.standing_share = 1.5;
  expect_path(c, "commands.standing_share");
  c = Ranges();
  c.resample_s = 0.0;
  expect_path(c, "commands.resample_s");
}

TerrainConfig Grid(int levels) {
  TerrainConfig c;
  c.num_levels = levels;
  c.types = {"flat", "rough", "stairs_up"};
  c.tile_size = 4.0;
  c.border = 1.0;
  c.platform = 1.0;
  c.max_init_level = 2;
  return c;
}

TEST(TerrainCurriculum, InitialLevelsAndColumns) {
  const TerrainConfig c = Grid(6);
  const TerrainMap terrain(c);
  TerrainCurriculum cur(terrain, c, 9);
  Rng rng(1);
  std::set<int> seen;
  for (int t = 0; t < 200; ++t) {
    for (int env = 0; env < 9; ++env) {
      cur.Init(env, &rng);
      ASSERT_GE(cur.level(env), 0);
      ASSERT_LE(cur.level(env), 2);
      seen.insert(cur.level(env));
    }
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2}));
  for (int env = 0; env < 9; ++env) EXPECT_EQ(cur.column(env), env % 3);
}

TEST(TerrainCurriculum, TypeSharesSplitTheEnvsInTheirRatiosInterleaved) {
  TerrainConfig c = Grid(3);
  c.type_shares = {1, 0, 3};
  const TerrainMap terrain(c);
  TerrainCurriculum cur(terrain, c, 8);
  std::vector<int> columns;
  for (int env = 0; env < 8; ++env) columns.push_back(cur.column(env));
  // 2 of 8 envs on flat, none on rough, 6 on stairs, never more than one quota ahead.
  EXPECT_EQ(columns, (std::vector<int>{2, 0, 2, 2, 2, 0, 2, 2}));
  EXPECT_EQ(cur.MeanLevel(1), 0.0);  // no env on the zero-share column

  c.type_shares = {1, 1, 1};  // equal shares: the round robin of no shares
  const TerrainMap equal_terrain(c);
  TerrainCurriculum equal(equal_terrain, c, 7);
  for (int env = 0; env < 7; ++env) EXPECT_EQ(equal.column(env), env % 3);
}

TEST(TerrainCurriculum, TypeSharesThatDoNotFitTheTypesAreConfigErrors) {
  for (const std::vector<int>& shares :
       {std::vector<int>{1, 2}, std::vector<int>{1, -1, 2}, std::vector<int>{0, 0, 0}}) {
    TerrainConfig c = Grid(3);
    c.type_shares = shares;
    try {
      const TerrainMap terrain(c);
      ADD_FAILURE() << "accepted " << shares.size() << " shares";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("terrain.type_shares"), std::string::npos) << e.what();
    }
  }
}

TEST(TerrainCurriculum, PromoteDemotePastTheTop) {
  const TerrainConfig c = Grid(4);
  const TerrainMap terrain(c);
  TerrainCurriculum cur(terrain, c, 1);
  Rng rng(3);
  cur.Init(0, &rng);
  while (cur.level(0) != 1) cur.Init(0, &rng);
  const double tile = terrain.tile_size();  // 4 m: promote above 2 m
  // Walked more than half a tile: up one.
  cur.Update(0, 0.5 * tile + 0.01, 1.0, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 2);
  // Half a tile exactly is not more than half a tile, and less than the 0.5 * 0.25 * 20 = 2.5 m
  // expected: down one.
  cur.Update(0, 0.5 * tile, 0.25, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 1);
  // Walked less than half of |cmd| T = 0.5 * 0.15 * 20 = 1.5 m: down.
  cur.Update(0, 1.4, 0.15, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 0);
  // At level 0 a demotion stays at 0.
  cur.Update(0, 0.0, 1.0, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 0);
  // Between the two thresholds: stays.
  cur.Update(0, 1.6, 0.15, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 0);
  // A standing command (speed 0) that did not walk stays.
  cur.Update(0, 0.0, 0.0, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 0);
  for (int l = 1; l <= 3; ++l) {
    cur.Update(0, 3.0, 1.0, 20.0, &rng);
    EXPECT_EQ(cur.level(0), l);
  }
  // Past the top level (3): a random level, spread over all levels.
  std::set<int> seen;
  for (int t = 0; t < 400; ++t) {
    while (cur.level(0) != 3) cur.Update(0, 3.0, 1.0, 20.0, &rng);
    cur.Update(0, 3.0, 1.0, 20.0, &rng);
    ASSERT_GE(cur.level(0), 0);
    ASSERT_LT(cur.level(0), 4);
    seen.insert(cur.level(0));
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3}));
  EXPECT_GE(cur.MeanLevel(), 0.0);
}

TEST(TerrainCurriculum, DemoteFractionSetsTheShareOfTheCommandedDistance) {
  TerrainConfig c = Grid(4);
  c.demote_fraction = 0.2;
  const TerrainMap terrain(c);
  TerrainCurriculum cur(terrain, c, 1);
  Rng rng(3);
  cur.SetLevel(0, 2);
  // 0.3 m/s for 20 s asks for 6 m: 1.1 m is under a fifth of it (down), 1.3 m is not (stays;
  // Isaac Lab's half would demote it). Both are under the 2 m that promote on a 4 m tile.
  cur.Update(0, 1.3, 0.3, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 2);
  cur.Update(0, 1.1, 0.3, 20.0, &rng);
  EXPECT_EQ(cur.level(0), 1);
  c.demote_fraction = 0.0;  // never demoted
  TerrainCurriculum never(terrain, c, 1);
  never.SetLevel(0, 2);
  never.Update(0, 0.0, 1.0, 20.0, &rng);
  EXPECT_EQ(never.level(0), 2);
  c.demote_fraction = 1.5;
  try {
    TerrainCurriculum bad(terrain, c, 1);
    ADD_FAILURE() << "demote_fraction 1.5 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "terrain.demote_fraction");
  }
}

TEST(TerrainCurriculum, MeanLevel) {
  const TerrainConfig c = Grid(4);
  const TerrainMap terrain(c);
  TerrainCurriculum cur(terrain, c, 2);
  Rng rng(5);
  cur.Init(0, &rng);
  cur.Init(1, &rng);
  while (cur.level(0) != 0) cur.Init(0, &rng);
  while (cur.level(1) != 2) cur.Init(1, &rng);
  EXPECT_DOUBLE_EQ(cur.MeanLevel(), 1.0);
}

TEST(TerrainCurriculum, DisabledOrPlaneMeansNoPromotion) {
  TerrainConfig c = Grid(4);
  c.curriculum = false;
  const TerrainMap terrain(c);
  TerrainCurriculum cur(terrain, c, 1);
  Rng rng(7);
  std::set<int> seen;
  // Without the curriculum, initial levels cover every level (not only 0..max_init_level).
  for (int t = 0; t < 200; ++t) {
    cur.Init(0, &rng);
    seen.insert(cur.level(0));
  }
  EXPECT_EQ(seen, (std::set<int>{0, 1, 2, 3}));
  const int level = cur.level(0);
  cur.Update(0, 100.0, 1.0, 20.0, &rng);
  EXPECT_EQ(cur.level(0), level);
  cur.Update(0, 0.0, 1.0, 20.0, &rng);
  EXPECT_EQ(cur.level(0), level);

  TerrainConfig p = Grid(4);
  p.mode = "plane";
  const TerrainMap plane(p);
  TerrainCurriculum flat(plane, p, 3);
  for (int env = 0; env < 3; ++env) {
    flat.Init(env, &rng);
    EXPECT_EQ(flat.level(env), 0);
    EXPECT_EQ(flat.column(env), 0);
    flat.Update(env, 100.0, 1.0, 20.0, &rng);
    EXPECT_EQ(flat.level(env), 0);
  }
  EXPECT_EQ(flat.MeanLevel(), 0.0);
}

}  // namespace
}  // namespace hmloco
