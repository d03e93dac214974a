#include "app/config/env_config_loader.h"

#include <cmath>
#include <sstream>

#include "app/config/env_config_fields.h"

namespace hmloco::app {
namespace {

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

}  // namespace

void ReadEnvConfig(ConfigReader& root, EnvConfig* config) {
  ReadFields fields(root);
  Fields(fields, *config);
  CheckHeightmapFitsTerrain(root, config->heightmap, config->terrain);
  ReadRewards(root.Child("rewards"), &config->rewards);
}

YAML::Node WriteEnvConfig(EnvConfig config) {
  YAML::Node root(YAML::NodeType::Map);
  WriteFields writer(root);
  Fields(writer, config);
  YAML::Node rewards(YAML::NodeType::Map);
  for (const RewardTermConfig& t : config.rewards) {
    YAML::Node term(YAML::NodeType::Map);
    term["weight"] = ShortestText(t.weight);
    if (!t.term.empty()) term["term"] = t.term;
    for (const auto& [key, value] : t.params) term[key] = ShortestText(value);
    for (const auto& [key, value] : t.string_params) term[key] = value;
    rewards[t.name] = term;
  }
  root["rewards"] = rewards;
  return root;
}

}  // namespace hmloco::app
