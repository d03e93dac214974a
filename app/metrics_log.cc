#include "app/metrics_log.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace hmloco::app {
namespace {

constexpr const char* kFixedColumns[] = {
    "iteration",   "env_steps",     "steps_per_s",  "mean_reward",   "mean_episode_length_s",
    "fall_rate",   "terrain_level", "episodes",     "loss/surrogate", "loss/value",
    "loss/extension",
    "entropy",     "kl",            "clip_fraction", "grad_norm",     "lr",
    "action_std",  "collect_s",     "update_s",     "elapsed_s"};

std::string Join(const std::vector<std::string>& columns) {
  std::string line;
  for (const auto& c : columns) line += (line.empty() ? "" : ",") + c;
  return line;
}

}  // namespace

MetricsLog::MetricsLog(const std::string& path, const std::vector<std::string>& episode_names,
                       const std::vector<std::string>& gauge_names) {
  columns_.assign(std::begin(kFixedColumns), std::end(kFixedColumns));
  columns_.insert(columns_.end(), episode_names.begin(), episode_names.end());
  columns_.insert(columns_.end(), gauge_names.begin(), gauge_names.end());
  const std::string header = Join(columns_);
  bool append = false;
  if (std::filesystem::exists(path)) {
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    append = first == header;
    if (!append) std::filesystem::rename(path, path + ".old");
  }
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file_) throw std::runtime_error(path + ": cannot open for writing");
  if (!append) {
    std::fprintf(file_, "%s\n", header.c_str());
    std::fflush(file_);
  }
}

MetricsLog::~MetricsLog() {
  if (file_) std::fclose(file_);
}

void MetricsLog::Write(const rl::IterationLog& log) {
  const rl::PpoStats& p = log.ppo;
  std::fprintf(file_, "%d,%lld,%.1f,%.6g,%.4f,%.4f,%.3f,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%.4g,%.4g,%.4f,"
                      "%.3f,%.3f,%.1f",
               log.iteration, static_cast<long long>(log.total_env_steps), log.steps_per_s,
               log.mean_reward, log.mean_episode_length_s, log.termination_rate, log.terrain_level,
               log.episodes, p.surrogate_loss, p.value_loss, p.extension_loss, p.entropy, p.kl, p.clip_fraction,
               p.grad_norm, p.learning_rate, p.action_std, log.collection_s, log.update_s,
               log.elapsed_s);
  for (double v : log.episode_means) std::fprintf(file_, ",%.6g", v);
  for (double v : log.gauge_values) std::fprintf(file_, ",%.4g", v);
  std::fprintf(file_, "\n");
  std::fflush(file_);
}

}  // namespace hmloco::app
