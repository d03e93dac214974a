#include "app/config/env_config_loader.h"

#include <cmath>
#include <sstream>

namespace hmloco::app {
namespace {

void ReadSim(ConfigReader r, SimConfig* c) {
  r.Get("dt", &c->dt, 1e-5, 0.1);
  r.Get("decimation", &c->decimation, 1, 100);
  r.Get("iterations", &c->iterations, 1, 1000);
  r.Retired("ls_iterations", "MuJoCo 2.2.2 has no line-search iteration option");
  r.GetChoice("solver", &c->solver, {"newton", "cg", "pgs"});
  r.GetChoice("cone", &c->cone, {"pyramidal", "elliptic"});
  r.Get("analytic_sphere_hfield", &c->analytic_sphere_hfield);
  r.Finish();
}

void ReadRobot(ConfigReader r, RobotConfig* c) {
  r.Get("mjcf", &c->mjcf);
  r.Get("action_scale", &c->action_scale, 1e-6, 100.0);
  r.Get("spawn_height", &c->spawn_height, 0.0, 10.0);
  r.Get("base_body", &c->base_body);
  r.Get("torso_body", &c->torso_body);
  r.Get("foot_bodies", &c->foot_bodies);
  r.Retired("imu_site", "the base velocities are the pelvis free joint's; no observation reads "
                        "the torso IMU (docs/policy-format.md)");
  if (r.Has("joints")) {
    c->joints.clear();
    r.ForEach("joints", [&](ConfigReader& j, int) {
      JointConfig joint;
      j.Get("name", &joint.name);
      if (joint.name.empty()) j.Fail("name", "every joint needs a name");
      for (size_t k = 0; k < c->joints.size(); ++k) {
        if (c->joints[k].name == joint.name) {
          j.Fail("name", "joint '" + joint.name + "' is listed twice (first as joints[" +
                             std::to_string(k) + "]): one action per joint");
        }
      }
      j.Get("default_pos", &joint.default_pos, -10.0, 10.0);
      j.Get("kp", &joint.kp, 0.0, 1e6);
      j.Get("kd", &joint.kd, 0.0, 1e6);
      c->joints.push_back(joint);
    });
  }
  r.Finish();
}

void ReadTerrain(ConfigReader r, TerrainConfig* c) {
  r.GetChoice("mode", &c->mode, {"plane", "curriculum"});
  r.Get("types", &c->types);
  r.Get("num_levels", &c->num_levels, 1, 100);
  r.Get("tile_size", &c->tile_size, 0.5, 100.0);
  r.Get("resolution", &c->resolution, 0.005, 1.0);
  r.Get("border", &c->border, 0.0, 100.0);
  r.Get("seed", &c->seed);
  r.Get("slope_rise_min", &c->slope_rise_min, 0.0, 2.0);
  r.Get("slope_rise_max", &c->slope_rise_max, 0.0, 2.0);
  r.Get("rough_min", &c->rough_min, 0.0, 1.0);
  r.Get("rough_max", &c->rough_max, 0.0, 1.0);
  r.Get("rough_cell", &c->rough_cell, 0.005, 10.0);
  r.Get("step_min", &c->step_min, 0.0, 1.0);
  r.Get("step_max", &c->step_max, 0.0, 1.0);
  r.Get("tread", &c->tread, 0.01, 10.0);
  r.Get("box_min", &c->box_min, 0.0, 2.0);
  r.Get("box_max", &c->box_max, 0.0, 2.0);
  r.Get("box_size_min", &c->box_size_min, 0.01, 10.0);
  r.Get("box_size_max", &c->box_size_max, 0.01, 10.0);
  r.Get("platform", &c->platform, 0.0, 100.0);
  r.Get("curriculum", &c->curriculum);
  r.Get("max_init_level", &c->max_init_level, 0, 100);
  r.Get("type_shares", &c->type_shares);
  r.Finish();
}

void ReadHeightmap(ConfigReader r, HeightmapConfig* c) {
  r.Get("enabled", &c->enabled);
  r.Get("source", &c->source);
  r.Get("length", &c->length, 0.0, 20.0);
  r.Get("width", &c->width, 0.0, 20.0);
  r.Get("resolution", &c->resolution, 1e-3, 5.0);
  r.Get("offset_x", &c->offset_x, -10.0, 10.0);
  r.Get("missing_value", &c->missing_value);
  r.Get("clip", &c->clip, 0.0, 100.0);
  r.Get("base_offset", &c->base_offset, -10.0, 10.0);
  r.Get("eds_model", &c->eds_model);
  if (c->enabled && c->source == "eds" && c->eds_model.empty()) {
    r.Fail("eds_model", "source 'eds' needs a model file (written by hmloco train-eds), or "
                        "'random' to time an untrained one");
  }
  ConfigReader n = r.Child("noise");
  n.Get("std", &c->noise.std, 0.0, 10.0);
  n.Get("offset_std", &c->noise.offset_std, 0.0, 10.0);
  n.Get("outlier_prob", &c->noise.outlier_prob, 0.0, 1.0);
  n.Get("outlier_scale", &c->noise.outlier_scale, 0.0, 10.0);
  n.Get("dropout_prob", &c->noise.dropout_prob, 0.0, 1.0);
  n.Get("drift_std", &c->noise.drift_std, 0.0, 10.0);
  n.Finish();
  r.Finish();
}

// The grid's size in points (each one a network input and a terrain lookup per step) and its
// reach from the robot: beyond the terrain's border a robot on an edge tile would read outside
// the heightfield.
void CheckHeightmapFitsTerrain(const ConfigReader& root, const HeightmapConfig& h,
                               const TerrainConfig& t) {
  constexpr double kMaxPoints = 10000;  // 100 x 100; the default grid has 165
  const double nx = std::round(h.length / h.resolution) + 1;
  const double ny = std::round(h.width / h.resolution) + 1;
  if (nx * ny > kMaxPoints) {
    std::ostringstream s;
    s << "a " << h.length << " x " << h.width << " m grid at " << h.resolution << " m has " << nx
      << " x " << ny << " = " << nx * ny << " points, more than " << kMaxPoints;
    root.Fail("heightmap.resolution", s.str());
  }
  if (!h.enabled || t.mode != "curriculum") return;
  const double reach = std::hypot(std::abs(h.offset_x) + h.length / 2, h.width / 2);
  if (reach > t.border) {
    std::ostringstream s;
    s << "the grid reaches " << reach << " m from the robot (offset_x + length / 2, width / 2), "
      << "beyond terrain.border (" << t.border << " m): robots on edge tiles would read outside "
      << "the terrain; shrink the grid or widen the border";
    root.Fail("heightmap.length", s.str());
  }
}

void ReadCommands(ConfigReader r, CommandConfig* c) {
  r.Get("vx_min", &c->vx_min, -10.0, 10.0);
  r.Get("vx_max", &c->vx_max, -10.0, 10.0);
  r.Get("vy_min", &c->vy_min, -10.0, 10.0);
  r.Get("vy_max", &c->vy_max, -10.0, 10.0);
  r.Get("wz_min", &c->wz_min, -10.0, 10.0);
  r.Get("wz_max", &c->wz_max, -10.0, 10.0);
  r.Get("resample_s", &c->resample_s, 1e-3, 1e6);
  r.Get("standing_share", &c->standing_share, 0.0, 1.0);
  r.Get("heading_mode", &c->heading_mode);
  r.Get("heading_stiffness", &c->heading_stiffness, 0.0, 100.0);
  r.Get("gait_period_s", &c->gait_period_s, 0.1, 10.0);
  r.Finish();
}

// rewards: {term_name: weight} or {term_name: {weight: w, param: value, ...}}.
void ReadRewards(ConfigReader r, std::vector<RewardTermConfig>* terms) {
  if (r.Keys().empty()) return;
  terms->clear();
  for (const std::string& name : r.Keys()) {
    RewardTermConfig term;
    term.name = name;
    const YAML::Node node = r.Raw(name);
    if (node.IsScalar()) {
      r.Get(name, &term.weight);
    } else {
      ConfigReader t = r.Child(name);
      t.Get("weight", &term.weight);
      t.Get("term", &term.term);
      for (const std::string& key : t.Keys()) {
        if (key == "weight" || key == "term") continue;
        const YAML::Node v = t.Raw(key);
        double number = 0;
        if (v.IsScalar() && YAML::convert<double>::decode(v, number)) {
          term.params[key] = number;
        } else if (v.IsScalar()) {
          term.string_params[key] = v.Scalar();
        } else if (v.IsSequence()) {
          std::string joined;
          for (const YAML::Node& e : v) joined += (joined.empty() ? "" : ",") + e.Scalar();
          term.string_params[key] = joined;
        } else {
          t.Fail(key, "expected a number, a string or a list of strings");
        }
      }
      t.Finish();
    }
    terms->push_back(term);
  }
  r.Finish();
}

void ReadObservationGroup(ConfigReader r, ObservationGroupConfig* g) {
  r.Get("history", &g->history, 1, 100);
  r.Get("noise", &g->noise);
  if (r.Has("terms")) {
    g->terms.clear();
    r.ForEach("terms", [&](ConfigReader& t, int) {
      ObservationTermConfig term;
      t.Get("name", &term.name);
      t.Get("scale", &term.scale);
      t.Get("noise", &term.noise, 0.0, 100.0);
      t.Get("clip", &term.clip, 0.0, 1e9);
      g->terms.push_back(term);
    });
  }
  r.Finish();
}

void ReadTerminations(ConfigReader r, TerminationConfig* c) {
  r.Get("illegal_contact_bodies", &c->illegal_contact_bodies);
  r.Get("min_base_height", &c->min_base_height, -10.0, 10.0);
  r.Get("max_tilt", &c->max_tilt, 0.0, 3.2);
  r.Finish();
}

}  // namespace

void ReadEnvConfig(ConfigReader& root, EnvConfig* config) {
  ConfigReader env = root.Child("env");
  env.Get("num_envs", &config->num_envs, 1, 1 << 20);
  env.Get("seed", &config->seed, 0);
  env.Get("threads", &config->threads, 0, 1024);
  env.Get("episode_length_s", &config->episode_length_s, 0.01, 1e5);
  env.Finish();
  ReadSim(root.Child("sim"), &config->sim);
  ReadRobot(root.Child("robot"), &config->robot);
  ReadTerrain(root.Child("terrain"), &config->terrain);
  ReadHeightmap(root.Child("heightmap"), &config->heightmap);
  CheckHeightmapFitsTerrain(root, config->heightmap, config->terrain);
  ReadCommands(root.Child("commands"), &config->commands);
  ReadRewards(root.Child("rewards"), &config->rewards);
  ConfigReader obs = root.Child("observations");
  ReadObservationGroup(obs.Child("policy"), &config->policy_obs);
  ReadObservationGroup(obs.Child("critic"), &config->critic_obs);
  obs.Finish();
  ReadTerminations(root.Child("terminations"), &config->terminations);
}

}  // namespace hmloco::app
