#include "envs/observations/observation_mirror.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "envs/env_config.h"

namespace hmloco {
namespace {

// "left_x" <-> "right_x"; a name with neither prefix is its own partner.
std::string PartnerName(const std::string& name) {
  for (const auto& [from, to] : {std::pair{"left_", "right_"}, std::pair{"right_", "left_"}}) {
    const std::string prefix = from;
    if (name.rfind(prefix, 0) == 0) return to + name.substr(prefix.size());
  }
  return name;
}

std::string Axis(const mjtNum* a) {
  char text[64];
  std::snprintf(text, sizeof(text), "(%.3g, %.3g, %.3g)", a[0], a[1], a[2]);
  return text;
}

}  // namespace

SignedPermutation JointMirror(const mjModel* model, const PdController& pd) {
  const std::vector<std::string>& names = pd.joint_names();
  const int n = pd.num_joints();
  // World joint axes at the reference pose (qpos0).
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(model), mj_deleteData);
  mj_kinematics(model, d.get());
  std::vector<int> joint_id(n);
  for (int i = 0; i < n; ++i) joint_id[i] = mj_name2id(model, mjOBJ_JOINT, names[i].c_str());

  SignedPermutation mirror;
  for (int i = 0; i < n; ++i) {
    const std::string partner_name = PartnerName(names[i]);
    int partner = -1;
    for (int k = 0; k < n; ++k) {
      if (names[k] == partner_name) partner = k;
    }
    if (partner < 0) {
      throw ConfigError("robot.joints", "joint '" + names[i] + "' has no mirror partner '" +
                                            partner_name + "' among the actuated joints");
    }
    const mjtNum* a = d->xaxis + 3 * joint_id[i];
    const mjtNum* b = d->xaxis + 3 * joint_id[partner];
    // s = -(M a) . b with M = diag(1, -1, 1).
    const double s = -(a[0] * b[0] - a[1] * b[1] + a[2] * b[2]);
    if (std::abs(std::abs(s) - 1.0) > 1e-6) {
      throw ConfigError("robot.joints", "joints '" + names[i] + "' and '" + partner_name +
                                            "' are not mirror images: world axes " + Axis(a) +
                                            " and " + Axis(b));
    }
    const float sign = s > 0 ? 1.0f : -1.0f;
    const double mirrored_default = sign * pd.default_pos()[partner];
    if (std::abs(mirrored_default - pd.default_pos()[i]) > 1e-9) {
      throw ConfigError("robot.joints", "default_pos of '" + names[i] + "' (" +
                                            std::to_string(pd.default_pos()[i]) +
                                            ") is not the mirror of '" + partner_name + "' (" +
                                            std::to_string(pd.default_pos()[partner]) + ")");
    }
    mirror.source.push_back(partner);
    mirror.sign.push_back(sign);
  }
  return mirror;
}

SignedPermutation TermMirror(MirrorRule rule, int size, const MirrorContext& context) {
  auto expect_size = [&](int want, const char* what) {
    if (size != want) {
      throw std::invalid_argument(std::string("TermMirror: a ") + what + " term has " +
                                  std::to_string(want) + " values, got " + std::to_string(size));
    }
  };
  switch (rule) {
    case MirrorRule::kVector:
      expect_size(3, "vector");
      return SignedPermutation::Signs({1, -1, 1});
    case MirrorRule::kAxial:
      expect_size(3, "angular velocity");
      return SignedPermutation::Signs({-1, 1, -1});
    case MirrorRule::kCommand:
      expect_size(3, "velocity command");
      return SignedPermutation::Signs({1, -1, -1});
    case MirrorRule::kHalfPeriod:
      expect_size(2, "gait clock");
      return SignedPermutation::Signs({-1, -1});
    case MirrorRule::kJoints:
      expect_size(context.joints.size(), "joint");
      return context.joints;
    case MirrorRule::kGridRows: {
      expect_size(context.grid.nx * context.grid.ny, "heightmap");
      SignedPermutation p;
      for (int iy = 0; iy < context.grid.ny; ++iy) {
        for (int ix = 0; ix < context.grid.nx; ++ix) {
          p.source.push_back((context.grid.ny - 1 - iy) * context.grid.nx + ix);
          p.sign.push_back(1.0f);
        }
      }
      return p;
    }
    case MirrorRule::kFeet:
      expect_size(2, "per-foot");
      return SignedPermutation{{1, 0}, {1.0f, 1.0f}};
    case MirrorRule::kInvariant:
      return SignedPermutation::Identity(size);
    case MirrorRule::kNone:
      break;
  }
  throw std::invalid_argument("TermMirror: the term has no mirror rule");
}

}  // namespace hmloco
