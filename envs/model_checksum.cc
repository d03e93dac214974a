#include "envs/model_checksum.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace hmloco {
namespace {

// FNV-1a, 64 bits: no dependency, and stable across platforms for the same bytes.
class Fnv1a {
 public:
  void Add(const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  void AddInt(int v) { Add(&v, sizeof v); }
  // Doubles rounded to float first, so the last bits of the XML parser's arithmetic do not count.
  void AddReals(const mjtNum* v, int n) {
    for (int i = 0; i < n; ++i) {
      const float f = static_cast<float>(v[i]);
      Add(&f, sizeof f);
    }
  }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 1469598103934665603ull;
};

}  // namespace

std::string RobotModelChecksum(const mjModel* m) {
  Fnv1a h;
  for (int b = 1; b < m->nbody; ++b) {  // body 0 is the world
    h.AddInt(m->body_parentid[b]);
    h.AddReals(m->body_pos + 3 * b, 3);
    h.AddReals(m->body_quat + 4 * b, 4);
    h.AddReals(m->body_ipos + 3 * b, 3);
    h.AddReals(m->body_iquat + 4 * b, 4);
    h.AddReals(m->body_mass + b, 1);
    h.AddReals(m->body_inertia + 3 * b, 3);
  }
  for (int j = 0; j < m->njnt; ++j) {
    h.AddInt(m->jnt_type[j]);
    h.AddInt(m->jnt_bodyid[j]);
    h.AddInt(m->jnt_limited[j]);
    h.AddReals(m->jnt_pos + 3 * j, 3);
    h.AddReals(m->jnt_axis + 3 * j, 3);
    h.AddReals(m->jnt_range + 2 * j, 2);
    h.AddReals(m->jnt_stiffness + j, 1);
    // The joint's reference position (qpos0) for hinge / slide joints; a free joint's is the
    // body's initial pose, already hashed.
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) {
      h.AddReals(m->qpos0 + m->jnt_qposadr[j], 1);
    }
  }
  for (int i = 0; i < m->nv; ++i) {
    h.AddReals(m->dof_damping + i, 1);
    h.AddReals(m->dof_armature + i, 1);
    h.AddReals(m->dof_frictionloss + i, 1);
  }
  for (int a = 0; a < m->nu; ++a) {
    h.AddInt(m->actuator_trnid[2 * a]);
    h.AddInt(m->actuator_ctrllimited[a]);
    h.AddReals(m->actuator_ctrlrange + 2 * a, 2);
    h.AddReals(m->actuator_gear + 6 * a, 6);
    // A motor (the control law's ctrl = torque / gear) and not, say, a position servo.
    h.AddInt(m->actuator_dyntype[a]);
    h.AddInt(m->actuator_gaintype[a]);
    h.AddInt(m->actuator_biastype[a]);
    h.AddReals(m->actuator_gainprm + mjNGAIN * a, mjNGAIN);
    h.AddReals(m->actuator_biasprm + mjNBIAS * a, mjNBIAS);
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0) continue;  // the terrain and anything else fixed to the world
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual only
    h.AddInt(m->geom_bodyid[g]);
    h.AddInt(m->geom_type[g]);
    h.AddInt(m->geom_condim[g]);
    h.AddReals(m->geom_size + 3 * g, 3);
    h.AddReals(m->geom_pos + 3 * g, 3);
    h.AddReals(m->geom_quat + 4 * g, 4);
    h.AddReals(m->geom_friction + 3 * g, 3);
    h.AddInt(m->geom_contype[g]);
    h.AddInt(m->geom_conaffinity[g]);
    h.AddInt(m->geom_priority[g]);
    h.AddReals(m->geom_solref + mjNREF * g, mjNREF);
    h.AddReals(m->geom_solimp + mjNIMP * g, mjNIMP);
    h.AddReals(m->geom_margin + g, 1);
    h.AddReals(m->geom_gap + g, 1);
  }
  char text[40];
  std::snprintf(text, sizeof text, "%s:%016llx", kRobotModelChecksumScheme,
                static_cast<unsigned long long>(h.value()));
  return text;
}

}  // namespace hmloco
