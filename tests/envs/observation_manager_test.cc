// ObservationGroup on hand-built robot states: computed slices, history stacking and reset fill,
// noise only when the group's noise is on, noise -> clip -> scale, and config errors.
#include "envs/observations/observation_manager.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace hmloco {
namespace {

constexpr int kJoints = 4;
constexpr int kPoints = 6;

ObservationTermConfig Term(const std::string& name, double scale = 1.0, double noise = 0.0,
                           double clip = 100.0) {
  return {name, scale, noise, clip};
}

// A state whose every quantity is distinct and known.
RobotState MakeState(double base) {
  RobotState s;
  s.Allocate(kJoints);
  s.base_lin_vel_b = Eigen::Vector3d(base + 1, base + 2, base + 3);
  s.base_ang_vel_b = Eigen::Vector3d(base + 4, base + 5, base + 6);
  s.projected_gravity_b = Eigen::Vector3d(0.1, -0.2, -0.97);
  s.command.vx = 0.5, s.command.vy = -0.25, s.command.wz = 0.75;
  for (int i = 0; i < kJoints; ++i) {
    s.joint_pos_rel[i] = base + 0.1 * i;
    s.joint_vel[i] = base - 2.0 * i;
    s.action[i] = -0.5 * i;
  }
  return s;
}

struct Input {
  RobotState state;
  std::vector<double> heightmap, heightmap_gt;
  ObservationInput view() const { return {&state, heightmap.data(), heightmap_gt.data()}; }
};

Input MakeInput(double base) {
  Input in{MakeState(base), std::vector<double>(kPoints), std::vector<double>(kPoints)};
  for (int i = 0; i < kPoints; ++i) {
    in.heightmap[i] = 0.01 * i + base;
    in.heightmap_gt[i] = -0.02 * i + base;
  }
  return in;
}

std::vector<float> Compute(ObservationGroup* g, int env, const Input& in, bool reset, Rng* rng) {
  std::vector<float> out(g->dim());
  g->Compute(env, in.view(), reset, rng, out.data());
  return out;
}

TEST(ObservationTermCatalog, EveryTermSaysWhatItIs) {
  // The policy contract carries these definitions: a term without one leaves a deployer guessing.
  for (const auto& [name, def] : ObservationTermCatalog(kJoints, 12)) {
    EXPECT_GT(def.definition.size(), 20u) << name;
    EXPECT_NE(def.definition.find('('), std::string::npos) << name << ": no units or frame";
  }
}

TEST(ObservationGroup, SlicesAreComputedFromTheTerms) {
  ObservationGroupConfig c;
  c.terms = {Term("base_ang_vel"), Term("projected_gravity"), Term("velocity_commands"),
             Term("joint_pos_rel"), Term("joint_vel"),        Term("last_action"),
             Term("heightmap"),    Term("base_lin_vel"),      Term("heightmap_gt")};
  const ObservationGroup g("observations.policy", c, kJoints, kPoints, false);
  const int sizes[] = {3, 3, 3, kJoints, kJoints, kJoints, kPoints, 3, kPoints};
  ASSERT_EQ(g.slices().size(), c.terms.size());
  int offset = 0;
  for (size_t i = 0; i < c.terms.size(); ++i) {
    EXPECT_EQ(g.slices()[i].name, c.terms[i].name);
    EXPECT_EQ(g.slices()[i].offset, offset);
    EXPECT_EQ(g.slices()[i].size, sizes[i]);
    offset += sizes[i];
  }
  EXPECT_EQ(g.frame_dim(), offset);
  EXPECT_EQ(g.dim(), offset);
  EXPECT_EQ(g.history(), 1);
}

TEST(ObservationGroup, ValuesFollowTheSlices) {
  ObservationGroupConfig c;
  c.terms = {Term("velocity_commands"), Term("joint_vel"), Term("heightmap"),
             Term("heightmap_gt"), Term("base_lin_vel"), Term("last_action")};
  ObservationGroup g("observations.critic", c, kJoints, kPoints, false);
  g.Allocate(1);
  Rng rng(1);
  const Input in = MakeInput(0.3);
  const std::vector<float> out = Compute(&g, 0, in, true, &rng);
  auto at = [&](int slice, int k) { return out[g.slices()[slice].offset + k]; };
  EXPECT_FLOAT_EQ(at(0, 0), 0.5f);
  EXPECT_FLOAT_EQ(at(0, 1), -0.25f);
  EXPECT_FLOAT_EQ(at(0, 2), 0.75f);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_FLOAT_EQ(at(1, j), static_cast<float>(in.state.joint_vel[j]));
    EXPECT_FLOAT_EQ(at(5, j), static_cast<float>(in.state.action[j]));
  }
  for (int p = 0; p < kPoints; ++p) {
    EXPECT_FLOAT_EQ(at(2, p), static_cast<float>(in.heightmap[p]));
    EXPECT_FLOAT_EQ(at(3, p), static_cast<float>(in.heightmap_gt[p]));
  }
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(at(4, k), static_cast<float>(in.state.base_lin_vel_b[k]));
}

TEST(ObservationGroup, GaitPhaseIsAPointOnTheUnitCircle) {
  ObservationGroupConfig c;
  c.terms = {Term("gait_phase")};
  ObservationGroup g("observations.policy", c, kJoints, kPoints, false);
  ASSERT_EQ(g.dim(), 2);
  g.Allocate(1);
  Rng rng(1);
  Input in = MakeInput(0.0);
  const double phases[] = {0.0, 0.25, 0.5, 0.999};
  const float sin_cos[][2] = {{0.0f, 1.0f}, {1.0f, 0.0f}, {0.0f, -1.0f}, {-0.0062831f, 0.99998f}};
  for (int k = 0; k < 4; ++k) {
    in.state.gait_phase = phases[k];
    const std::vector<float> out = Compute(&g, 0, in, true, &rng);
    EXPECT_NEAR(out[0], sin_cos[k][0], 1e-5) << phases[k];
    EXPECT_NEAR(out[1], sin_cos[k][1], 1e-5) << phases[k];
  }
}

TEST(ObservationGroup, PrivilegedTermsReadTheFeetLeftThenRightAndTheBaseHeight) {
  ObservationGroupConfig c;
  c.terms = {Term("feet_contact"), Term("feet_height"), Term("base_height")};
  ObservationGroup g("observations.critic", c, kJoints, kPoints, false);
  ASSERT_EQ(g.dim(), 5);
  g.Allocate(1);
  Rng rng(1);
  Input in = MakeInput(0.0);
  in.state.feet[0].in_contact = false, in.state.feet[1].in_contact = true;
  in.state.feet[0].height = 0.12, in.state.feet[1].height = 0.03;
  in.state.base_height = 0.74;
  const std::vector<float> out = Compute(&g, 0, in, true, &rng);
  const std::vector<float> expected = {0.0f, 1.0f, 0.12f, 0.03f, 0.74f};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(out[i], expected[i], 1e-6) << i;
}

TEST(ObservationGroup, HistoryStacksOldestFirstAndResetFillsWithTheCurrentFrame) {
  ObservationGroupConfig c;
  c.history = 3;
  c.terms = {Term("base_ang_vel"), Term("joint_pos_rel")};
  ObservationGroup g("observations.policy", c, kJoints, kPoints, false);
  const int frame = 3 + kJoints;
  ASSERT_EQ(g.frame_dim(), frame);
  ASSERT_EQ(g.dim(), 3 * frame);
  // Slices: the oldest frame first, each in term order, named by age.
  ASSERT_EQ(g.slices().size(), 6u);
  const char* names[] = {"base_ang_vel@t-2", "joint_pos_rel@t-2", "base_ang_vel@t-1",
                         "joint_pos_rel@t-1", "base_ang_vel@t-0", "joint_pos_rel@t-0"};
  int offset = 0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(g.slices()[i].name, names[i]);
    EXPECT_EQ(g.slices()[i].offset, offset);
    offset += g.slices()[i].size;
  }
  g.Allocate(2);
  Rng rng(1);
  // Frame value marker: base_ang_vel.x = base + 4.
  auto marker = [&](const std::vector<float>& out, int h) { return out[h * frame] - 4.0f; };

  // Reset: all three frames are the current one.
  std::vector<float> out = Compute(&g, 1, MakeInput(10), true, &rng);
  for (int h = 0; h < 3; ++h) EXPECT_FLOAT_EQ(marker(out, h), 10) << h;
  for (int k = 0; k < frame; ++k) {
    EXPECT_EQ(out[k], out[frame + k]);
    EXPECT_EQ(out[k], out[2 * frame + k]);
  }
  out = Compute(&g, 1, MakeInput(20), false, &rng);
  EXPECT_FLOAT_EQ(marker(out, 0), 10);
  EXPECT_FLOAT_EQ(marker(out, 1), 10);
  EXPECT_FLOAT_EQ(marker(out, 2), 20);
  out = Compute(&g, 1, MakeInput(30), false, &rng);
  EXPECT_FLOAT_EQ(marker(out, 0), 10);
  EXPECT_FLOAT_EQ(marker(out, 1), 20);
  EXPECT_FLOAT_EQ(marker(out, 2), 30);
  out = Compute(&g, 1, MakeInput(40), false, &rng);
  EXPECT_FLOAT_EQ(marker(out, 0), 20);
  EXPECT_FLOAT_EQ(marker(out, 1), 30);
  EXPECT_FLOAT_EQ(marker(out, 2), 40);
  // A new episode forgets the old frames.
  out = Compute(&g, 1, MakeInput(50), true, &rng);
  for (int h = 0; h < 3; ++h) EXPECT_FLOAT_EQ(marker(out, h), 50);
  // Env 0 keeps its own history.
  out = Compute(&g, 0, MakeInput(1), true, &rng);
  out = Compute(&g, 0, MakeInput(2), false, &rng);
  EXPECT_FLOAT_EQ(marker(out, 1), 1);
  EXPECT_FLOAT_EQ(marker(out, 2), 2);
}

TEST(ObservationGroup, NoiseOnlyWhenTheGroupNoiseIsOn) {
  ObservationGroupConfig c;
  c.terms = {Term("base_ang_vel", 0.25, 0.2), Term("joint_vel", 0.05, 1.5),
             Term("velocity_commands")};
  const Input in = MakeInput(0.0);
  for (bool noise : {false, true}) {
    c.noise = noise;
    ObservationGroup g("observations.policy", c, kJoints, kPoints, false);
    g.Allocate(1);
    Rng rng(3);
    const int draws = 4000;
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(g.dim());
    Eigen::VectorXd lo = Eigen::VectorXd::Constant(g.dim(), 1e9), hi = -lo;
    for (int t = 0; t < draws; ++t) {
      const std::vector<float> out = Compute(&g, 0, in, false, &rng);
      for (int k = 0; k < g.dim(); ++k) {
        sum[k] += out[k];
        lo[k] = std::min(lo[k], static_cast<double>(out[k]));
        hi[k] = std::max(hi[k], static_cast<double>(out[k]));
      }
    }
    for (int k = 0; k < 3; ++k) {  // base_ang_vel: (w + U(-0.2, 0.2)) * 0.25
      const double clean = 0.25 * in.state.base_ang_vel_b[k];
      if (!noise) {
        EXPECT_EQ(lo[k], hi[k]);
        EXPECT_NEAR(lo[k], clean, 1e-6);
      } else {
        EXPECT_GE(lo[k], clean - 0.25 * 0.2 - 1e-6);
        EXPECT_LE(hi[k], clean + 0.25 * 0.2 + 1e-6);
        EXPECT_GT(hi[k] - lo[k], 0.9 * 2 * 0.25 * 0.2);  // spans the interval
        // Mean of U(-a, a) * s is 0: std of the mean = a s / sqrt(3 draws).
        EXPECT_NEAR(sum[k] / draws, clean, 5 * 0.05 / std::sqrt(3.0 * draws));
      }
    }
    for (int j = 0; j < kJoints; ++j) {  // joint_vel: (v + U(-1.5, 1.5)) * 0.05
      const int k = 3 + j;
      const double clean = 0.05 * in.state.joint_vel[j];
      if (!noise) {
        EXPECT_EQ(lo[k], hi[k]);
      } else {
        EXPECT_GE(lo[k], clean - 0.075 - 1e-6);
        EXPECT_LE(hi[k], clean + 0.075 + 1e-6);
        EXPECT_GT(hi[k] - lo[k], 0.9 * 0.15);
      }
    }
    // A term without noise stays exact either way.
    for (int k = 3 + kJoints; k < g.dim(); ++k) EXPECT_EQ(lo[k], hi[k]);
  }
}

TEST(ObservationGroup, NoiseIsAddedBeforeClipAndScale) {
  // out = clamp(v + noise, -clip, clip) * scale: the clip is in the term's own units.
  ObservationGroupConfig c;
  c.noise = true;
  c.terms = {Term("base_lin_vel", 0.5, 0.0, 2.5), Term("joint_vel", 2.0, 0.5, 1.0)};
  ObservationGroup g("observations.policy", c, kJoints, kPoints, false);
  g.Allocate(1);
  Rng rng(5);
  Input in = MakeInput(0.0);  // base_lin_vel = (1, 2, 3); joint_vel = (0, -2, -4, -6)
  in.state.joint_vel[0] = 0.8;
  double max_j0 = -1e9;
  for (int t = 0; t < 500; ++t) {
    const std::vector<float> out = Compute(&g, 0, in, false, &rng);
    EXPECT_FLOAT_EQ(out[0], 0.5f * 1.0f);
    EXPECT_FLOAT_EQ(out[1], 0.5f * 2.0f);
    EXPECT_FLOAT_EQ(out[2], 0.5f * 2.5f);  // 3 clipped to 2.5 before scaling
    // joint 0: 0.8 + U(-0.5, 0.5) in [0.3, 1.3], clipped to 1.0, then x 2.
    EXPECT_GE(out[3], 2.0f * 0.3f - 1e-6f);
    EXPECT_LE(out[3], 2.0f * 1.0f);
    max_j0 = std::max(max_j0, static_cast<double>(out[3]));
    // joints 1..3 are far below -clip: the noise cannot bring them back, out = -1 x 2.
    for (int j = 1; j < kJoints; ++j) EXPECT_EQ(out[3 + j], -2.0f);
  }
  // The clip is hit (noise pushed 0.8 above 1.0 in ~30 % of the draws).
  EXPECT_EQ(max_j0, 2.0);
}

TEST(ObservationGroup, DroppedHeightmapAndErrorsNameThePath) {
  ObservationGroupConfig c;
  c.terms = {Term("base_ang_vel"), Term("heightmap"), Term("heightmap_gt")};
  const ObservationGroup blind("observations.policy", c, kJoints, kPoints, true);
  ASSERT_EQ(blind.slices().size(), 2u);
  EXPECT_EQ(blind.slices()[1].name, "heightmap_gt");
  EXPECT_EQ(blind.slices()[1].offset, 3);
  EXPECT_EQ(blind.dim(), 3 + kPoints);

  auto expect_error = [](const ObservationGroupConfig& config, int num_points,
                         const std::string& path, const std::string& text) {
    try {
      ObservationGroup g("observations.policy", config, kJoints, num_points, false);
      ADD_FAILURE() << "no error for " << path;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  ObservationGroupConfig bad = c;
  bad.terms[1].name = "height_map";
  expect_error(bad, kPoints, "observations.policy.terms[1].name", "'height_map'");
  expect_error(c, 0, "observations.policy.terms[1].name", "heightmap");  // no grid
  bad = c;
  bad.history = 0;
  expect_error(bad, kPoints, "observations.policy.history", "0");
  bad = c;
  bad.terms[0].clip = 0.0;
  expect_error(bad, kPoints, "observations.policy.terms[0].clip", "positive");
  bad.terms.clear();
  expect_error(bad, kPoints, "observations.policy.terms", "no observation terms");
}

}  // namespace
}  // namespace hmloco
