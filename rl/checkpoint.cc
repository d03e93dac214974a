#include "rl/checkpoint.h"

#include <H5Cpp.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "policy/nn/hdf5_error.h"
#include "policy/nn/hdf5_file_image.h"
#include "policy/nn/hdf5_io.h"
#include "policy/nn/optimizer_io.h"

namespace hmloco::rl {
namespace {

constexpr const char* kFormatName = "hmloco-checkpoint";

[[noreturn]] void Fail(const std::string& path, const std::string& message) {
  throw std::runtime_error(path + ": " + message);
}

void CheckContractName(const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") {
    throw std::invalid_argument("checkpoint contract: invalid name '" + name +
                                "' (non-empty, no '/')");
  }
}

// ----- small H5 helpers not in policy/nn/hdf5_io.h -----

void WriteIntVector(H5::Group& group, const std::string& name, const std::vector<int>& v) {
  if (group.nameExists(name)) group.unlink(name);
  const hsize_t dims[1] = {v.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = group.createDataSet(name, H5::PredType::STD_I32LE, space);
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_INT);
}

std::vector<int> ReadIntVector(const H5::Group& group, const std::string& name,
                               const std::string& path) {
  if (!group.nameExists(name)) Fail(path, "missing dataset " + group.getObjName() + "/" + name);
  H5::DataSet ds = group.openDataSet(name);
  H5::DataSpace space = ds.getSpace();
  if (space.getSimpleExtentNdims() != 1)
    Fail(path, group.getObjName() + "/" + name + " is not 1-D");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  std::vector<int> v(n);
  if (n > 0) ds.read(v.data(), H5::PredType::NATIVE_INT);
  return v;
}

void WriteStringList(H5::Group& group, const std::string& name,
                     const std::vector<std::string>& values) {
  if (group.nameExists(name)) group.unlink(name);
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  const hsize_t dims[1] = {values.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = group.createDataSet(name, type, space);
  std::vector<const char*> ptrs;
  ptrs.reserve(values.size());
  for (const std::string& s : values) ptrs.push_back(s.c_str());
  if (!ptrs.empty()) ds.write(ptrs.data(), type);
}

std::vector<std::string> ReadStringList(const H5::DataSet& ds) {
  H5::DataSpace space = ds.getSpace();
  hsize_t n = 0;
  if (space.getSimpleExtentNdims() == 1) space.getSimpleExtentDims(&n);
  std::vector<std::string> out;
  if (n == 0) return out;
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  std::vector<char*> ptrs(n, nullptr);
  ds.read(ptrs.data(), type);
  out.reserve(n);
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  H5::DataSet::vlenReclaim(ptrs.data(), type, space);
  return out;
}

H5::Group OpenGroup(const H5::Group& parent, const std::string& name, const std::string& path) {
  if (!parent.nameExists(name)) {
    Fail(path,
         "missing group " + parent.getObjName() + (parent.getObjName() == "/" ? "" : "/") + name);
  }
  return parent.openGroup(name);
}

// ----- sections -----

void WritePolicy(H5::Group& root, ActorCritic& ac) {
  H5::Group g = nn::OpenOrCreateGroup(root, "policy");
  const ActorCriticConfig& c = ac.config();
  nn::WriteIntAttribute(g, "actor_obs_dim", ac.actor_obs_dim());
  nn::WriteIntAttribute(g, "critic_obs_dim", ac.critic_obs_dim());
  nn::WriteIntAttribute(g, "action_dim", ac.action_dim());
  nn::WriteStringAttribute(g, "activation", c.activation);
  nn::WriteDoubleAttribute(g, "init_noise_std", c.init_noise_std);
  nn::WriteIntAttribute(g, "orthogonal_init", c.orthogonal_init);
  nn::WriteIntAttribute(g, "actor_obs_normalization", c.actor_obs_normalization);
  nn::WriteIntAttribute(g, "critic_obs_normalization", c.critic_obs_normalization);
  WriteIntVector(g, "actor_hidden_dims", c.actor_hidden_dims);
  WriteIntVector(g, "critic_hidden_dims", c.critic_hidden_dims);
  nn::WriteMatrix(g, "log_std", ac.log_std());

  H5::Group actor = nn::OpenOrCreateGroup(root, "actor");
  nn::SaveParameters(actor, ac.actor());
  H5::Group critic = nn::OpenOrCreateGroup(root, "critic");
  nn::SaveParameters(critic, ac.critic());
}

void WriteNormalizer(H5::Group& parent, const std::string& name, const ObservationNormalizer& n) {
  H5::Group g = nn::OpenOrCreateGroup(parent, name);
  nn::WriteVector(g, "mean", n.mean());
  nn::WriteVector(g, "var", n.var());
  nn::WriteDoubleAttribute(g, "count", n.count());
  nn::WriteDoubleAttribute(g, "epsilon", n.epsilon());
  nn::WriteDoubleAttribute(g, "clip", n.clip());
}

void ReadNormalizer(const H5::Group& parent, const std::string& name, const std::string& path,
                    ObservationNormalizer* n) {
  H5::Group g = OpenGroup(parent, name, path);
  const Eigen::VectorXd mean = nn::ReadVector<double>(g, "mean", path);
  const Eigen::VectorXd var = nn::ReadVector<double>(g, "var", path);
  if (mean.size() != n->dim() || var.size() != n->dim()) {
    Fail(path, "normalizer/" + name + " has dim " + std::to_string(mean.size()) + ", expected " +
                   std::to_string(n->dim()));
  }
  // The settings the statistics were used with: a file from another tool (or a future build)
  // with another epsilon or clip would normalize differently, so it is refused, not re-read.
  for (const auto& [field, ours] : {std::pair<std::string, double>{"epsilon", n->epsilon()},
                                    std::pair<std::string, double>{"clip", n->clip()}}) {
    if (!nn::HasAttribute(g, field)) continue;  // files before the attribute
    const double theirs = nn::ReadDoubleAttribute(g, field, path);
    if (theirs != ours) {
      Fail(path, "normalizer/" + name + " " + field + " is " + std::to_string(theirs) +
                     " in the file; this build normalizes with " + std::to_string(ours));
    }
  }
  n->SetState(mean, var, nn::ReadDoubleAttribute(g, "count", path));
}

void WriteContract(H5::Group& root, const CheckpointContract& contract) {
  H5::Group g = nn::OpenOrCreateGroup(root, "contract");
  for (const auto& [name, value] : contract.values()) {
    if (const auto* s = std::get_if<std::string>(&value)) {
      nn::WriteStringAttribute(g, name, *s);
    } else if (const auto* d = std::get_if<double>(&value)) {
      nn::WriteDoubleAttribute(g, name, *d);
    } else if (const auto* v = std::get_if<std::vector<double>>(&value)) {
      nn::WriteVector(g, name, Eigen::Map<const Eigen::VectorXd>(v->data(), v->size()).eval());
    } else {
      WriteStringList(g, name, std::get<std::vector<std::string>>(value));
    }
  }
}

CheckpointContract ReadContract(const H5::Group& root, const std::string& path) {
  CheckpointContract contract;
  if (!root.nameExists("contract")) return contract;
  H5::Group g = root.openGroup("contract");
  for (int i = 0; i < g.getNumAttrs(); ++i) {
    H5::Attribute attr = g.openAttribute(static_cast<unsigned>(i));
    const std::string name = attr.getName();
    if (attr.getTypeClass() == H5T_STRING) {
      contract.SetString(name, nn::ReadStringAttribute(g, name, path));
    } else {
      contract.SetDouble(name, nn::ReadDoubleAttribute(g, name, path));
    }
  }
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
    const std::string name = g.getObjnameByIdx(i);
    if (g.childObjType(name) != H5O_TYPE_DATASET) continue;
    H5::DataSet ds = g.openDataSet(name);
    if (ds.getTypeClass() == H5T_STRING) {
      contract.SetStrings(name, ReadStringList(ds));
    } else {
      const Eigen::VectorXd v = nn::ReadVector<double>(g, name, path);
      contract.SetVector(name, std::vector<double>(v.data(), v.data() + v.size()));
    }
  }
  return contract;
}

H5::H5File OpenForRead(const std::string& path) {
  nn::CaptureHdf5Errors();
  if (access(path.c_str(), R_OK) != 0) Fail(path, "cannot read the checkpoint file");
  H5::H5File file;
  try {
    file.openFile(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    Fail(path, "not an HDF5 file (" + nn::Hdf5FailureText(e) + ")");
  }
  if (!nn::HasAttribute(file, "format") ||
      nn::ReadStringAttribute(file, "format", path) != kFormatName) {
    Fail(path, std::string("not an hmloco checkpoint (no format = '") + kFormatName + "')");
  }
  const int64_t version = nn::ReadIntAttribute(file, "format_version", path);
  if (version > kCheckpointFormatVersion) {
    Fail(path, "checkpoint format_version " + std::to_string(version) +
                   " is newer than this build's " + std::to_string(kCheckpointFormatVersion));
  }
  return file;
}

PolicySpec ReadPolicySpecFrom(const H5::H5File& file, const std::string& path) {
  H5::Group g = OpenGroup(file, "policy", path);
  PolicySpec spec;
  spec.actor_obs_dim = static_cast<int>(nn::ReadIntAttribute(g, "actor_obs_dim", path));
  spec.critic_obs_dim = static_cast<int>(nn::ReadIntAttribute(g, "critic_obs_dim", path));
  spec.action_dim = static_cast<int>(nn::ReadIntAttribute(g, "action_dim", path));
  spec.config.activation = nn::ReadStringAttribute(g, "activation", path);
  spec.config.init_noise_std = nn::ReadDoubleAttribute(g, "init_noise_std", path);
  spec.config.orthogonal_init = nn::ReadIntAttribute(g, "orthogonal_init", path) != 0;
  spec.config.actor_obs_normalization =
      nn::ReadIntAttribute(g, "actor_obs_normalization", path) != 0;
  spec.config.critic_obs_normalization =
      nn::ReadIntAttribute(g, "critic_obs_normalization", path) != 0;
  spec.config.actor_hidden_dims = ReadIntVector(g, "actor_hidden_dims", path);
  spec.config.critic_hidden_dims = ReadIntVector(g, "critic_hidden_dims", path);
  // A corrupted size would otherwise surface as an allocation failure or as a config error
  // that does not name this file.
  constexpr int kMaxDim = 1 << 20, kMaxWidth = 1 << 14;
  const std::pair<const char*, int> dims[] = {{"actor_obs_dim", spec.actor_obs_dim},
                                              {"critic_obs_dim", spec.critic_obs_dim},
                                              {"action_dim", spec.action_dim}};
  for (const auto& [name, dim] : dims) {
    if (dim < 1 || dim > kMaxDim) {
      Fail(path, std::string("policy/") + name + " is " + std::to_string(dim) + ", expected 1.." +
                     std::to_string(kMaxDim));
    }
  }
  const std::pair<const char*, const std::vector<int>*> hidden[] = {
      {"actor_hidden_dims", &spec.config.actor_hidden_dims},
      {"critic_hidden_dims", &spec.config.critic_hidden_dims}};
  for (const auto& [name, widths] : hidden) {
    for (int width : *widths) {
      if (width < 1 || width > kMaxWidth) {
        Fail(path, std::string("policy/") + name + " holds " + std::to_string(width) +
                       ", expected widths 1.." + std::to_string(kMaxWidth));
      }
    }
  }
  try {
    spec.config.Validate();
  } catch (const std::exception& e) {  // ConfigError("policy.<field>", ...)
    Fail(path, std::string("policy/ attributes: ") + e.what());
  }
  return spec;
}

CheckpointInfo ReadInfoFrom(const H5::H5File& file, const std::string& path) {
  CheckpointInfo info;
  info.iteration = static_cast<int>(nn::ReadIntAttribute(file, "iteration", path));
  info.total_env_steps = nn::ReadIntAttribute(file, "total_env_steps", path);
  info.rng_state = nn::ReadStringAttribute(file, "rng_state", path);
  info.config_text = nn::ReadStringAttribute(file, "config", path);
  info.code_version = nn::ReadStringAttribute(file, "code_version", path);
  info.contract = ReadContract(file, path);
  if (file.nameExists("env") && file.openGroup("env").nameExists("curriculum_levels")) {
    const Eigen::VectorXd levels =
        nn::ReadVector<double>(file.openGroup("env"), "curriculum_levels", path);
    for (Eigen::Index i = 0; i < levels.size(); ++i) {
      info.curriculum_levels.push_back(static_cast<int>(std::lround(levels[i])));
    }
  }
  return info;
}

std::string DimsText(const std::vector<int>& dims) {
  std::string s = "[";
  for (size_t i = 0; i < dims.size(); ++i) s += (i ? ", " : "") + std::to_string(dims[i]);
  return s + "]";
}

// A mismatch between the file's architecture and the actor-critic it is loaded into.
void CheckSpecMatches(const PolicySpec& spec, const ActorCritic& ac, const std::string& path) {
  auto check_int = [&](const char* field, int file_value, int want) {
    if (file_value != want) {
      Fail(path, std::string("policy.") + field + " is " + std::to_string(file_value) +
                     " in the checkpoint, expected " + std::to_string(want));
    }
  };
  check_int("actor_obs_dim", spec.actor_obs_dim, ac.actor_obs_dim());
  check_int("critic_obs_dim", spec.critic_obs_dim, ac.critic_obs_dim());
  check_int("action_dim", spec.action_dim, ac.action_dim());
  const ActorCriticConfig& c = ac.config();
  if (spec.config.actor_hidden_dims != c.actor_hidden_dims) {
    Fail(path, "policy.actor_hidden_dims is " + DimsText(spec.config.actor_hidden_dims) +
                   " in the checkpoint, expected " + DimsText(c.actor_hidden_dims));
  }
  if (spec.config.critic_hidden_dims != c.critic_hidden_dims) {
    Fail(path, "policy.critic_hidden_dims is " + DimsText(spec.config.critic_hidden_dims) +
                   " in the checkpoint, expected " + DimsText(c.critic_hidden_dims));
  }
  if (spec.config.activation != c.activation) {
    Fail(path, "policy.activation is '" + spec.config.activation +
                   "' in the checkpoint, expected '" + c.activation + "'");
  }
  check_int("actor_obs_normalization", spec.config.actor_obs_normalization,
            c.actor_obs_normalization);
  check_int("critic_obs_normalization", spec.config.critic_obs_normalization,
            c.critic_obs_normalization);
}

void LoadInto(const H5::H5File& file, const std::string& path, ActorCritic* ac, Ppo* ppo) {
  CheckSpecMatches(ReadPolicySpecFrom(file, path), *ac, path);
  H5::Group policy = OpenGroup(file, "policy", path);
  nn::ReadMatrixInto(policy, "log_std", path, &ac->log_std());
  nn::LoadParameters(OpenGroup(file, "actor", path), ac->actor(), path);
  nn::LoadParameters(OpenGroup(file, "critic", path), ac->critic(), path);
  if (ac->actor_normalizer() || ac->critic_normalizer()) {
    H5::Group norm = OpenGroup(file, "normalizer", path);
    if (ac->actor_normalizer()) ReadNormalizer(norm, "actor_obs", path, ac->actor_normalizer());
    if (ac->critic_normalizer()) ReadNormalizer(norm, "critic_obs", path, ac->critic_normalizer());
  }
  if (ppo) nn::LoadOptimizerState(OpenGroup(file, "optimizer", path), ppo->optimizer(), path);
}

}  // namespace

// ----- CheckpointContract -----

void CheckpointContract::SetString(const std::string& name, const std::string& value) {
  CheckContractName(name);
  values_[name] = value;
}
void CheckpointContract::SetDouble(const std::string& name, double value) {
  CheckContractName(name);
  values_[name] = value;
}
void CheckpointContract::SetVector(const std::string& name, const std::vector<double>& value) {
  CheckContractName(name);
  values_[name] = value;
}
void CheckpointContract::SetStrings(const std::string& name,
                                    const std::vector<std::string>& value) {
  CheckContractName(name);
  values_[name] = value;
}

namespace {
template <typename T>
const T& GetContractValue(const std::map<std::string, CheckpointContract::Value>& values,
                          const std::string& name, const char* kind) {
  auto it = values.find(name);
  if (it == values.end()) throw std::runtime_error("checkpoint contract: no entry '" + name + "'");
  const T* v = std::get_if<T>(&it->second);
  if (!v) throw std::runtime_error("checkpoint contract: '" + name + "' is not " + kind);
  return *v;
}
}  // namespace

const std::string& CheckpointContract::GetString(const std::string& name) const {
  return GetContractValue<std::string>(values_, name, "a string");
}
double CheckpointContract::GetDouble(const std::string& name) const {
  return GetContractValue<double>(values_, name, "a number");
}
const std::vector<double>& CheckpointContract::GetVector(const std::string& name) const {
  return GetContractValue<std::vector<double>>(values_, name, "a number list");
}
const std::vector<std::string>& CheckpointContract::GetStrings(const std::string& name) const {
  return GetContractValue<std::vector<std::string>>(values_, name, "a string list");
}

// ----- save / load -----

void SaveCheckpoint(const std::string& path, ActorCritic& actor_critic, Ppo* ppo,
                    const CheckpointInfo& info) {
  nn::WriteHdf5FileAtomically(path, "checkpoint", [&](H5::H5File& file) {
    nn::WriteStringAttribute(file, "format", kFormatName);
    nn::WriteIntAttribute(file, "format_version", kCheckpointFormatVersion);
    nn::WriteIntAttribute(file, "iteration", info.iteration);
    nn::WriteIntAttribute(file, "total_env_steps", info.total_env_steps);
    nn::WriteStringAttribute(file, "rng_state", info.rng_state);
    nn::WriteStringAttribute(file, "config", info.config_text);
    nn::WriteStringAttribute(file, "code_version", info.code_version);
    WritePolicy(file, actor_critic);
    if (!info.curriculum_levels.empty()) {
      H5::Group env = nn::OpenOrCreateGroup(file, "env");
      Eigen::VectorXd levels(info.curriculum_levels.size());
      for (size_t i = 0; i < info.curriculum_levels.size(); ++i) {
        levels[i] = info.curriculum_levels[i];
      }
      nn::WriteVector(env, "curriculum_levels", levels);
    }
    if (ppo) {
      H5::Group opt = nn::OpenOrCreateGroup(file, "optimizer");
      nn::SaveOptimizerState(opt, ppo->optimizer());
    }
    if (actor_critic.actor_normalizer() || actor_critic.critic_normalizer()) {
      H5::Group norm = nn::OpenOrCreateGroup(file, "normalizer");
      if (actor_critic.actor_normalizer()) {
        WriteNormalizer(norm, "actor_obs", *actor_critic.actor_normalizer());
      }
      if (actor_critic.critic_normalizer()) {
        WriteNormalizer(norm, "critic_obs", *actor_critic.critic_normalizer());
      }
    }
    WriteContract(file, info.contract);
  });
}

PolicySpec ReadPolicySpec(const std::string& path) {
  try {
    H5::H5File file = OpenForRead(path);
    return ReadPolicySpecFrom(file, path);
  } catch (const H5::Exception& e) {
    Fail(path, "cannot read checkpoint (" + nn::Hdf5FailureText(e) + ")");
  }
}

CheckpointInfo ReadCheckpointInfo(const std::string& path) {
  try {
    H5::H5File file = OpenForRead(path);
    return ReadInfoFrom(file, path);
  } catch (const H5::Exception& e) {
    Fail(path, "cannot read checkpoint (" + nn::Hdf5FailureText(e) + ")");
  }
}

CheckpointInfo LoadCheckpoint(const std::string& path, ActorCritic* actor_critic, Ppo* ppo) {
  try {
    H5::H5File file = OpenForRead(path);
    LoadInto(file, path, actor_critic, ppo);
    return ReadInfoFrom(file, path);
  } catch (const H5::Exception& e) {
    Fail(path, "cannot read checkpoint (" + nn::Hdf5FailureText(e) + ")");
  }
}

std::unique_ptr<ActorCritic> LoadPolicy(const std::string& path, CheckpointInfo* info) {
  const PolicySpec spec = ReadPolicySpec(path);
  auto ac = std::make_unique<ActorCritic>(spec.actor_obs_dim, spec.critic_obs_dim, spec.action_dim,
                                          spec.config, /*seed=*/0);
  CheckpointInfo loaded = LoadCheckpoint(path, ac.get(), nullptr);
  if (info) *info = std::move(loaded);
  return ac;
}

void SaveRunnerCheckpoint(const std::string& path, OnPolicyRunner& runner,
                          const std::string& config_text, const std::string& code_version,
                          const CheckpointContract& contract) {
  CheckpointInfo info;
  info.iteration = runner.iteration();
  info.total_env_steps = runner.total_env_steps();
  std::ostringstream rng;
  rng << runner.rng();
  info.rng_state = rng.str();
  info.config_text = config_text;
  info.code_version = code_version;
  info.contract = contract;
  info.curriculum_levels = runner.JobCurriculumLevels();  // collective
  if (!runner.communicator().is_root()) return;
  SaveCheckpoint(path, runner.actor_critic(), &runner.ppo(), info);
}

CheckpointInfo LoadRunnerCheckpoint(const std::string& path, OnPolicyRunner* runner) {
  CheckpointInfo info = LoadCheckpoint(path, &runner->actor_critic(), &runner->ppo());
  runner->set_iteration(info.iteration);
  runner->set_total_env_steps(info.total_env_steps);
  if (!info.rng_state.empty()) {
    std::istringstream rng(info.rng_state);
    rng >> runner->rng();
    if (rng.fail()) Fail(path, "rng_state is not a std::mt19937_64 state");
  }
  try {
    runner->SetJobCurriculumLevels(info.curriculum_levels);
  } catch (const std::runtime_error& e) {
    Fail(path, std::string("env/curriculum_levels: ") + e.what());
  }
  return info;
}

}  // namespace hmloco::rl
