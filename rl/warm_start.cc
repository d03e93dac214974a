#include "rl/warm_start.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

namespace hmloco::rl {
namespace {

struct Slice {
  std::string name;
  int offset = 0;
  int size = 0;
};

std::string Shape(const nn::Matrix& m) {
  return "(" + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + ")";
}

// The group's slices as the contract records them; `who` names the contract's owner in errors.
std::vector<Slice> ReadSlices(const CheckpointContract& contract, const std::string& group,
                              const std::string& who) {
  const std::string prefix = "obs." + group + ".";
  for (const char* field : {"slice_names", "slice_offsets", "slice_sizes"}) {
    if (!contract.Has(prefix + field)) {
      throw std::runtime_error(who + ": the policy contract has no " + prefix + field +
                               " (the observation layout is needed to map the first layer)");
    }
  }
  const auto& names = contract.GetStrings(prefix + "slice_names");
  const auto& offsets = contract.GetVector(prefix + "slice_offsets");
  const auto& sizes = contract.GetVector(prefix + "slice_sizes");
  if (offsets.size() != names.size() || sizes.size() != names.size()) {
    throw std::runtime_error(who + ": " + prefix + "slice_names, slice_offsets and slice_sizes "
                             "have different lengths");
  }
  std::vector<Slice> slices;
  for (size_t i = 0; i < names.size(); ++i) {
    slices.push_back({names[i], static_cast<int>(offsets[i]), static_cast<int>(sizes[i])});
  }
  return slices;
}

// The group's per-term scales ("obs.<group>.terms" / "term_scale"), empty when not recorded.
std::map<std::string, double> ReadTermScales(const CheckpointContract& contract,
                                             const std::string& group) {
  const std::string prefix = "obs." + group + ".";
  std::map<std::string, double> scales;
  if (!contract.Has(prefix + "terms") || !contract.Has(prefix + "term_scale")) return scales;
  const auto& terms = contract.GetStrings(prefix + "terms");
  const auto& scale = contract.GetVector(prefix + "term_scale");
  for (size_t i = 0; i < terms.size() && i < scale.size(); ++i) scales[terms[i]] = scale[i];
  return scales;
}

// How a target column is initialised: from source column `from` (-1: zero) times `factor`.
struct ColumnMap {
  std::vector<int> from;
  std::vector<double> factor;
};

// A stacked group names its frames "term@t-k", k control steps back (ObservationGroup): the
// newest frame of a stacked policy and the only frame of an unstacked one are the same input, so
// "term@t-0" and "term" match, and a policy gains (or loses) a history with its older frames'
// columns at zero.
std::string NewestFrameAsTerm(const std::string& slice) {
  const size_t at = slice.rfind("@t-0");
  return at != std::string::npos && at + 4 == slice.size() ? std::string(slice, 0, at) : slice;
}
// The term a slice belongs to ("joint_vel@t-2" -> "joint_vel"): scales and resets are per term.
std::string TermOfSlice(const std::string& slice) {
  const size_t at = slice.find("@t-");
  return at == std::string::npos ? slice : std::string(slice, 0, at);
}

// For every target column, the source column it takes its weights from. A term whose scale
// differs (value = clip(raw + noise) * scale, so the input is raw * scale) gets its weights
// times source_scale / target_scale: the product weight * input, hence the policy, is unchanged.
ColumnMap MapColumns(const std::vector<Slice>& source, const std::vector<Slice>& target,
                     const std::map<std::string, double>& source_scales,
                     const std::map<std::string, double>& target_scales, int target_dim,
                     const std::vector<std::string>& reset_terms, WarmStartGroupReport* report) {
  ColumnMap map{std::vector<int>(target_dim, -1), std::vector<double>(target_dim, 1.0)};
  for (const Slice& t : target) {
    const Slice* match = nullptr;
    const std::string term = TermOfSlice(t.name);
    const bool reset = std::find(reset_terms.begin(), reset_terms.end(), term) != reset_terms.end();
    for (const Slice& s : source) {
      if (reset) break;
      if (NewestFrameAsTerm(s.name) == NewestFrameAsTerm(t.name) && s.size == t.size) match = &s;
    }
    if (!match) {
      report->zeroed.push_back(t.name);
      continue;
    }
    report->copied.push_back(t.name);
    double factor = 1.0;
    const auto s_scale = source_scales.find(term), t_scale = target_scales.find(term);
    if (s_scale != source_scales.end() && t_scale != target_scales.end() &&
        s_scale->second != t_scale->second && t_scale->second != 0.0) {
      factor = s_scale->second / t_scale->second;
      report->rescaled.push_back({t.name, factor});
    }
    for (int k = 0; k < t.size; ++k) {
      map.from[t.offset + k] = match->offset + k;
      map.factor[t.offset + k] = factor;
    }
  }
  return map;
}

// The factor on target column j's weights. Without a normalizer it is the scale ratio. With one,
// the mapped statistics (mean / r, var / r^2 for inputs r = 1 / factor times the old) absorb the
// scale except for its epsilon: (x - m) / sqrt(v + eps) becomes r (x - m) / sqrt(r^2 v + eps), so
// the weights take sqrt(r^2 v + eps) / (r sqrt(v + eps)) (1 when r = 1), exact up to its clip.
double WeightFactor(const ColumnMap& map, int j, const ObservationNormalizer* source_normalizer) {
  if (!source_normalizer) return map.factor[j];
  if (map.factor[j] == 1.0) return 1.0;
  const double r = 1.0 / map.factor[j];
  const double v = source_normalizer->var()[map.from[j]];
  const double eps = source_normalizer->epsilon();
  return std::sqrt(r * r * v + eps) / (r * std::sqrt(v + eps));
}

void CheckLayout(const std::vector<Slice>& slices, int dim, const std::string& group,
                 const std::string& who) {
  int end = 0;
  for (const Slice& s : slices) {
    if (s.offset < 0 || s.size < 0 || s.offset + s.size > dim) {
      throw std::runtime_error(who + ": obs." + group + " slice '" + s.name +
                               "' lies outside the " + std::to_string(dim) + " network inputs");
    }
    end = std::max(end, s.offset + s.size);
  }
  if (end != dim) {
    throw std::runtime_error(who + ": obs." + group + " slices cover " + std::to_string(end) +
                             " of the " + std::to_string(dim) + " network inputs");
  }
}

void MapNormalizer(const ObservationNormalizer* source, ObservationNormalizer* target,
                   const ColumnMap& map, const std::string& group,
                   const std::string& path, const std::string& target_description) {
  if (!source && !target) return;
  if (!source || !target) {
    const std::string key = group == "policy" ? "actor" : "critic";
    throw std::runtime_error(path + ": policy." + key + "_obs_normalization is " +
                             (source ? "on" : "off") + " in the file but " +
                             (target ? "on" : "off") + " in " + target_description);
  }
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(target->dim());
  Eigen::VectorXd var = Eigen::VectorXd::Ones(target->dim());
  for (int j = 0; j < target->dim(); ++j) {
    if (map.from[j] < 0) continue;
    // The input is scaled by 1 / factor: its mean too, its variance by the square.
    const double input_scale = 1.0 / map.factor[j];
    mean[j] = source->mean()[map.from[j]] * input_scale;
    var[j] = source->var()[map.from[j]] * input_scale * input_scale;
  }
  target->SetState(mean, var, source->count());
}

}  // namespace

std::string WarmStartReport::Summary() const {
  std::string text;
  for (const WarmStartGroupReport& g : groups) {
    auto join = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
      return s.empty() ? std::string("none") : s;
    };
    text += (text.empty() ? "" : "\n") + g.group + ": copied " + join(g.copied) +
            "; zero-initialised " + join(g.zeroed);
    for (const auto& [name, factor] : g.rescaled) {
      text += "; " + name + " weights x" + std::to_string(factor) + " (its scale changed)";
    }
  }
  if (!widened.empty()) {
    text += "\nwidened (new units: random in, zero out): ";
    for (size_t i = 0; i < widened.size(); ++i) text += (i ? ", " : "") + widened[i];
  }
  return text;
}

WarmStartReport InitFromPolicy(const std::string& path, const CheckpointContract& target_contract,
                               const std::string& target_description, ActorCritic* target,
                               const WarmStartOptions& options) {
  const std::vector<std::string>& reset_terms = options.reset_terms;
  CheckpointInfo info;
  std::unique_ptr<ActorCritic> source = LoadPolicy(path, &info);
  const CheckpointContract& source_contract = info.contract;
  const std::string both = path + " vs " + target_description;

  if (source->action_dim() != target->action_dim()) {
    throw std::runtime_error(both + ": policy.action_dim is " +
                             std::to_string(source->action_dim()) + " in the file, " +
                             std::to_string(target->action_dim()) + " in the new policy");
  }
  if (source_contract.Has("joint_names") && target_contract.Has("joint_names") &&
      source_contract.GetStrings("joint_names") != target_contract.GetStrings("joint_names")) {
    const auto& a = source_contract.GetStrings("joint_names");
    const auto& b = target_contract.GetStrings("joint_names");
    size_t i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
    throw std::runtime_error(both + ": contract joint_names differ at action " +
                             std::to_string(i) + " ('" + (i < a.size() ? a[i] : "") + "' vs '" +
                             (i < b.size() ? b[i] : "") + "')");
  }
  if (source->config().activation != target->config().activation) {
    throw std::runtime_error(both + ": policy.activation is '" + source->config().activation +
                             "' in the file, '" + target->config().activation + "' in the new one");
  }

  WarmStartReport report;
  report.source = path;
  std::map<std::string, ColumnMap> first_layer_columns;  // param name -> column map
  std::vector<std::string> known_terms;  // both groups of both policies, for the reset check
  for (const auto& [group, param, dim_source, dim_target] :
       {std::tuple{std::string("policy"), std::string("actor.0.weight"), source->actor_obs_dim(),
                   target->actor_obs_dim()},
        std::tuple{std::string("critic"), std::string("critic.0.weight"),
                   source->critic_obs_dim(), target->critic_obs_dim()}}) {
    const std::vector<Slice> from_slices = ReadSlices(source_contract, group, path);
    const std::vector<Slice> to_slices = ReadSlices(target_contract, group, target_description);
    CheckLayout(from_slices, dim_source, group, path);
    CheckLayout(to_slices, dim_target, group, target_description);
    WarmStartGroupReport g{group, {}, {}, {}};
    first_layer_columns[param] =
        MapColumns(from_slices, to_slices, ReadTermScales(source_contract, group),
                   ReadTermScales(target_contract, group), dim_target, reset_terms, &g);
    report.groups.push_back(std::move(g));
    for (const Slice& s : to_slices) known_terms.push_back(s.name);
    for (const Slice& s : from_slices) known_terms.push_back(s.name);
  }
  // A reset term neither policy has is a typo (one only the file has is dropped anyway).
  for (const std::string& term : reset_terms) {
    if (std::find(known_terms.begin(), known_terms.end(), term) == known_terms.end()) {
      throw std::runtime_error(both + ": --init-zero " + term +
                               ": no observation term of that name in either policy");
    }
  }

  const char* sizes_hint = options.widen_hidden
                               ? "policy.*_hidden_dims may only be wider with --init-widen"
                               : "policy.*_hidden_dims must match";
  std::map<std::string, nn::Param> source_params;
  for (const nn::Param& p : source->Parameters()) source_params[p.name] = p;
  for (const nn::Param& p : target->Parameters()) {
    auto it = source_params.find(p.name);
    if (it == source_params.end()) {
      throw std::runtime_error(both + ": " + p.name + " is not in the file (other hidden sizes: " +
                               sizes_hint + ")");
    }
    const nn::Matrix& from = *it->second.value;
    nn::Matrix& to = *p.value;
    auto columns = first_layer_columns.find(p.name);
    const bool first_layer = columns != first_layer_columns.end();
    // The first layer's columns follow the observation map, so only its rows must fit.
    const bool same_shape = from.rows() == to.rows() && (first_layer || from.cols() == to.cols());
    const bool fits = from.rows() <= to.rows() && (first_layer || from.cols() <= to.cols());
    if (!same_shape && !(options.widen_hidden && fits)) {
      throw std::runtime_error(both + ": " + p.name + " is " + Shape(from) + " in the file, " +
                               Shape(to) + " in the new policy (" + sizes_hint + ")");
    }
    if (!same_shape) report.widened.push_back(p.name + " " + Shape(from) + " -> " + Shape(to));
    // Rows are units: rows past the file's are new units and keep their random initialisation.
    const int rows = static_cast<int>(from.rows());
    if (first_layer) {
      auto old_units = to.topRows(rows);
      old_units.setZero();
      const ColumnMap& map = columns->second;
      const ObservationNormalizer* normalizer = p.name == "actor.0.weight"
                                                    ? source->actor_normalizer()
                                                    : source->critic_normalizer();
      for (int j = 0; j < to.cols(); ++j) {
        if (map.from[j] < 0) continue;
        old_units.col(j) = from.col(map.from[j]) * float(WeightFactor(map, j, normalizer));
      }
      continue;
    }
    // Columns past the file's are inputs from new units: the old units ignore them at first.
    const int cols = static_cast<int>(from.cols());
    to.topLeftCorner(rows, cols) = from;
    to.topRightCorner(rows, to.cols() - cols).setZero();
  }
  if (source_params.size() != target->Parameters().size()) {
    throw std::runtime_error(both + ": the file has " + std::to_string(source_params.size()) +
                             " tensors, the new policy " +
                             std::to_string(target->Parameters().size()) + " (" + sizes_hint +
                             ")");
  }
  MapNormalizer(source->actor_normalizer(), target->actor_normalizer(),
                first_layer_columns["actor.0.weight"], "policy", path, target_description);
  MapNormalizer(source->critic_normalizer(), target->critic_normalizer(),
                first_layer_columns["critic.0.weight"], "critic", path, target_description);
  return report;
}

}  // namespace hmloco::rl
