#include "envs/scene.h"

#include "envs/mujoco_handlers.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>

namespace hmloco {
namespace {

namespace fs = std::filesystem;

// The generated scene enters MuJoCo through a VFS under this name, as if it lay in the robot's
// directory: MJCF resolves <include> (and the robot's meshes) relative to the main file's
// directory, and 2.2.2's VFS matches names without their path, so the robot file is then read
// from disk next to it.
constexpr char kSceneFileName[] = "hmloco_generated_scene.xml";
constexpr double kHfieldBase = 1.0;     // thickness of the heightfield below its lowest point (m)
constexpr double kMinElevation = 0.01;  // elevation range of an all-flat heightfield (m)

const char* SolverKeyword(const std::string& solver) {
  if (solver == "newton") return "Newton";
  if (solver == "cg") return "CG";
  if (solver == "pgs") return "PGS";
  throw ConfigError("sim.solver", "unknown solver '" + solver + "'; known: newton, cg, pgs");
}

void ValidateSim(const SimConfig& sim) {
  if (!(sim.dt > 0.0)) {
    std::ostringstream s;
    s << "must be > 0, got " << sim.dt;
    throw ConfigError("sim.dt", s.str());
  }
  if (sim.iterations < 1) {
    throw ConfigError("sim.iterations", "must be >= 1, got " + std::to_string(sim.iterations));
  }
  if (sim.cone != "pyramidal" && sim.cone != "elliptic") {
    throw ConfigError("sim.cone", "unknown cone '" + sim.cone + "'; known: pyramidal, elliptic");
  }
  SolverKeyword(sim.solver);
}

double Elevation(const TerrainMap& terrain) { return HeightfieldElevation(terrain); }

// The heightfield's cells (nrow x ncol) and half extents: the map's, or a window of it.
struct HfieldShape {
  int nrow, ncol;
  double half_x, half_y;
};

HfieldShape MapShape(const TerrainMap& terrain) {
  return {terrain.nrow(), terrain.ncol(), terrain.half_x(), terrain.half_y()};
}

std::string SceneXml(const SimConfig& sim, const TerrainMap& terrain, const HfieldShape& hfield,
                     const std::string& robot_file) {
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"hmloco_scene\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <option timestep=\"" << sim.dt << "\" iterations=\"" << sim.iterations << "\" solver=\""
    << SolverKeyword(sim.solver) << "\" cone=\"" << sim.cone
    << "\"/>\n"
    // A robot-sized extent keeps the depth cameras' near plane (znear * extent) at 2 cm.
    << "  <statistic extent=\"2\" center=\"0 0 0.8\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"1280\" offheight=\"960\"/>\n"
    << "    <quality shadowsize=\"2048\"/>\n"
    << "    <map znear=\"0.01\" zfar=\"50\"/>\n"
    << "  </visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"terrain_tex\" type=\"2d\" builtin=\"checker\" rgb1=\"0.42 0.45 0.48\""
       " rgb2=\"0.32 0.35 0.38\" width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"terrain_mat\" texture=\"terrain_tex\" texrepeat=\"1 1\""
       " texuniform=\"true\"/>\n";
  if (!terrain.is_plane()) {
    x << "    <hfield name=\"terrain\" nrow=\"" << hfield.nrow << "\" ncol=\"" << hfield.ncol
      << "\" size=\"" << hfield.half_x << " " << hfield.half_y << " " << Elevation(terrain) << " "
      << kHfieldBase << "\"/>\n";
  }
  x << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 20\" dir=\"0.3 0.2 -1\""
       " castshadow=\"false\"/>\n";
  const char* common =
      "group=\"0\" contype=\"1\" conaffinity=\"1\" condim=\"3\" friction=\"1 0.005 0.0001\""
      " material=\"terrain_mat\"";
  if (terrain.is_plane()) {
    x << "    <geom name=\"terrain\" type=\"plane\" size=\"0 0 0.05\" " << common << "/>\n";
  } else {
    // The geom sits at the lowest terrain point: hfield data in [0, 1] map to
    // [min_height, min_height + elevation].
    x << "    <geom name=\"terrain\" type=\"hfield\" hfield=\"terrain\" pos=\"0 0 "
      << terrain.min_height() << "\" " << common << "/>\n";
  }
  x << "  </worldbody>\n"
    << "  <include file=\"" << robot_file << "\"/>\n"
    << "</mujoco>\n";
  return x.str();
}

void FillHeightfield(const TerrainMap& terrain, mjModel* m) {
  const int geom_id = mj_name2id(m, mjOBJ_GEOM, "terrain");
  const int hfield_id = m->geom_dataid[geom_id];
  const int nrow = terrain.nrow(), ncol = terrain.ncol();
  const double scale = 1.0 / Elevation(terrain);
  const double min = terrain.min_height();
  const Eigen::MatrixXf& h = terrain.heights();
  float* data = m->hfield_data + m->hfield_adr[hfield_id];  // (nrow x ncol), row-major
  for (int r = 0; r < nrow; ++r) {
    for (int c = 0; c < ncol; ++c) {
      data[r * ncol + c] = static_cast<float>((h(r, c) - min) * scale);
    }
  }
}

}  // namespace

std::string ResolveRepoPath(const std::string& path) {
  if (path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute()) return path;
  std::error_code ec;
  if (fs::exists(p, ec)) return path;
  return std::string(HMLOCO_SOURCE_DIR) + "/" + path;
}

double HeightfieldElevation(const TerrainMap& terrain) {
  return std::max(terrain.max_height() - terrain.min_height(), kMinElevation);
}

namespace {

MjModelPtr LoadScene(const RobotConfig& robot, const SimConfig& sim, const TerrainMap& terrain,
                     const HfieldShape& hfield) {
  InstallMujocoHandlers();
  ValidateSim(sim);
  std::error_code ec;
  const fs::path robot_path = fs::absolute(ResolveRepoPath(robot.mjcf), ec);
  if (robot.mjcf.empty() || ec || !fs::is_regular_file(robot_path, ec)) {
    throw ConfigError("robot.mjcf", "no robot model file '" + robot.mjcf + "'");
  }
  const std::string xml = SceneXml(sim, terrain, hfield, robot_path.filename().string());

  // mjVFS holds fixed arrays of names (about 2 MB): keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kSceneFileName, static_cast<int>(xml.size())) != 0) {
    throw ConfigError("robot.mjcf", "cannot place the generated scene in a MuJoCo VFS");
  }
  const int file_id = mj_findFileVFS(vfs.get(), kSceneFileName);
  std::memcpy(vfs->filedata[file_id], xml.data(), xml.size());

  const std::string scene_path = (robot_path.parent_path() / kSceneFileName).string();
  char error[1024] = "";
  mjModel* m = mj_loadXML(scene_path.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) {
    throw ConfigError("robot.mjcf",
                      "MuJoCo cannot load '" + robot_path.string() + "' in the scene: " + error);
  }
  MjModelPtr model(m);
  const int terrain_id = mj_name2id(m, mjOBJ_GEOM, "terrain");
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 && g != terrain_id) {
      throw ConfigError("robot.mjcf", "'" + robot.mjcf +
                                          "' adds a world geom; the scene's terrain must be the "
                                          "only one");
    }
  }
  // SimConfig wins over any <option> the robot file may carry.
  m->opt.timestep = sim.dt;
  m->opt.iterations = sim.iterations;
  m->opt.solver = sim.solver == "newton" ? mjSOL_NEWTON : sim.solver == "cg" ? mjSOL_CG : mjSOL_PGS;
  m->opt.cone = sim.cone == "elliptic" ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  return model;
}

}  // namespace

MjModelPtr BuildSceneModel(const RobotConfig& robot, const SimConfig& sim,
                           const TerrainMap& terrain) {
  MjModelPtr model = LoadScene(robot, sim, terrain, MapShape(terrain));
  if (!terrain.is_plane()) FillHeightfield(terrain, model.get());
  return model;
}

MjModelPtr BuildWindowSceneModel(const RobotConfig& robot, const SimConfig& sim,
                                 const TerrainMap& terrain, int window_nrow, int window_ncol) {
  if (terrain.is_plane()) return BuildSceneModel(robot, sim, terrain);
  const int nrow = std::clamp(window_nrow, 2, terrain.nrow());
  const int ncol = std::clamp(window_ncol, 2, terrain.ncol());
  // Cell spacing as the map's: half extent = (cells - 1) / 2 x spacing.
  const double dx = 2.0 * terrain.half_x() / (terrain.ncol() - 1);
  const double dy = 2.0 * terrain.half_y() / (terrain.nrow() - 1);
  return LoadScene(robot, sim, terrain, {nrow, ncol, 0.5 * (ncol - 1) * dx, 0.5 * (nrow - 1) * dy});
}

}  // namespace hmloco
