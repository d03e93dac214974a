// BuildSceneModel and ResolveRepoPath; TerrainMap::Height against MuJoCo's own heightfield
// (mj_ray and contacts), which fixes the triangle convention of 2.2.2.
#include "envs/scene.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "tests/test_support.h"

namespace hmloco {
namespace {

namespace fs = std::filesystem;

RobotConfig TinyRobot() {
  RobotConfig r;
  r.mjcf = "tests/data/tiny_robot.xml";
  return r;
}

TerrainConfig MixedTerrain() {
  TerrainConfig c;
  c.mode = "curriculum";
  c.types = {"stairs_up", "rough", "boxes", "slope_down", "stairs_down"};
  c.num_levels = 2;
  c.tile_size = 4.0;
  c.resolution = 0.05;
  c.border = 0.5;
  c.seed = 3;
  return c;
}

TEST(ResolveRepoPath, AbsoluteAndExistingStayRepoRelativeIsAnchored) {
  EXPECT_EQ(ResolveRepoPath("/etc/hostname"), "/etc/hostname");
  const std::string local = "resolve_repo_path_probe_" + std::to_string(getpid()) + ".txt";
  std::ofstream(local) << "x";
  EXPECT_EQ(ResolveRepoPath(local), local);
  std::remove(local.c_str());
  const std::string anchored = ResolveRepoPath("tests/data/tiny_robot.xml");
  if (!fs::exists("tests/data/tiny_robot.xml")) {
    EXPECT_EQ(anchored, std::string(HMLOCO_SOURCE_DIR) + "/tests/data/tiny_robot.xml");
  }
  EXPECT_TRUE(fs::exists(anchored));
}

TEST(BuildSceneModel, PlaneSceneHasTerrainGeomAndSimOptions) {
  TerrainConfig tc;
  tc.mode = "plane";
  const TerrainMap terrain(tc);
  SimConfig sim;
  sim.dt = 0.004;
  sim.iterations = 7;
  sim.solver = "cg";
  sim.cone = "elliptic";
  const MjModelPtr m = BuildSceneModel(TinyRobot(), sim, terrain);
  ASSERT_TRUE(m);
  const int g = mj_name2id(m.get(), mjOBJ_GEOM, "terrain");
  ASSERT_GE(g, 0);
  EXPECT_EQ(m->geom_type[g], mjGEOM_PLANE);
  EXPECT_EQ(m->geom_bodyid[g], 0);
  EXPECT_EQ(m->geom_group[g], 0);
  EXPECT_EQ(m->geom_contype[g], 1);
  EXPECT_EQ(m->geom_conaffinity[g], 1);
  EXPECT_EQ(m->geom_condim[g], 3);
  EXPECT_EQ(m->geom_friction[3 * g], 1.0);
  EXPECT_EQ(m->opt.timestep, 0.004);
  EXPECT_EQ(m->opt.iterations, 7);
  EXPECT_EQ(m->opt.solver, mjSOL_CG);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_GE(m->vis.global.offwidth, 640);
  EXPECT_GE(m->vis.global.offheight, 480);
  EXPECT_EQ(m->nu, 4);  // the tiny robot came in through the include
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "pelvis"), 0);
  int world_geoms = 0;
  for (int i = 0; i < m->ngeom; ++i) world_geoms += m->geom_bodyid[i] == 0;
  EXPECT_EQ(world_geoms, 1);
}

TEST(BuildSceneModel, HeightfieldMatchesTerrainGrid) {
  const TerrainMap terrain(MixedTerrain());
  const MjModelPtr m = BuildSceneModel(TinyRobot(), SimConfig{}, terrain);
  const int g = mj_name2id(m.get(), mjOBJ_GEOM, "terrain");
  ASSERT_EQ(m->geom_type[g], mjGEOM_HFIELD);
  const int h = m->geom_dataid[g];
  EXPECT_EQ(m->hfield_nrow[h], terrain.nrow());
  EXPECT_EQ(m->hfield_ncol[h], terrain.ncol());
  EXPECT_DOUBLE_EQ(m->hfield_size[4 * h], terrain.half_x());
  EXPECT_DOUBLE_EQ(m->hfield_size[4 * h + 1], terrain.half_y());
  EXPECT_NEAR(m->hfield_size[4 * h + 2], terrain.max_height() - terrain.min_height(), 1e-9);
  EXPECT_NEAR(m->geom_pos[3 * g + 2], terrain.min_height(), 1e-9);
  const float* data = m->hfield_data + m->hfield_adr[h];
  const int n = terrain.nrow() * terrain.ncol();
  EXPECT_EQ(*std::min_element(data, data + n), 0.0f);
  EXPECT_EQ(*std::max_element(data, data + n), 1.0f);
}

TEST(BuildSceneModel, ErrorsNameTheConfigPath) {
  TerrainConfig tc;
  tc.mode = "plane";
  const TerrainMap terrain(tc);
  RobotConfig missing;
  missing.mjcf = "tests/data/no_such_robot.xml";
  try {
    BuildSceneModel(missing, SimConfig{}, terrain);
    ADD_FAILURE() << "missing robot file accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "robot.mjcf");
  }
  // A robot file MuJoCo rejects: its message is passed on.
  const fs::path bad =
      fs::temp_directory_path() / ("bad_robot_" + std::to_string(getpid()) + ".xml");
  std::ofstream(bad) << "<mujoco><worldbody><body><geom type=\"sphere\" size=\"-1\"/>"
                        "<joint type=\"nonsense\"/></body></worldbody></mujoco>";
  RobotConfig broken;
  broken.mjcf = bad.string();
  try {
    BuildSceneModel(broken, SimConfig{}, terrain);
    ADD_FAILURE() << "broken robot file accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "robot.mjcf");
    EXPECT_NE(std::string(e.what()).find("nonsense"), std::string::npos) << e.what();
  }
  fs::remove(bad);
  SimConfig sim;
  sim.solver = "magic";
  try {
    BuildSceneModel(TinyRobot(), sim, terrain);
    ADD_FAILURE() << "unknown solver accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "sim.solver");
  }
}

TEST(BuildSceneModel, LoadsTheG1Robot) {
  const TerrainMap terrain(MixedTerrain());
  const MjModelPtr m = BuildSceneModel(RobotConfig{}, SimConfig{}, terrain);
  ASSERT_TRUE(m);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "pelvis"), 0);
  EXPECT_GT(m->nu, 0);
}

// Vertical rays from above at random points of every tile, rough cells and stair risers
// included: mj_ray's distance gives the surface MuJoCo sees.
TEST(TerrainHeight, AgreesWithMjRayOnTheHeightfield) {
  const TerrainMap terrain(MixedTerrain());
  const MjModelPtr m = BuildSceneModel(TinyRobot(), SimConfig{}, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int terrain_id = mj_name2id(m.get(), mjOBJ_GEOM, "terrain");
  const mjtByte terrain_group[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  std::mt19937_64 rng(11);
  auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  const double top = terrain.max_height() + 1.0;
  double worst = 0.0;
  int risers = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = uniform(-terrain.half_x(), terrain.half_x());
    const double y = uniform(-terrain.half_y(), terrain.half_y());
    const mjtNum pnt[3] = {x, y, top}, vec[3] = {0, 0, -1};
    int geom = -1;
    const mjtNum dist = mj_ray(m.get(), d.get(), pnt, vec, terrain_group, 1, -1, &geom);
    ASSERT_EQ(geom, terrain_id);
    const double h = terrain.Height(x, y);
    worst = std::max(worst, std::abs((top - dist) - h));
    // On a stairs tile, a point on a riser lies between two step levels.
    int level, column;
    if (terrain.TileAt(x, y, &level, &column) &&
        (terrain.type_of_column(column) == TerrainType::kStairsUp ||
         terrain.type_of_column(column) == TerrainType::kStairsDown)) {
      const double steps = h / (level == 0 ? 0.05 : 0.23);
      risers += std::abs(steps - std::round(steps)) > 0.05;
    }
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(risers, 300);
}

// Contact of a small sphere with one heightfield triangle: the contact distance equals the
// distance to the plane of the triangle Height() uses (the other diagonal would be off by cm).
TEST(TerrainHeight, AgreesWithHeightfieldContacts) {
  TerrainConfig c;
  c.types = {"rough"};
  c.num_levels = 1;
  c.tile_size = 4.0;
  c.resolution = 0.5;
  c.rough_min = c.rough_max = 0.3;
  c.rough_cell = 0.5;
  c.platform = 0.0;
  c.border = 0.0;
  const TerrainMap terrain(c);
  const MjModelPtr m = BuildSceneModel(TinyRobot(), SimConfig{}, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  const int foot = mj_name2id(m.get(), mjOBJ_GEOM, "left_foot");
  const int terrain_id = mj_name2id(m.get(), mjOBJ_GEOM, "terrain");
  const double radius = m->geom_size[3 * foot];
  const Eigen::MatrixXf& h = terrain.heights();
  int checked = 0;
  for (int r = 1; r < terrain.nrow() - 2; ++r) {
    for (int col = 1; col < terrain.ncol() - 2; ++col) {
      for (int upper = 0; upper < 2; ++upper) {
        // A point deep inside one triangle of cell (r, col).
        const double u = upper ? 0.25 : 0.75, v = upper ? 0.75 : 0.25;
        const double x0 = -terrain.half_x() + col * 0.5, y0 = -terrain.half_y() + r * 0.5;
        Eigen::Vector3d a(x0, y0, h(r, col)), b, e;
        if (upper) {
          b = {x0, y0 + 0.5, h(r + 1, col)};
          e = {x0 + 0.5, y0 + 0.5, h(r + 1, col + 1)};
        } else {
          b = {x0 + 0.5, y0, h(r, col + 1)};
          e = {x0 + 0.5, y0 + 0.5, h(r + 1, col + 1)};
        }
        Eigen::Vector3d normal = (b - a).cross(e - a).normalized();
        if (normal.z() < 0) normal = -normal;
        const double x = x0 + u * 0.5, y = y0 + v * 0.5;
        // Sphere centre 4 mm inside the surface along the normal, the rest of the robot high.
        const Eigen::Vector3d surface(x, y, terrain.Height(x, y));
        const Eigen::Vector3d centre = surface + normal * (radius - 0.004);
        mj_resetData(m.get(), d.get());
        d->qpos[2] = 5.0;
        mj_kinematics(m.get(), d.get());
        // Shift the free body so that the foot sphere lands on `centre`.
        for (int k = 0; k < 3; ++k) d->qpos[k] += centre[k] - d->geom_xpos[3 * foot + k];
        mj_forward(m.get(), d.get());
        double dist = 1.0;
        int found = 0;
        for (int i = 0; i < d->ncon; ++i) {
          const mjContact& con = d->contact[i];
          if ((con.geom1 == foot && con.geom2 == terrain_id) ||
              (con.geom2 == foot && con.geom1 == terrain_id)) {
            dist = std::min(dist, con.dist);
            ++found;
          }
        }
        ASSERT_GE(found, 1) << "no contact at cell " << r << ", " << col;
        EXPECT_NEAR(dist, -0.004, 1e-4) << "cell " << r << ", " << col << " upper " << upper;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(BuildSceneModel, TinyRobotFallsOnHeightfieldWithoutWarnings) {
  const TerrainMap terrain(MixedTerrain());
  const MjModelPtr m = BuildSceneModel(TinyRobot(), SimConfig{}, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  const Eigen::Vector2d p = terrain.TileCenter(1, 0);  // stairs_up
  d->qpos[0] = p.x() + 1.2;
  d->qpos[1] = p.y();
  d->qpos[2] = terrain.Height(p.x() + 1.2, p.y()) + 0.6;
  for (int i = 0; i < 400; ++i) mj_step(m.get(), d.get());
  EXPECT_EQ(testing::CountWarnings(d.get()), 0);
  for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i]));
  // It came to rest on the stairs, not through them.
  EXPECT_GT(d->qpos[2], terrain.Height(d->qpos[0], d->qpos[1]));
  EXPECT_LT(d->qpos[2], terrain.Height(d->qpos[0], d->qpos[1]) + 0.6);
}

}  // namespace
}  // namespace hmloco
