#include "envs/mdp/robot_state_updater.h"

#include <cmath>
#include <utility>

namespace hmloco {
namespace {

int BodyId(const mjModel* m, const std::string& name, const std::string& path) {
  const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (id < 0) throw ConfigError(path, "no body '" + name + "' in the model");
  return id;
}

}  // namespace

RobotStateUpdater::RobotStateUpdater(const mjModel* model, const RobotConfig& robot,
                                     const TerminationConfig& terminations,
                                     const PdController& pd, double soft_limit_factor)
    : model_(model), pd_(pd), geom_role_(model->ngeom, 0) {
  base_body_ = BodyId(model, robot.base_body, "robot.base_body");
  const int root_joint = model->body_jntadr[base_body_];
  if (root_joint < 0 || model->jnt_type[root_joint] != mjJNT_FREE) {
    throw ConfigError("robot.base_body", "body '" + robot.base_body + "' has no free joint");
  }
  root_qpos_adr_ = model->jnt_qposadr[root_joint];
  root_dof_adr_ = model->jnt_dofadr[root_joint];
  terrain_geom_ = mj_name2id(model, mjOBJ_GEOM, "terrain");
  if (terrain_geom_ < 0) throw ConfigError("terrain", "the model has no geom named 'terrain'");
  if (robot.foot_bodies.size() != 2) {
    throw ConfigError("robot.foot_bodies", "exactly two foot bodies (left, right) are needed");
  }
  std::vector<int> illegal;
  for (size_t i = 0; i < terminations.illegal_contact_bodies.size(); ++i) {
    illegal.push_back(BodyId(model, terminations.illegal_contact_bodies[i],
                             "terminations.illegal_contact_bodies[" + std::to_string(i) + "]"));
  }
  for (int f = 0; f < 2; ++f) {
    foot_body_[f] = BodyId(model, robot.foot_bodies[f],
                           "robot.foot_bodies[" + std::to_string(f) + "]");
  }
  for (int g = 0; g < model->ngeom; ++g) {
    const int body = model->geom_bodyid[g];
    if (body == foot_body_[0]) geom_role_[g] = 1;
    if (body == foot_body_[1]) geom_role_[g] = 2;
    const bool collides = model->geom_contype[g] != 0 || model->geom_conaffinity[g] != 0;
    for (int f = 0; f < 2; ++f) {
      if (collides && body == foot_body_[f]) sole_geoms_[f].push_back(g);
    }
    for (int b : illegal) {
      if (body == b) geom_role_[g] = 3;
    }
  }
  const int n = pd.num_joints();
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    const int joint = mj_name2id(model, mjOBJ_JOINT, pd.joint_names()[i].c_str());
    const double lo = model->jnt_range[2 * joint], hi = model->jnt_range[2 * joint + 1];
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo) * soft_limit_factor;
    lower_[i] = model->jnt_limited[joint] ? mid - half : -1e9;
    upper_[i] = model->jnt_limited[joint] ? mid + half : 1e9;
  }
}

void RobotStateUpdater::Allocate(RobotState* state) const {
  state->Allocate(pd_.num_joints());
  state->joint_lower = lower_;
  state->joint_upper = upper_;
  for (int f = 0; f < 2; ++f) {
    state->feet[f].sole_points_w.setZero(3, static_cast<Eigen::Index>(sole_geoms_[f].size()));
  }
}

void RobotStateUpdater::UpdateKinematics(const mjData* d, const TerrainMap& terrain,
                                         RobotState* s) const {
  const mjtNum* q = d->qpos + root_qpos_adr_;
  const mjtNum* v = d->qvel + root_dof_adr_;
  s->base_pos_w = Eigen::Vector3d(q[0], q[1], q[2]);
  s->base_quat_w = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
  const Eigen::Matrix3d rot = s->base_quat_w.toRotationMatrix();  // base -> world
  // Free joint: linear velocity in the world frame, angular velocity in the body frame.
  s->base_lin_vel_b = rot.transpose() * Eigen::Vector3d(v[0], v[1], v[2]);
  s->base_ang_vel_b = Eigen::Vector3d(v[3], v[4], v[5]);
  s->projected_gravity_b = rot.transpose() * Eigen::Vector3d(0, 0, -1);
  s->base_yaw = std::atan2(rot(1, 0), rot(0, 0));
  s->base_height = s->base_pos_w.z() - terrain.Height(s->base_pos_w.x(), s->base_pos_w.y());
  for (int i = 0; i < pd_.num_joints(); ++i) {
    s->joint_pos[i] = d->qpos[pd_.qpos_adr()[i]];
    s->joint_vel[i] = d->qvel[pd_.dof_adr()[i]];
  }
  s->joint_pos_rel = s->joint_pos - pd_.default_pos();
  for (int f = 0; f < 2; ++f) {
    const int body = foot_body_[f];
    mjtNum vel[6];  // (angular 3, linear 3), world frame
    mj_objectVelocity(model_, d, mjOBJ_BODY, body, vel, 0);
    s->feet[f].pos_w = Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1],
                                       d->xpos[3 * body + 2]);
    s->feet[f].vel_w = Eigen::Vector3d(vel[3], vel[4], vel[5]);
    s->feet[f].height = s->feet[f].pos_w.z() - terrain.Height(s->feet[f].pos_w.x(),
                                                               s->feet[f].pos_w.y());
    for (size_t k = 0; k < sole_geoms_[f].size(); ++k) {
      const mjtNum* p = d->geom_xpos + 3 * sole_geoms_[f][k];
      s->feet[f].sole_points_w.col(static_cast<Eigen::Index>(k)) = Eigen::Vector3d(p[0], p[1], p[2]);
    }
  }
}

void RobotStateUpdater::Reset(const mjData* d, const TerrainMap& terrain, RobotState* s) const {
  UpdateKinematics(d, terrain, s);
  s->joint_acc.setZero();
  s->torque.setZero();
  s->action.setZero();
  s->last_action.setZero();
  for (FootState& foot : s->feet) {  // timers and forces cleared, kinematics kept
    FootState cleared;
    cleared.pos_w = foot.pos_w;
    cleared.vel_w = foot.vel_w;
    cleared.height = foot.height;
    cleared.sole_points_w.swap(foot.sole_points_w);
    foot = std::move(cleared);
  }
  s->illegal_contact = false;
  s->terminated = false;
  s->episode_step = 0;
  s->gait_phase = 0.0;
}

void RobotStateUpdater::Update(const mjData* d, const TerrainMap& terrain, double dt,
                               RobotState* s) const {
  // joint_acc from the velocity change over the control step (before joint_vel is refreshed).
  const Eigen::VectorXd& previous_vel = s->joint_vel;
  for (int i = 0; i < pd_.num_joints(); ++i) {
    s->joint_acc[i] = (d->qvel[pd_.dof_adr()[i]] - previous_vel[i]) / dt;
  }
  UpdateKinematics(d, terrain, s);

  double foot_force[2] = {0.0, 0.0};
  Eigen::Vector3d foot_force_w[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool illegal = false;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    int other;
    if (con.geom1 == terrain_geom_) {
      other = con.geom2;
    } else if (con.geom2 == terrain_geom_) {
      other = con.geom1;
    } else {
      continue;
    }
    const unsigned char role = geom_role_[other];
    if (role == 0) continue;
    mjtNum force[6];  // contact frame: normal first
    mj_contactForce(model_, d, c, force);
    if (role == 3) {
      illegal |= force[0] > contact_force_threshold_;
    } else {
      foot_force[role - 1] += force[0];
      // con.frame's rows are the normal (from geom1 to geom2) and the two tangents; the force
      // pushes geom2 along +normal, so it acts on the foot with this sign when the foot is geom2.
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(con.frame);
      const Eigen::Vector3d on_geom2 =
          frame.transpose() * Eigen::Vector3d(force[0], force[1], force[2]);
      foot_force_w[role - 1] += other == con.geom2 ? on_geom2 : Eigen::Vector3d(-on_geom2);
    }
  }
  s->illegal_contact = illegal;

  for (int f = 0; f < 2; ++f) {
    FootState& foot = s->feet[f];
    const bool contact = foot_force[f] > contact_force_threshold_;
    foot.contact_force = foot_force[f];
    foot.contact_force_w = foot_force_w[f];
    foot.first_contact = contact && !foot.in_contact;
    foot.first_air = !contact && foot.in_contact;
    if (foot.first_contact) {
      foot.last_air_time = foot.air_time;
      foot.air_time = 0.0;
    }
    if (foot.first_air) {
      foot.last_contact_time = foot.contact_time;
      foot.contact_time = 0.0;
    }
    if (contact) {
      foot.contact_time += dt;
    } else {
      foot.air_time += dt;
    }
    foot.in_contact = contact;
  }
  s->step_dt = dt;
}

}  // namespace hmloco
