#include "app/sweep/sweep_runner.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <tuple>

#include "app/atomic_file.h"
#include "app/child_process.h"
#include "app/plot/line_chart.h"
#include "app/plot/metrics_csv.h"
#include "app/policy_evaluation.h"

namespace hmloco::app {
namespace {

std::string Joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

namespace fs = std::filesystem;

std::string Binary(const SweepOptions& o) {
  return o.binary.empty() ? fs::read_symlink("/proc/self/exe").string() : o.binary;
}

int ThreadsPerRun(const SweepOptions& o) {
  if (o.threads > 0) return o.threads;
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1, cores / std::max(1, o.jobs));
}

std::vector<std::string> TrainArgs(const SweepSpec& spec, const SweepRun& run,
                                   const SweepOptions& o) {
  const fs::path dir = fs::path(o.out) / run.name;
  // An unfinished variant (a killed sweep) starts over in its directory.
  std::vector<std::string> args = {"train", "--config", spec.base, "--run-dir",
                                   (dir / "train").string(), "--overwrite"};
  if (!spec.init_from.empty()) {
    args.push_back("--init-from");
    args.push_back(spec.init_from);
  }
  if (!spec.init_zero.empty()) {
    std::string terms = Joined(spec.init_zero);
    terms.erase(std::remove(terms.begin(), terms.end(), ' '), terms.end());  // one CLI value
    args.push_back("--init-zero");
    args.push_back(terms);
  }
  for (const std::string& s : TrainOverrides(spec, run)) {
    args.push_back("--set");
    args.push_back(s);
  }
  args.push_back("--set");
  args.push_back("env.threads=" + std::to_string(ThreadsPerRun(o)));
  return args;
}

std::vector<std::string> EvalArgs(const SweepSpec& spec, const SweepRun& run,
                                  const SuiteEntry& entry, const SweepOptions& o) {
  const fs::path dir = fs::path(o.out) / run.name;
  std::vector<std::string> args = {"eval", "--checkpoint", (dir / "train" / "checkpoint.h5").string(),
                                   "--episodes", std::to_string(spec.eval_episodes), "--out",
                                   (dir / "eval" / entry.name).string(), "--set",
                                   "env.threads=" + std::to_string(ThreadsPerRun(o))};
  for (const auto& [key, value] : entry.overrides) {
    args.push_back("--set");
    args.push_back(key + "=" + value);
  }
  return args;
}

std::string Quote(const std::string& s) {
  if (s.find_first_of(" []{}*?$'\"\\") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string CommandLine(const std::string& binary, const std::vector<std::string>& args) {
  std::string line = Quote(binary);
  for (const std::string& a : args) line += " " + Quote(a);
  return line;
}

std::string Tail(const fs::path& log, size_t lines) {
  std::ifstream in(log);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) {
    out += all[i] + "\n";
  }
  return out;
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

bool Finished(const fs::path& dir) {
  const nlohmann::json r = ReadJson(dir / "result.json");
  return r.is_object() && r.value("status", "") == "ok";
}

// The last tenth of the training rows (at least one): the state the run ended in.
nlohmann::json TrainingSummary(const fs::path& metrics) {
  const plot::MetricsTable t = plot::ReadMetricsCsv(metrics.string());
  const size_t n = t.rows();
  const size_t from = n - std::max<size_t>(1, n / 10);
  auto tail_mean = [&](const char* column) {
    if (!t.Has(column) || n == 0) return std::nan("");
    double sum = 0;
    for (size_t i = from; i < n; ++i) sum += t.Column(column)[i];
    return sum / (n - from);
  };
  return {{"iterations", n},
          {"env_steps", n ? t.Column("env_steps").back() : 0.0},
          {"wall_clock_s", n ? t.Column("elapsed_s").back() : 0.0},
          {"terrain_level", tail_mean("terrain_level")},
          {"fall_rate", tail_mean("fall_rate")},
          {"mean_reward", tail_mean("mean_reward")}};
}

void RunOne(const SweepSpec& spec, const SweepRun& run, const SweepOptions& o) {
  const fs::path dir = fs::path(o.out) / run.name;
  fs::create_directories(dir);
  const fs::path log = dir / "log.txt";
  nlohmann::json result = {{"run", run.name}, {"variant", run.variant}, {"seed", run.seed}};
  nlohmann::json overrides = nlohmann::json::object();
  for (const auto& [key, value] : run.overrides) overrides[key] = value;
  result["overrides"] = overrides;
  auto fail = [&](const std::string& step, int code) {
    result["status"] = "failed";
    result["failed_step"] = step;
    result["exit_code"] = code;
    result["error"] = Tail(log, 15);
    WriteTextAtomically((dir / "result.json").string(), result.dump(2) + "\n");
    spdlog::warn("sweep: {} failed in {} (exit {}): see {}", run.name, step, code, log.string());
  };
  const std::string binary = Binary(o);
  // A resumed sweep retrains an unfinished run from scratch: its train/ is not a run to resume.
  fs::remove_all(dir / "train");
  if (const int code = WaitProcess(StartProcess(binary, TrainArgs(spec, run, o), log)); code != 0) {
    fail("train", code);
    return;
  }
  result["training"] = TrainingSummary(dir / "train" / "metrics.csv");
  nlohmann::json evals = nlohmann::json::object();
  for (const SuiteEntry& entry : spec.suite) {
    if (const int code = WaitProcess(StartProcess(binary, EvalArgs(spec, run, entry, o), log)); code != 0) {
      fail("eval " + entry.name, code);
      return;
    }
    const nlohmann::json e = ReadJson(dir / "eval" / entry.name / "eval.json");
    evals[entry.name] = {{"fall_rate", e["fall_rate"]},
                         {"fall_rate_ci95", e["fall_rate_ci95"]},
                         {"lin_vel_error", e["lin_vel_error"]},
                         {"ang_vel_error", e["ang_vel_error"]},
                         {"episodes", e["episodes"]}};
  }
  result["eval"] = evals;
  result["status"] = "ok";
  WriteTextAtomically((dir / "result.json").string(), result.dump(2) + "\n");
  spdlog::info("sweep: {} done", run.name);
}

// One suite entry's fall rate over the runs of a variant: episodes pooled over seeds.
struct PooledRate {
  double rate = 0, low = 0, high = 0;
  std::vector<double> per_seed;
};
PooledRate PoolFallRate(const std::vector<nlohmann::json>& runs, const std::string& entry) {
  double falls = 0, episodes = 0;
  PooledRate pooled;
  for (const auto& r : runs) {
    const auto& e = r["eval"][entry];
    const double n = e.value("episodes", 0.0), rate = e.value("fall_rate", 0.0);
    falls += std::round(rate * n);
    episodes += n;
    pooled.per_seed.push_back(rate);
  }
  if (episodes > 0) {
    pooled.rate = falls / episodes;
    std::tie(pooled.low, pooled.high) = Wilson95(falls, episodes);
  }
  return pooled;
}

double SuiteMean(const nlohmann::json& result, const char* key) {
  double sum = 0;
  int n = 0;
  for (const auto& [name, e] : result["eval"].items()) {
    sum += e[key].get<double>();
    ++n;
  }
  return n ? sum / n : std::nan("");
}

}  // namespace

std::string DescribeRun(const SweepSpec& spec, const SweepRun& run, const SweepOptions& o) {
  std::string text = CommandLine(Binary(o), TrainArgs(spec, run, o)) + "\n";
  for (const SuiteEntry& entry : spec.suite) {
    text += CommandLine(Binary(o), EvalArgs(spec, run, entry, o)) + "\n";
  }
  return text;
}

int RunSweepRun(const SweepSpec& spec, int index, const SweepOptions& o) {
  if (index < 0 || index >= static_cast<int>(spec.runs.size())) {
    throw std::runtime_error("--run " + std::to_string(index) + ": " + spec.file + " has " +
                             std::to_string(spec.runs.size()) + " runs (0 to " +
                             std::to_string(spec.runs.size() - 1) + ")");
  }
  const SweepRun& run = spec.runs[index];
  fs::create_directories(o.out);
  if (Finished(fs::path(o.out) / run.name)) {
    spdlog::info("sweep: {} finished before, skipped", run.name);
    return 0;
  }
  RunOne(spec, run, o);
  return Finished(fs::path(o.out) / run.name) ? 0 : 1;
}

std::string SlurmArrayScript(const SweepSpec& spec, const SweepOptions& o,
                             const SlurmOptions& slurm) {
  const std::string binary = Binary(o);
  const std::string cwd = fs::current_path().string();
  const std::string name = "hmloco-sweep-" + fs::path(spec.file).stem().string();
  const std::string summary = CommandLine(binary, {"sweep", "--config", slurm.sweep_file,
                                                   "--out", o.out, "--summary-only"});
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# " << spec.runs.size() << " runs of " << spec.file << " as a Slurm job array, one run per "
    << "task (written by `hmloco sweep --slurm`).\n"
    << "# Submit the array, then the summary once every task has ended:\n"
    << "#   jid=$(sbatch --parsable " << slurm.script << ")\n"
    << "#   sbatch --dependency=afterany:$jid --wrap \"" << summary << "\"\n"
    << "# A task whose run finished before exits at once, so resubmitting reruns only the rest.\n"
    << "#SBATCH --job-name=" << name << "\n"
    << "#SBATCH --array=0-" << spec.runs.size() - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << slurm.cpus_per_task << "\n"
    << "#SBATCH --time=" << slurm.time << "\n"
    << "#SBATCH --output=" << (fs::path(o.out) / "slurm-%A_%a.out").string() << "\n";
  if (!slurm.partition.empty()) s << "#SBATCH --partition=" << slurm.partition << "\n";
  s << "set -euo pipefail\n"
    << "cd " << CommandLine(cwd, {}) << "\n"
    << "export OMP_WAIT_POLICY=passive\n"
    << "mkdir -p " << CommandLine(o.out, {}) << "\n"
    << "exec " << CommandLine(binary, {"sweep", "--config", slurm.sweep_file, "--out", o.out})
    << " --threads \"$SLURM_CPUS_PER_TASK\" --run \"$SLURM_ARRAY_TASK_ID\"\n";
  return s.str();
}

int RunSweep(const SweepSpec& spec, const SweepOptions& o) {
  fs::create_directories(o.out);
  std::vector<const SweepRun*> pending;
  for (const SweepRun& run : spec.runs) {
    if (Finished(fs::path(o.out) / run.name)) {
      spdlog::info("sweep: {} finished before, skipped", run.name);
    } else {
      pending.push_back(&run);
    }
  }
  spdlog::info("sweep: {} runs, {} to do, {} at a time", spec.runs.size(), pending.size(), o.jobs);
  std::atomic<size_t> next{0};
  std::vector<std::thread> workers;
  for (int j = 0; j < std::max(1, o.jobs); ++j) {
    workers.emplace_back([&] {
      for (size_t i = next++; i < pending.size(); i = next++) RunOne(spec, *pending[i], o);
    });
  }
  for (std::thread& w : workers) w.join();
  WriteSweepSummary(spec, o);
  int failed = 0;
  for (const SweepRun& run : spec.runs) failed += !Finished(fs::path(o.out) / run.name);
  return failed;
}

void WriteSweepSummary(const SweepSpec& spec, const SweepOptions& o) {
  // summary.csv: one row per run.
  std::ostringstream csv;
  csv << "run,variant,seed";
  for (const std::string& key : spec.grid_keys) csv << "," << key;
  csv << ",status,train_iterations,train_env_steps,train_wall_clock_s,train_terrain_level,"
         "train_fall_rate";
  for (const SuiteEntry& e : spec.suite) {
    csv << "," << e.name << "/fall_rate," << e.name << "/lin_vel_error," << e.name
        << "/ang_vel_error";
  }
  csv << "\n";
  std::map<std::string, std::vector<nlohmann::json>> by_variant;  // ok results
  std::vector<std::string> variant_order;
  for (const SweepRun& run : spec.runs) {
    const nlohmann::json r = ReadJson(fs::path(o.out) / run.name / "result.json");
    const bool ok = r.is_object() && r.value("status", "") == "ok";
    csv << run.name << "," << run.variant << "," << run.seed;
    for (const std::string& key : spec.grid_keys) {
      std::string value;
      for (const auto& [k, v] : run.overrides) {
        if (k == key) value = v;
      }
      csv << ",\"" << value << "\"";
    }
    csv << "," << (r.is_object() ? r.value("status", "missing") : "missing");
    if (ok) {
      const auto& t = r["training"];
      csv << "," << t["iterations"] << "," << t["env_steps"] << "," << t["wall_clock_s"] << ","
          << t["terrain_level"] << "," << t["fall_rate"];
      for (const SuiteEntry& e : spec.suite) {
        const auto& v = r["eval"][e.name];
        csv << "," << v["fall_rate"] << "," << v["lin_vel_error"] << "," << v["ang_vel_error"];
      }
      if (!by_variant.count(run.variant)) variant_order.push_back(run.variant);
      by_variant[run.variant].push_back(r);
    }
    csv << "\n";
  }
  WriteTextAtomically((fs::path(o.out) / "summary.csv").string(), csv.str());

  // summary.md: per variant, the mean over seeds and the seed range.
  auto cell = [](const std::vector<double>& v, int digits) {
    double mean = 0, lo = INFINITY, hi = -INFINITY;
    for (double x : v) mean += x / v.size(), lo = std::min(lo, x), hi = std::max(hi, x);
    char text[96];
    if (v.size() > 1) {
      std::snprintf(text, sizeof(text), "%.*f [%.*f, %.*f]", digits, mean, digits, lo, digits, hi);
    } else {
      std::snprintf(text, sizeof(text), "%.*f", digits, mean);
    }
    return std::string(text);
  };
  std::ostringstream md;
  md << "Sweep `" << spec.file << "`: " << spec.runs.size() << " runs, base `" << spec.base
     << "`, budget " << (spec.iterations ? std::to_string(spec.iterations) + " iterations" : "the base's")
     << (spec.wall_clock_s > 0 ? " or " + std::to_string(static_cast<int>(spec.wall_clock_s)) + " s" : "")
     << (spec.init_from.empty() ? "" : ", from `" + spec.init_from + "`")
     << (spec.init_zero.empty() ? "" : " with " + Joined(spec.init_zero) + " reset to zero") << ", "
     << spec.eval_episodes
     << " episodes per suite entry. Cells: mean over seeds [seed range].\n\n";
  md << "| variant | seeds ok | terrain level | train fall rate | suite fall rate | suite lin. "
        "error | suite ang. error |\n|---|---|---|---|---|---|---|\n";
  for (const std::string& variant : variant_order) {
    std::vector<double> level, train_fall, fall, lin, ang;
    for (const auto& r : by_variant[variant]) {
      level.push_back(r["training"]["terrain_level"].get<double>());
      train_fall.push_back(r["training"]["fall_rate"].get<double>());
      fall.push_back(SuiteMean(r, "fall_rate"));
      lin.push_back(SuiteMean(r, "lin_vel_error"));
      ang.push_back(SuiteMean(r, "ang_vel_error"));
    }
    md << "| " << variant << " | " << level.size() << " | " << cell(level, 2) << " | "
       << cell(train_fall, 2) << " | " << cell(fall, 2) << " | " << cell(lin, 3) << " | "
       << cell(ang, 3) << " |\n";
  }
  // Per suite entry: the episodes of all seeds pooled, with the 95 % interval of that count
  // (and each seed's rate, so a spread between seeds shows).
  md << "\nFall rate per suite entry, episodes of all seeds pooled [95 % interval] (per seed):\n\n"
     << "| variant |";
  for (const SuiteEntry& e : spec.suite) md << " " << e.name << " |";
  md << "\n|---|";
  for (size_t i = 0; i < spec.suite.size(); ++i) md << "---|";
  md << "\n";
  for (const std::string& variant : variant_order) {
    md << "| " << variant << " |";
    for (const SuiteEntry& e : spec.suite) {
      const PooledRate pooled = PoolFallRate(by_variant[variant], e.name);
      char text[160];
      std::snprintf(text, sizeof(text), " %.0f %% [%.0f, %.0f] (", 100 * pooled.rate,
                    100 * pooled.low, 100 * pooled.high);
      md << text;
      for (size_t k = 0; k < pooled.per_seed.size(); ++k) {
        md << (k ? ", " : "") << std::lround(100 * pooled.per_seed[k]);
      }
      md << ") |";
    }
    md << "\n";
  }
  int failed = 0;
  for (const SweepRun& run : spec.runs) failed += !Finished(fs::path(o.out) / run.name);
  if (failed > 0) md << "\n" << failed << " run(s) failed or unfinished: see their result.json.\n";
  WriteTextAtomically((fs::path(o.out) / "summary.md").string(), md.str());

  // summary.png: against the swept value when exactly one numeric key is swept.
  if (spec.grid_keys.size() != 1 || variant_order.empty()) return;
  const std::string key = spec.grid_keys[0];
  // Explicit variants without the swept key (a blind control) are in the tables, not on the x axis.
  std::vector<std::string> on_axis;
  for (const std::string& variant : variant_order) {
    if (by_variant[variant].front()["overrides"].contains(key)) on_axis.push_back(variant);
  }
  if (on_axis.empty()) return;
  auto x_of = [&](const std::string& variant) {
    return std::strtod(by_variant[variant].front()["overrides"][key].get<std::string>().c_str(),
                       nullptr);
  };
  auto panel = [&](const std::string& title, const std::string& y_label, auto value) {
    std::map<int, plot::Series> seeds;
    plot::Series avg{"mean over seeds", plot::SeriesColor(0), {}, {}, {}, {}};
    for (const std::string& variant : on_axis) {
      double x = std::nan(""), sum = 0;
      for (const auto& r : by_variant[variant]) {
        x = std::strtod(r["overrides"][key].get<std::string>().c_str(), nullptr);
        const int seed = r["seed"].get<int>();
        if (!seeds.count(seed)) {  // one color per seed, fixed when its series starts
          seeds[seed].name = "seed " + std::to_string(seed);
          seeds[seed].color = plot::SeriesColor(static_cast<int>(seeds.size()));
        }
        auto& s = seeds[seed];
        s.x.push_back(x);
        s.y.push_back(value(r));
        sum += value(r);
      }
      avg.x.push_back(x);
      avg.y.push_back(sum / by_variant[variant].size());
    }
    plot::Panel p{title, key, y_label, {avg}, 0.0};
    for (auto& [seed, s] : seeds) p.series.push_back(s);
    return p;
  };
  // Fall rate per suite entry: seeds pooled, with the pooled count's 95 % interval.
  plot::Panel per_entry{"fall rate per terrain (seeds pooled, 95 % CI)", key,
                        "share of episodes", {}, 0.0};
  for (size_t k = 0; k < spec.suite.size(); ++k) {
    plot::Series s{spec.suite[k].name, plot::SeriesColor(static_cast<int>(k)), {}, {}, {}, {}};
    for (const std::string& variant : on_axis) {
      const PooledRate pooled = PoolFallRate(by_variant[variant], spec.suite[k].name);
      s.x.push_back(x_of(variant));
      s.y.push_back(pooled.rate);
      s.lower.push_back(pooled.low);
      s.upper.push_back(pooled.high);
    }
    per_entry.series.push_back(s);
  }
  const std::vector<plot::Panel> panels = {
      per_entry,
      panel("suite fall rate", "share of episodes",
            [](const nlohmann::json& r) { return SuiteMean(r, "fall_rate"); }),
      panel("suite linear velocity error", "m/s",
            [](const nlohmann::json& r) { return SuiteMean(r, "lin_vel_error"); }),
      panel("terrain level at the end of training", "level",
            [](const nlohmann::json& r) { return r["training"]["terrain_level"].get<double>(); }),
      panel("training fall rate at the end", "share of episodes",
            [](const nlohmann::json& r) { return r["training"]["fall_rate"].get<double>(); }),
  };
  plot::LineFigureOptions figure;
  figure.title = "sweep " + fs::path(spec.file).filename().string() + ": " + key;
  figure.columns = 2;
  plot::RenderLineFigure(panels, figure).SavePng((fs::path(o.out) / "summary.png").string());
}

}  // namespace hmloco::app
