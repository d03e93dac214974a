// The analytic sphere-heightfield collision against MuJoCo's own (prism + MPR) on the same
// heightfields: flat, a tilted plane and a step, at many sphere positions: the deepest contact's
// distance and normal agree; one contact on a flat face where MuJoCo reports one per touched
// triangle; a sphere dropped on rough ground settles at the same height; nothing beyond reach.
#include "envs/sphere_heightfield_collision.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

namespace hmloco {
namespace {

constexpr int kN = 41;            // heightfield nodes per side
constexpr double kHalf = 1.0;     // m: 5 cm cells
constexpr double kTop = 0.5;      // m: elevation of data 1.0
constexpr double kRadius = 0.015;

using ModelPtr = std::unique_ptr<mjModel, void (*)(mjModel*)>;
using DataPtr = std::unique_ptr<mjData, void (*)(mjData*)>;

// A heightfield geom and a sphere on `joint` (a free joint, or a vertical slide at body_xy);
// heights(x, y) in metres (0 .. kTop).
ModelPtr MakeModel(const std::function<double(double, double)>& heights,
                   const std::string& joint = "<freejoint/>", const std::string& body_xy = "0 0") {
  const std::string xml =
      "<mujoco><option timestep='0.002'/><asset><hfield name='h' nrow='" + std::to_string(kN) +
      "' ncol='" + std::to_string(kN) + "' size='1 1 " + std::to_string(kTop) +
      " 0.1'/></asset><worldbody><geom name='terrain' type='hfield' hfield='h'/>"
      "<body name='ball' pos='" + body_xy + " 0'>" + joint + "<geom name='ball' type='sphere' size='" +
      std::to_string(kRadius) + "' mass='0.2'/></body></worldbody></mujoco>";
  const auto path = std::filesystem::temp_directory_path() /
                    ("hmloco_sphere_hfield_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << xml;
  char error[512] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::filesystem::remove(path);
  EXPECT_NE(m, nullptr) << error;
  if (!m) return ModelPtr(nullptr, mj_deleteModel);
  for (int r = 0; r < kN; ++r) {
    for (int c = 0; c < kN; ++c) {
      const double x = -kHalf + 2 * kHalf * c / (kN - 1), y = -kHalf + 2 * kHalf * r / (kN - 1);
      m->hfield_data[r * kN + c] = static_cast<float>(heights(x, y) / kTop);
    }
  }
  return ModelPtr(m, mj_deleteModel);
}

struct Contacts {
  int count = 0;
  double min_dist = INFINITY;
  double normal[3] = {0, 0, 0};  // of the deepest
};

// Contacts of the sphere at (x, y, z) with the table entry set to `analytic`.
Contacts Collide(const mjModel* m, mjData* d, double x, double y, double z, bool analytic) {
  InstallSphereHeightfieldCollision(analytic);
  mj_resetData(m, d);
  d->qpos[0] = x, d->qpos[1] = y, d->qpos[2] = z;
  mj_forward(m, d);
  Contacts out;
  out.count = d->ncon;
  for (int i = 0; i < d->ncon; ++i) {
    if (d->contact[i].dist < out.min_dist) {
      out.min_dist = d->contact[i].dist;
      for (int k = 0; k < 3; ++k) out.normal[k] = d->contact[i].frame[k];
    }
  }
  InstallSphereHeightfieldCollision(false);
  return out;
}

TEST(SphereHeightfieldCollision, FlatGroundGivesOneUpwardContactAtTheRightDepth) {
  ModelPtr m = MakeModel([](double, double) { return 0.1; });
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  for (double x : {0.0, 0.013, 0.0251, -0.3377}) {
    for (double depth : {0.001, 0.005}) {
      const double z = 0.1 + kRadius - depth;
      const Contacts ours = Collide(m.get(), d.get(), x, 0.4 * x + 0.011, z, true);
      const Contacts theirs = Collide(m.get(), d.get(), x, 0.4 * x + 0.011, z, false);
      EXPECT_EQ(ours.count, 1) << x;
      EXPECT_NEAR(ours.min_dist, -depth, 1e-6);  // heights are floats in MuJoCo: ~1e-8 m
      EXPECT_NEAR(ours.normal[2], 1.0, 1e-6);
      ASSERT_GE(theirs.count, 1);
      EXPECT_NEAR(theirs.min_dist, -depth, 1e-4) << "MuJoCo's own";
    }
  }
  // Out of reach: nothing.
  EXPECT_EQ(Collide(m.get(), d.get(), 0.02, 0.02, 0.1 + kRadius + 0.01, true).count, 0);
}

TEST(SphereHeightfieldCollision, TiltedPlaneAgreesWithMujoco) {
  const double slope = 0.3;  // rise over run along x
  ModelPtr m = MakeModel([&](double x, double) { return 0.2 + slope * x; });
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  const double nz = 1.0 / std::sqrt(1 + slope * slope), nx = -slope * nz;
  for (double x : {-0.2, 0.017, 0.33}) {
    const double depth = 0.003;
    // Centre along the normal from the surface point (x, y, h(x)).
    const double cx = x + nx * (kRadius - depth), cz = 0.2 + slope * x + nz * (kRadius - depth);
    const Contacts ours = Collide(m.get(), d.get(), cx, 0.1, cz, true);
    const Contacts theirs = Collide(m.get(), d.get(), cx, 0.1, cz, false);
    EXPECT_EQ(ours.count, 1);
    EXPECT_NEAR(ours.min_dist, -depth, 1e-6);
    EXPECT_NEAR(ours.normal[0], nx, 1e-6);
    EXPECT_NEAR(ours.normal[2], nz, 1e-6);
    // MuJoCo's MPR on the prisms is approximate: 0.32 mm deeper for this 3 mm penetration.
    EXPECT_NEAR(theirs.min_dist, ours.min_dist, 5e-4) << "MuJoCo's own at x " << x;
  }
}

TEST(SphereHeightfieldCollision, StepEdgeGivesTheRidgeContact) {
  // A 10 cm step up at x = 0 (the riser ramps over one 5 cm cell, from x = -0.05 to 0).
  ModelPtr m = MakeModel([](double x, double) { return x >= -1e-9 ? 0.2 : 0.1; });
  DataPtr d(mj_makeData(m.get()), mj_deleteData);
  // Centre beyond the nosing, up and forward of it: the nearest feature is the edge at x = 0.
  const double gap = kRadius - 0.002;
  const double cx = -gap * std::sqrt(0.5), cz = 0.2 + gap * std::sqrt(0.5);
  const Contacts ours = Collide(m.get(), d.get(), cx, 0.0125, cz, true);
  ASSERT_GE(ours.count, 1);
  EXPECT_NEAR(ours.min_dist, -0.002, 1e-6);
  EXPECT_GT(ours.normal[2], 0.0);
  EXPECT_LT(ours.normal[0], 0.0);  // pushes the sphere back, off the edge
  const Contacts theirs = Collide(m.get(), d.get(), cx, 0.0125, cz, false);
  EXPECT_NEAR(theirs.min_dist, ours.min_dist, 2e-3) << "MuJoCo's own";
}

TEST(SphereHeightfieldCollision, DroppedSphereSettlesAtTheSameHeightAsWithMujoco) {
  // On a vertical slide, so that it cannot roll away: it rests where the contact holds it.
  const auto ground = [](double x, double y) { return 0.1 + 0.02 * std::sin(7 * x + 3 * y); };
  for (const auto& [x, y] : {std::pair{0.1, 0.2}, std::pair{-0.33, 0.41}}) {
    ModelPtr m = MakeModel(ground, "<joint type='slide' axis='0 0 1'/>",
                           std::to_string(x) + " " + std::to_string(y));
    DataPtr d(mj_makeData(m.get()), mj_deleteData);
    double settled[2];
    for (int analytic = 0; analytic < 2; ++analytic) {
      InstallSphereHeightfieldCollision(analytic);
      mj_resetData(m.get(), d.get());
      d->qpos[0] = 0.25;
      for (int i = 0; i < 1500; ++i) mj_step(m.get(), d.get());
      settled[analytic] = d->qpos[0];
      EXPECT_LT(std::abs(d->qvel[0]), 0.01);
      InstallSphereHeightfieldCollision(false);
    }
    // Both rest on the surface (about kRadius above the interpolated ground).
    EXPECT_NEAR(settled[1], settled[0], 1e-3) << x << " " << y;
    EXPECT_NEAR(settled[1], ground(x, y) + kRadius, 3e-3);
  }
}

}  // namespace
}  // namespace hmloco
