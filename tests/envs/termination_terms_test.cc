// The termination terms: each fires on its own condition only, failures are checked before
// truncations, and exactly the time limit and leaving the map are truncations.
#include "envs/mdp/termination_terms.h"

#include <gtest/gtest.h>

#include <set>

namespace hmloco {
namespace {

TerrainConfig OneTileMap() {
  TerrainConfig c;
  c.mode = "curriculum";
  c.types = {"flat"};
  c.num_levels = 1;
  c.tile_size = 4.0;
  c.border = 1.0;
  return c;
}

// A robot standing upright on the tile centre, mid-episode: no term fires.
RobotState Standing() {
  RobotState s;
  s.base_pos_w = Eigen::Vector3d(0, 0, 0.78);
  s.base_height = 0.78;
  s.projected_gravity_b = Eigen::Vector3d(0, 0, -1);
  s.episode_step = 10;
  s.illegal_contact = false;
  return s;
}

std::vector<std::string> Firing(const std::vector<TerminationTerm>& terms,
                                const TerminationInput& in) {
  std::vector<std::string> names;
  for (const TerminationTerm& t : terms) {
    if (t.fires(in)) names.push_back(t.name);
  }
  return names;
}

TEST(TerminationTerms, EachFiresOnItsOwnConditionOnly) {
  TerminationConfig config;
  config.min_base_height = 0.3;
  config.max_tilt = 1.0;
  const auto terms = TerminationTerms(config);
  const TerrainMap terrain(OneTileMap());
  const Eigen::Vector2d centre = terrain.TileCenter(0, 0);
  RobotState s = Standing();
  s.base_pos_w.head<2>() = centre;
  TerminationInput in{&s, &terrain, false, 1000};
  EXPECT_TRUE(Firing(terms, in).empty());

  auto expect_only = [&](const std::string& name, auto edit) {
    RobotState e = s;
    TerminationInput edited = in;
    edited.state = &e;
    edit(&e, &edited);
    EXPECT_EQ(Firing(terms, edited), std::vector<std::string>{name});
  };
  expect_only("unstable", [](RobotState*, TerminationInput* i) { i->unstable = true; });
  expect_only("illegal_contact", [](RobotState* e, TerminationInput*) { e->illegal_contact = true; });
  expect_only("base_height", [](RobotState* e, TerminationInput*) { e->base_height = 0.29; });
  // Tilted by 1.05 rad about x (max_tilt 1.0): fires; by 0.95 rad it does not (below).
  expect_only("tilt", [](RobotState* e, TerminationInput*) {
    e->projected_gravity_b = Eigen::Vector3d(0, std::sin(1.05), -std::cos(1.05));
  });
  expect_only("time_out", [](RobotState* e, TerminationInput*) { e->episode_step = 1000; });
  expect_only("off_terrain", [&](RobotState* e, TerminationInput*) {
    e->base_pos_w.x() = centre.x() + 2.5;  // past the 4 m tile, on the border
  });
  RobotState leaning = s;
  leaning.projected_gravity_b = Eigen::Vector3d(0, std::sin(0.95), -std::cos(0.95));
  TerminationInput lean = in;
  lean.state = &leaning;
  EXPECT_TRUE(Firing(terms, lean).empty());
}

TEST(TerminationTerms, FailuresComeBeforeTruncations) {
  const auto terms = TerminationTerms(TerminationConfig{});
  std::set<std::string> names, truncations;
  bool seen_truncation = false;
  for (const TerminationTerm& t : terms) {
    EXPECT_TRUE(names.insert(t.name).second) << t.name << " twice";
    if (t.truncation) {
      truncations.insert(t.name);
      seen_truncation = true;
    } else {
      EXPECT_FALSE(seen_truncation) << t.name << " is checked after a truncation";
    }
  }
  EXPECT_EQ(truncations, (std::set<std::string>{"time_out", "off_terrain"}));
}

}  // namespace
}  // namespace hmloco
