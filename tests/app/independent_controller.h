// A deployer's controller for a hmloco policy, written from the policy file and the robot's MJCF
// alone (docs/policy-format.md): it reads the actor, the normalizer and the `/contract` group with
// plain HDF5, builds its own MuJoCo scene from the contract's scene settings, computes the policy
// observation from mjData as the contract's term definitions say, and runs the PD control law.
// It includes no hmloco header on purpose (IndependentController.IncludesNoHmlocoHeader): what it
// needs beyond the file is a gap in the file, not something it could quietly borrow from hmloco.
// Flat ground only: a policy with a heightmap term is refused.
#pragma once

#include <mujoco/mujoco.h>

#include <H5Cpp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace independent_controller {
namespace detail {

// The `/contract` group: scalars and strings are attributes, vectors and string lists datasets.
class Contract {
 public:
  Contract(const H5::H5File& file, const std::string& path)
      : path_(path), group_(OpenGroup(file, path)) {}

  double Number(const std::string& key) const {
    if (!group_.attrExists(key)) Missing(key);
    H5::Attribute attr = group_.openAttribute(key);
    if (attr.getTypeClass() != H5T_FLOAT && attr.getTypeClass() != H5T_INTEGER) {
      Fail("contract '" + key + "' is not a number");
    }
    double value = 0;
    attr.read(H5::PredType::NATIVE_DOUBLE, &value);
    return value;
  }

  std::string Text(const std::string& key) const {
    if (!group_.attrExists(key)) Missing(key);
    H5::Attribute attr = group_.openAttribute(key);
    if (attr.getTypeClass() != H5T_STRING) Fail("contract '" + key + "' is not a string");
    std::string value;
    attr.read(attr.getStrType(), value);
    return value;
  }

  std::vector<double> Numbers(const std::string& key) const {
    H5::DataSet ds = Dataset(key);
    if (ds.getTypeClass() != H5T_FLOAT) Fail("contract '" + key + "' is not a number list");
    std::vector<double> values(Length(ds, key));
    if (!values.empty()) ds.read(values.data(), H5::PredType::NATIVE_DOUBLE);
    return values;
  }

  std::vector<std::string> Texts(const std::string& key) const {
    H5::DataSet ds = Dataset(key);
    if (ds.getTypeClass() != H5T_STRING) Fail("contract '" + key + "' is not a string list");
    const size_t n = Length(ds, key);
    std::vector<std::string> values;
    if (n == 0) return values;
    // Variable-length UTF-8 strings, as h5py writes them too.
    H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
    type.setCset(H5T_CSET_UTF8);
    std::vector<char*> pointers(n, nullptr);
    ds.read(pointers.data(), type);
    for (char* p : pointers) values.emplace_back(p ? p : "");
    H5::DataSpace space = ds.getSpace();
    H5::DataSet::vlenReclaim(pointers.data(), type, space);
    return values;
  }

  // A number list of a known length.
  std::vector<double> Numbers(const std::string& key, size_t expected) const {
    std::vector<double> values = Numbers(key);
    if (values.size() != expected) {
      Fail("contract '" + key + "' has " + std::to_string(values.size()) + " values, expected " +
           std::to_string(expected));
    }
    return values;
  }

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what);
  }

 private:
  static H5::Group OpenGroup(const H5::H5File& file, const std::string& path) {
    if (!file.nameExists("contract")) throw std::runtime_error(path + ": no /contract group");
    return file.openGroup("contract");
  }

  [[noreturn]] void Missing(const std::string& key) const {
    Fail("the contract has no '" + key + "' (a file from before it was recorded: re-export it)");
  }

  H5::DataSet Dataset(const std::string& key) const {
    if (!group_.nameExists(key) || group_.childObjType(key) != H5O_TYPE_DATASET) Missing(key);
    return group_.openDataSet(key);
  }

  size_t Length(const H5::DataSet& ds, const std::string& key) const {
    H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) Fail("contract '" + key + "' is not 1-D");
    hsize_t n = 0;
    space.getSimpleExtentDims(&n);
    return static_cast<size_t>(n);
  }

  std::string path_;
  H5::Group group_;
};

inline double NumberAttribute(const H5::H5Object& object, const std::string& name,
                              const Contract& errors) {
  if (!object.attrExists(name)) errors.Fail("no attribute '" + name + "'");
  double value = 0;
  object.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &value);
  return value;
}

inline std::string TextAttribute(const H5::H5Object& object, const std::string& name,
                                 const Contract& errors) {
  if (!object.attrExists(name)) errors.Fail("no attribute '" + name + "'");
  H5::Attribute attr = object.openAttribute(name);
  std::string value;
  attr.read(attr.getStrType(), value);
  return value;
}

// A float32 or float64 dataset as a double matrix: (rows, cols), or (n, 1) for a 1-D one.
inline Eigen::MatrixXd ReadMatrix(const H5::Group& group, const std::string& name,
                                  const Contract& errors) {
  if (!group.nameExists(name)) errors.Fail("no dataset '" + name + "'");
  H5::DataSet ds = group.openDataSet(name);
  H5::DataSpace space = ds.getSpace();
  const int rank = space.getSimpleExtentNdims();
  if (rank != 1 && rank != 2) errors.Fail("dataset '" + name + "' is not 1-D or 2-D");
  hsize_t dims[2] = {0, 1};
  space.getSimpleExtentDims(dims);
  // HDF5 stores row-major; read into a row-major buffer, then copy.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(dims[0], dims[1]);
  if (m.size() > 0) ds.read(m.data(), H5::PredType::NATIVE_DOUBLE);
  return m;
}

inline std::string NumberText(double v) {
  std::ostringstream s;
  s.precision(17);  // round-trips: the compiled model gets the contract's exact values
  s << v;
  return s.str();
}

inline std::string ListText(const std::vector<double>& values) {
  std::string text;
  for (double v : values) {
    if (!text.empty()) text += ' ';
    text += NumberText(v);
  }
  return text;
}

}  // namespace detail

// How the PD torque is applied within a control step.
enum class PdUpdate {
  kEveryPhysicsStep,   // the contract's control law: the torque recomputed each physics step
  kOncePerControlStep  // a known deployer mistake: the first torque held for `decimation` steps
};

class IndependentController {
 public:
  // policy_path: the HDF5 policy file; repo_root: what the contract's `robot.mjcf` is relative to.
  // Throws std::runtime_error naming the file for anything missing or unsupported.
  IndependentController(const std::string& policy_path, const std::string& repo_root) {
    H5::Exception::dontPrint();
    H5::H5File file(policy_path, H5F_ACC_RDONLY);
    const detail::Contract contract(file, policy_path);
    ReadActor(file, contract);
    ReadControl(contract);
    BuildScene(contract, repo_root);
    ResolveRobot(contract);
    ReadObservationLayout(contract);
    last_action_.setZero(num_joints());
    mj_forward(model_.get(), data_.get());
  }

  mjModel* model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  int num_joints() const { return static_cast<int>(joint_names_.size()); }
  int obs_dim() const { return obs_dim_; }
  double control_dt() const { return control_dt_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // The observation the last Act computed, (obs_dim).
  const Eigen::VectorXd& observation() const { return observation_; }

  void SetCommand(double vx, double vy, double wz) { command_ = Eigen::Vector3d(vx, vy, wz); }

  // Starts an episode from the given state (nq, nv): the gait clock at 0, last_action zero.
  void ResetTo(const Eigen::VectorXd& qpos, const Eigen::VectorXd& qvel) {
    if (qpos.size() != model_->nq || qvel.size() != model_->nv) {
      throw std::invalid_argument("ResetTo: state of size " + std::to_string(qpos.size()) + ", " +
                                  std::to_string(qvel.size()) + "; the model has nq " +
                                  std::to_string(model_->nq) + ", nv " +
                                  std::to_string(model_->nv));
    }
    mj_resetData(model_.get(), data_.get());
    Eigen::Map<Eigen::VectorXd>(data_->qpos, model_->nq) = qpos;
    Eigen::Map<Eigen::VectorXd>(data_->qvel, model_->nv) = qvel;
    mj_forward(model_.get(), data_.get());
    RestartEpisode();
  }

  // Starts an episode from the contract's reset state (reset.state), at the origin with `yaw`.
  void ResetToContractPose(double yaw) {
    mj_resetData(model_.get(), data_.get());
    double* base = data_->qpos + base_qpos_adr_;
    base[0] = base[1] = 0.0;
    base[2] = spawn_height_;  // the floor is at z = 0
    base[3] = std::cos(0.5 * yaw), base[4] = 0.0, base[5] = 0.0, base[6] = std::sin(0.5 * yaw);
    for (int i = 0; i < num_joints(); ++i) {
      data_->qpos[qpos_adr_[i]] = default_joint_pos_[i];
      data_->qvel[dof_adr_[i]] = 0.0;
    }
    mj_forward(model_.get(), data_.get());
    RestartEpisode();
  }

  // The policy's action (num_joints) for the current mjData: the actor's mean.
  Eigen::VectorXd Act() {
    observation_ = Observe();
    Eigen::VectorXd x = observation_;
    if (normalize_) {
      x = ((x - obs_mean_).array() * obs_inv_std_.array())
              .cwiseMax(-normalizer_clip_)
              .cwiseMin(normalizer_clip_)
              .matrix();
    }
    for (size_t i = 0; i < weights_.size(); ++i) {
      x = weights_[i] * x + biases_[i];
      if (i + 1 < weights_.size()) x = Activate(x);
    }
    return x;
  }

  // One control step: target = default + action_scale * action (unclipped), then `decimation`
  // physics steps of clipped PD torque. The action becomes the next observation's last_action.
  void Step(const Eigen::VectorXd& action, PdUpdate update = PdUpdate::kEveryPhysicsStep) {
    if (action.size() != num_joints()) {
      throw std::invalid_argument("Step: " + std::to_string(action.size()) + " actions, " +
                                  std::to_string(num_joints()) + " joints");
    }
    const Eigen::VectorXd target = default_joint_pos_ + action_scale_ * action;  // (num_joints)
    for (int k = 0; k < decimation_; ++k) {
      if (k == 0 || update == PdUpdate::kEveryPhysicsStep) ApplyPd(target);
      mj_step(model_.get(), data_.get());
    }
    last_action_ = action;
    ++control_steps_;
  }

 private:
  enum class Term {
    kBaseLinVel,
    kBaseAngVel,
    kProjectedGravity,
    kVelocityCommands,
    kGaitPhase,
    kJointPosRel,
    kJointVel,
    kLastAction
  };
  struct ObsTerm {
    Term term;
    int size;
    double scale, clip;
  };
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };

  void ReadActor(const H5::H5File& file, const detail::Contract& errors) {
    if (!file.nameExists("policy") || !file.nameExists("actor")) {
      errors.Fail("no /policy or /actor group");
    }
    const H5::Group policy = file.openGroup("policy");
    activation_ = detail::TextAttribute(policy, "activation", errors);
    if (activation_ != "elu" && activation_ != "relu" && activation_ != "tanh" &&
        activation_ != "identity") {
      errors.Fail("unknown activation '" + activation_ + "'");
    }
    // Layers "<i>.weight" (out, in) and "<i>.bias" (out,) ((out, 1) in format_version 1 files).
    const H5::Group actor = file.openGroup("actor");
    std::map<int, std::string> layers;
    for (hsize_t k = 0; k < actor.getNumObjs(); ++k) {
      const std::string name = actor.getObjnameByIdx(k);
      const size_t dot = name.find(".weight");
      if (dot != std::string::npos && dot + 7 == name.size()) {
        layers[std::stoi(name.substr(0, dot))] = name.substr(0, dot);
      }
    }
    if (layers.empty()) errors.Fail("/actor has no layers");
    for (const auto& [index, prefix] : layers) {
      Eigen::MatrixXd w = detail::ReadMatrix(actor, prefix + ".weight", errors);
      Eigen::MatrixXd b = detail::ReadMatrix(actor, prefix + ".bias", errors);
      if (b.rows() != w.rows() || b.cols() != 1 ||
          (!weights_.empty() && w.cols() != weights_.back().rows())) {
        errors.Fail("/actor/" + prefix + " has inconsistent shapes");
      }
      weights_.push_back(std::move(w));
      biases_.push_back(b.col(0));
    }
    obs_dim_ = static_cast<int>(detail::NumberAttribute(policy, "actor_obs_dim", errors));
    const int action_dim = static_cast<int>(detail::NumberAttribute(policy, "action_dim", errors));
    if (weights_.front().cols() != obs_dim_ || weights_.back().rows() != action_dim) {
      errors.Fail("the actor's layers do not map actor_obs_dim to action_dim");
    }
    normalize_ = detail::NumberAttribute(policy, "actor_obs_normalization", errors) != 0;
    if (normalize_) {
      const H5::Group norm = file.openGroup("normalizer").openGroup("actor_obs");
      obs_mean_ = detail::ReadMatrix(norm, "mean", errors).col(0);
      const Eigen::VectorXd var = detail::ReadMatrix(norm, "var", errors).col(0);
      const double epsilon = detail::NumberAttribute(norm, "epsilon", errors);
      normalizer_clip_ = detail::NumberAttribute(norm, "clip", errors);
      if (obs_mean_.size() != obs_dim_ || var.size() != obs_dim_) {
        errors.Fail("the actor normalizer's size is not actor_obs_dim");
      }
      obs_inv_std_ = (var.array() + epsilon).rsqrt().matrix();
    }
  }

  Eigen::VectorXd Activate(const Eigen::VectorXd& x) const {
    if (activation_ == "elu") {
      return x.unaryExpr([](double v) { return v > 0 ? v : std::expm1(v); });
    }
    if (activation_ == "relu") return x.cwiseMax(0.0);
    if (activation_ == "tanh") return x.array().tanh().matrix();
    return x;
  }

  void ReadControl(const detail::Contract& c) {
    joint_names_ = c.Texts("joint_names");
    const size_t n = joint_names_.size();
    if (static_cast<Eigen::Index>(n) != weights_.back().rows()) {
      c.Fail("joint_names has " + std::to_string(n) + " joints, the actor " +
             std::to_string(weights_.back().rows()) + " actions");
    }
    auto vec = [&](const std::string& key) {
      const std::vector<double> v = c.Numbers(key, n);
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()));
    };
    default_joint_pos_ = vec("default_joint_pos");
    kp_ = vec("kp");
    kd_ = vec("kd");
    torque_limit_ = vec("torque_limit");
    action_scale_ = c.Number("action_scale");
    physics_dt_ = c.Number("physics_dt");
    decimation_ = static_cast<int>(std::lround(c.Number("decimation")));
    if (!(physics_dt_ > 0) || decimation_ < 1) c.Fail("physics_dt or decimation is not positive");
    control_dt_ = physics_dt_ * decimation_;
    gait_period_s_ = c.Number("gait_period_s");
    spawn_height_ = c.Number("reset.spawn_height");
  }

  // The scene: a plane with the contract's contact settings, the contract's solver options, and
  // the robot MJCF included. MuJoCo 2.2.2 loads XML only from a file or a VFS, and resolves an
  // <include> as the main file's directory + the name (an absolute name breaks), so the scene
  // enters as a VFS file named as if it lay next to the robot's MJCF, which then includes it by
  // file name (its meshes, if any, resolve as in the robot's own directory). Nothing is written.
  void BuildScene(const detail::Contract& c, const std::string& repo_root) {
    static const std::map<std::string, std::string> kSolver = {
        {"newton", "Newton"}, {"cg", "CG"}, {"pgs", "PGS"}};
    static const std::map<std::string, std::string> kIntegrator = {
        {"euler", "Euler"}, {"rk4", "RK4"}, {"implicit", "implicit"}};
    auto keyword = [&](const std::map<std::string, std::string>& words, const std::string& key) {
      const std::string value = c.Text(key);
      const auto it = words.find(value);
      if (it == words.end()) c.Fail("contract '" + key + "' is '" + value + "', not known here");
      return it->second;
    };
    const std::string cone = c.Text("scene.cone");
    if (cone != "pyramidal" && cone != "elliptic") c.Fail("unknown scene.cone '" + cone + "'");
    if (c.Text("scene.terrain_geom") != "plane") {
      c.Fail("scene.terrain_geom is not a plane: this controller handles flat-ground policies");
    }
    if (c.Number("scene.analytic_sphere_hfield_contacts") != 0.0) {
      c.Fail("the policy was trained with hmloco's analytic sphere-heightfield contacts; this "
             "controller has MuJoCo's own");
    }
    const std::filesystem::path robot =
        std::filesystem::absolute(std::filesystem::path(repo_root) / c.Text("robot.mjcf"));
    if (!std::filesystem::is_regular_file(robot)) c.Fail("no robot MJCF " + robot.string());

    std::ostringstream xml;
    xml << "<mujoco model=\"independent_controller_scene\">\n"
        << "  <option timestep=\"" << detail::NumberText(physics_dt_) << "\" iterations=\""
        << std::lround(c.Number("scene.iterations")) << "\" solver=\""
        << keyword(kSolver, "scene.solver") << "\" cone=\"" << cone << "\" integrator=\""
        << keyword(kIntegrator, "scene.integrator") << "\" gravity=\""
        << detail::ListText(c.Numbers("scene.gravity", 3)) << "\"/>\n"
        << "  <worldbody>\n"
        << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" condim=\""
        << std::lround(c.Number("scene.terrain_condim")) << "\" friction=\""
        << detail::ListText(c.Numbers("scene.terrain_friction", 3)) << "\" solref=\""
        << detail::ListText(c.Numbers("scene.terrain_solref", mjNREF)) << "\" solimp=\""
        << detail::ListText(c.Numbers("scene.terrain_solimp", mjNIMP)) << "\"/>\n"
        << "  </worldbody>\n"
        << "  <include file=\"" << robot.filename().string() << "\"/>\n"
        << "</mujoco>\n";

    const std::string text = xml.str();
    constexpr char kSceneName[] = "independent_controller_scene.xml";
    auto vfs = std::make_unique<mjVFS>();  // about 2 MB of fixed name arrays: not on the stack
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), kSceneName, static_cast<int>(text.size())) != 0) {
      c.Fail("cannot place the scene in a MuJoCo VFS");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kSceneName)], text.data(), text.size());
    const std::string scene = (robot.parent_path() / kSceneName).string();
    char error[1024] = "";
    mjModel* m = mj_loadXML(scene.c_str(), vfs.get(), error, sizeof(error));
    mj_deleteVFS(vfs.get());
    if (!m) c.Fail("MuJoCo cannot load the scene with " + robot.string() + ": " + error);
    // The remaining options and floor settings, set on the compiled model as they are stored.
    m->opt.tolerance = c.Number("scene.tolerance");
    m->opt.impratio = c.Number("scene.impratio");
    m->opt.noslip_iterations = static_cast<int>(std::lround(c.Number("scene.noslip_iterations")));
    m->opt.mpr_iterations = static_cast<int>(std::lround(c.Number("scene.mpr_iterations")));
    m->opt.disableflags = static_cast<int>(std::lround(c.Number("scene.disableflags")));
    m->opt.enableflags = static_cast<int>(std::lround(c.Number("scene.enableflags")));
    const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
    m->geom_margin[floor] = c.Number("scene.terrain_margin");
    m->geom_gap[floor] = c.Number("scene.terrain_gap");
    m->geom_solmix[floor] = c.Number("scene.terrain_solmix");
    m->geom_priority[floor] = static_cast<int>(std::lround(c.Number("scene.terrain_priority")));
    model_.reset(m);
    data_.reset(mj_makeData(m));
  }

  void ResolveRobot(const detail::Contract& c) {
    const mjModel* m = model_.get();
    const std::string base = c.Text("robot.base_body");
    const int body = mj_name2id(m, mjOBJ_BODY, base.c_str());
    if (body < 0) c.Fail("the MJCF has no base body '" + base + "'");
    const int root = m->body_jntadr[body];
    if (root < 0 || m->jnt_type[root] != mjJNT_FREE) c.Fail("'" + base + "' has no free joint");
    base_qpos_adr_ = m->jnt_qposadr[root];
    base_dof_adr_ = m->jnt_dofadr[root];
    for (int i = 0; i < num_joints(); ++i) {
      const char* name = joint_names_[i].c_str();
      const int joint = mj_name2id(m, mjOBJ_JOINT, name);
      const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, name);
      if (joint < 0 || actuator < 0) {
        c.Fail("the MJCF has no joint and actuator '" + joint_names_[i] + "'");
      }
      qpos_adr_.push_back(m->jnt_qposadr[joint]);
      dof_adr_.push_back(m->jnt_dofadr[joint]);
      actuator_id_.push_back(actuator);
      // The contract's limit is a joint torque; the motor applies gear * ctrl.
      const double gear = m->actuator_gear[6 * actuator];
      inv_gear_.push_back(1.0 / gear);
      // The MJCF states the limit too (ctrlrange): two sources must agree.
      const double mjcf_limit = m->actuator_ctrlrange[2 * actuator + 1] * std::abs(gear);
      if (m->actuator_ctrllimited[actuator] &&
          std::abs(mjcf_limit - torque_limit_[i]) > 1e-9 * std::max(1.0, mjcf_limit)) {
        c.Fail("torque_limit of '" + joint_names_[i] + "' is " +
               detail::NumberText(torque_limit_[i]) + ", the MJCF's ctrlrange says " +
               detail::NumberText(mjcf_limit));
      }
    }
  }

  void ReadObservationLayout(const detail::Contract& c) {
    const std::vector<std::string> names = c.Texts("obs.policy.terms");
    const std::vector<double> scale = c.Numbers("obs.policy.term_scale", names.size());
    const std::vector<double> clip = c.Numbers("obs.policy.term_clip", names.size());
    // Read so a file without the definitions is refused: the code below implements them.
    c.Texts("obs.policy.term_definitions");
    c.Text("obs.policy.term_formula");
    const int n = num_joints();
    static const std::map<std::string, std::pair<Term, int>> kTerms = {
        {"base_lin_vel", {Term::kBaseLinVel, 3}},
        {"base_ang_vel", {Term::kBaseAngVel, 3}},
        {"projected_gravity", {Term::kProjectedGravity, 3}},
        {"velocity_commands", {Term::kVelocityCommands, 3}},
        {"gait_phase", {Term::kGaitPhase, 2}},
        {"joint_pos_rel", {Term::kJointPosRel, -1}},  // -1: one per joint
        {"joint_vel", {Term::kJointVel, -1}},
        {"last_action", {Term::kLastAction, -1}}};
    frame_dim_ = 0;
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == "heightmap" || names[i] == "heightmap_gt") {
        c.Fail("observation term '" + names[i] +
               "': this controller handles flat-ground policies");
      }
      const auto it = kTerms.find(names[i]);
      if (it == kTerms.end()) c.Fail("unknown observation term '" + names[i] + "'");
      const int size = it->second.second < 0 ? n : it->second.second;
      terms_.push_back({it->second.first, size, scale[i], clip[i]});
      frame_dim_ += size;
    }
    history_ = static_cast<int>(std::lround(c.Number("obs.policy.history")));
    const int dim = static_cast<int>(std::lround(c.Number("obs.policy.dim")));
    if (history_ < 1 || frame_dim_ * history_ != dim || dim != obs_dim_) {
      c.Fail("the terms make " + std::to_string(frame_dim_) + " x " + std::to_string(history_) +
             " observations; obs.policy.dim is " + std::to_string(dim) + ", the actor takes " +
             std::to_string(obs_dim_));
    }
    // The first frame's slice sizes are the terms' sizes, in order.
    const std::vector<double> sizes = c.Numbers("obs.policy.slice_sizes");
    for (size_t i = 0; i < terms_.size(); ++i) {
      if (i >= sizes.size() || std::lround(sizes[i]) != terms_[i].size) {
        c.Fail("obs.policy.slice_sizes disagrees with the size of term '" + names[i] + "'");
      }
    }
    frames_.setZero(frame_dim_, history_);
  }

  void RestartEpisode() {
    control_steps_ = 0;
    last_action_.setZero(num_joints());
    history_filled_ = false;
  }

  // The contract's term definitions, value = clip(raw, -clip, clip) * scale (noise off); with
  // history the frames oldest first, all equal to the first one after a reset.
  Eigen::VectorXd Observe() {
    const mjData* d = data_.get();
    const double* q = d->qpos + base_qpos_adr_;
    const double* v = d->qvel + base_dof_adr_;
    const Eigen::Matrix3d world_to_base =
        Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix().transpose();
    // Free joint: qvel[0:3] is the linear velocity in the world frame, qvel[3:6] the angular
    // velocity already in the base frame.
    const Eigen::Vector3d lin_vel_b = world_to_base * Eigen::Vector3d(v[0], v[1], v[2]);
    const Eigen::Vector3d gravity_b = world_to_base * Eigen::Vector3d(0, 0, -1);
    Eigen::VectorXd frame(frame_dim_);
    int offset = 0;
    for (const ObsTerm& t : terms_) {
      Eigen::VectorXd raw(t.size);
      switch (t.term) {
        case Term::kBaseLinVel:
          raw << lin_vel_b.x(), lin_vel_b.y(), lin_vel_b.z();
          break;
        case Term::kBaseAngVel:
          raw << v[3], v[4], v[5];
          break;
        case Term::kProjectedGravity:
          raw << gravity_b.x(), gravity_b.y(), gravity_b.z();
          break;
        case Term::kVelocityCommands:
          raw << command_.x(), command_.y(), command_.z();
          break;
        case Term::kGaitPhase: {
          const double phase =
              std::fmod(control_steps_ * control_dt_ / gait_period_s_, 1.0);
          raw << std::sin(2.0 * M_PI * phase), std::cos(2.0 * M_PI * phase);
          break;
        }
        case Term::kJointPosRel:
          for (int i = 0; i < t.size; ++i) raw[i] = d->qpos[qpos_adr_[i]] - default_joint_pos_[i];
          break;
        case Term::kJointVel:
          for (int i = 0; i < t.size; ++i) raw[i] = d->qvel[dof_adr_[i]];
          break;
        case Term::kLastAction:
          raw = last_action_;
          break;
      }
      frame.segment(offset, t.size) = raw.cwiseMax(-t.clip).cwiseMin(t.clip) * t.scale;
      offset += t.size;
    }
    if (!history_filled_) {
      frames_.colwise() = frame;
      history_filled_ = true;
    } else {
      for (int h = 0; h + 1 < history_; ++h) frames_.col(h) = frames_.col(h + 1);
      frames_.col(history_ - 1) = frame;
    }
    return Eigen::Map<const Eigen::VectorXd>(frames_.data(), frames_.size());
  }

  void ApplyPd(const Eigen::VectorXd& target) {
    for (int i = 0; i < num_joints(); ++i) {
      const double q = data_->qpos[qpos_adr_[i]], qd = data_->qvel[dof_adr_[i]];
      const double torque = std::clamp(kp_[i] * (target[i] - q) - kd_[i] * qd,
                                       -torque_limit_[i], torque_limit_[i]);
      data_->ctrl[actuator_id_[i]] = torque * inv_gear_[i];
    }
  }

  // The actor: x -> W_i x + b_i with the activation between layers.
  std::vector<Eigen::MatrixXd> weights_;  // (out, in) per layer
  std::vector<Eigen::VectorXd> biases_;   // (out) per layer
  std::string activation_;
  bool normalize_ = false;
  Eigen::VectorXd obs_mean_, obs_inv_std_;  // (obs_dim) when normalize_
  double normalizer_clip_ = 0;
  int obs_dim_ = 0;

  // Control.
  std::vector<std::string> joint_names_;
  Eigen::VectorXd default_joint_pos_, kp_, kd_, torque_limit_;  // (num_joints)
  double action_scale_ = 0, physics_dt_ = 0, control_dt_ = 0, gait_period_s_ = 0;
  double spawn_height_ = 0;
  int decimation_ = 1;

  // The model and the robot's addresses in it.
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  int base_qpos_adr_ = 0, base_dof_adr_ = 0;
  std::vector<int> qpos_adr_, dof_adr_, actuator_id_;  // (num_joints)
  std::vector<double> inv_gear_;                       // (num_joints) ctrl = torque / gear

  // Observation.
  std::vector<ObsTerm> terms_;
  int frame_dim_ = 0, history_ = 1;
  Eigen::MatrixXd frames_;  // (frame_dim, history), oldest first
  bool history_filled_ = false;
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();  // (vx, vy, wz)
  Eigen::VectorXd last_action_;                        // (num_joints)
  Eigen::VectorXd observation_;                        // (obs_dim)
  long control_steps_ = 0;                             // since the reset
};

}  // namespace independent_controller
