#include "app/metrics_log.h"

#include <algorithm>
#include <cstdlib>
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

// The first of PATH.old, PATH.old.1, PATH.old.2, ... that does not exist.
std::string FreeOldName(const std::string& path) {
  std::string name = path + ".old";
  for (int i = 1; std::filesystem::exists(name); ++i) name = path + ".old." + std::to_string(i);
  return name;
}

// The rows of `lines` (after the header) whose iteration is 1..last, complete lines only.
std::vector<std::string> RowsThrough(const std::vector<std::string>& lines, int last) {
  std::vector<std::string> kept;
  for (size_t i = 1; i < lines.size(); ++i) {
    char* end = nullptr;
    const long iteration = std::strtol(lines[i].c_str(), &end, 10);
    if (end == lines[i].c_str() || *end != ',') continue;  // not a row (a cut line)
    if (iteration >= 1 && iteration <= last) kept.push_back(lines[i]);
  }
  return kept;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  size_t begin = 0;
  for (size_t end; (end = line.find(',', begin)) != std::string::npos; begin = end + 1) {
    fields.push_back(line.substr(begin, end - begin));
  }
  fields.push_back(line.substr(begin));
  return fields;
}

// Rows written under `old_header` with their fields put in the order of `columns`, when the two
// hold the same columns in another order (a code change that reorders, say, the end/* columns);
// empty otherwise. A row with another field count is dropped.
std::vector<std::string> Reordered(const std::vector<std::string>& rows,
                                   const std::string& old_header,
                                   const std::vector<std::string>& columns) {
  const std::vector<std::string> old_columns = Split(old_header);
  if (old_columns.size() != columns.size()) return {};
  std::vector<size_t> source(columns.size());
  for (size_t i = 0; i < columns.size(); ++i) {
    const auto it = std::find(old_columns.begin(), old_columns.end(), columns[i]);
    if (it == old_columns.end()) return {};
    source[i] = static_cast<size_t>(it - old_columns.begin());
  }
  std::vector<std::string> out;
  for (const std::string& row : rows) {
    const std::vector<std::string> fields = Split(row);
    if (fields.size() != columns.size()) continue;
    std::string line;
    for (size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + fields[source[i]];
    out.push_back(line);
  }
  return out;
}

}  // namespace

MetricsLog::MetricsLog(const std::string& path, const std::vector<std::string>& episode_names,
                       const std::vector<std::string>& gauge_names, int resumed_iteration) {
  columns_.assign(std::begin(kFixedColumns), std::end(kFixedColumns));
  columns_.insert(columns_.end(), episode_names.begin(), episode_names.end());
  columns_.insert(columns_.end(), gauge_names.begin(), gauge_names.end());
  const std::string header = Join(columns_);
  std::vector<std::string> rows;  // kept from the existing file
  if (std::filesystem::exists(path)) {
    std::vector<std::string> lines;
    bool last_line_complete = true;
    {
      std::ifstream in(path);
      std::string line;
      while (std::getline(in, line)) {
        last_line_complete = !in.eof();
        lines.push_back(line);
      }
    }
    if (!lines.empty() && !last_line_complete) lines.pop_back();  // cut by a kill mid-write
    const bool same_header = !lines.empty() && lines[0] == header;
    if (resumed_iteration > 0 && same_header) rows = RowsThrough(lines, resumed_iteration);
    if (resumed_iteration > 0 && !same_header && !lines.empty()) {
      rows = Reordered(RowsThrough(lines, resumed_iteration), lines[0], columns_);
    }
    const bool keep_as_is = same_header && last_line_complete && rows.size() + 1 == lines.size();
    if (!keep_as_is) {
      std::filesystem::rename(path, FreeOldName(path));  // replaced or trimmed: keep it whole
    }
  }
  const bool fresh = !std::filesystem::exists(path);
  file_ = std::fopen(path.c_str(), fresh ? "w" : "a");
  if (!file_) throw std::runtime_error(path + ": cannot open for writing");
  if (fresh) {
    std::fprintf(file_, "%s\n", header.c_str());
    for (const std::string& row : rows) std::fprintf(file_, "%s\n", row.c_str());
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
