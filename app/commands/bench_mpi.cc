// hmloco bench mpi: data-parallel training at 1, 2, ... ranks on this machine (weak scaling:
// every rank runs --envs-per-rank envs), each rank count launched with mpirun as
// `hmloco bench mpi-worker`, all in one run. Reports per rank count the job's env steps/s, the
// collection and update time, the parallel efficiency against 1 rank, and the reductions' cost
// (calls, bytes and seconds per iteration; the packed-gradient allreduce per minibatch step);
// from those, the model of docs/distributed.md for 8-128 ranks on two interconnects.
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/atomic_file.h"
#include "app/child_process.h"
#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/env_factory.h"
#include "app/job.h"
#include "app/run_directory.h"
#include "envs/scene.h"
#include "rl/distributed.h"
#include "rl/runner.h"
#include "rl/timed_communicator.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

struct BenchMpiOptions {
  ConfigOptions config;
  std::vector<int> ranks = {1, 2};
  int envs_per_rank = 64;
  int threads_per_rank = 1;
  int iterations = 10;
  std::string mpirun = "mpirun";
  bool json = false;
};

struct WorkerOptions {
  ConfigOptions config;
  int iterations = 10;
  std::string out;
};

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One rank of the measured job. Rank 0 writes the job's figures to --out.
void RunWorker(const WorkerOptions& o) {
  AppConfig config = o.config.Load();
  rl::TimedCommunicator comm(&Job());
  const EnvConfig rank_env = RankEnvConfig(config.env, comm);
  auto env = MakeVecEnv(config, rank_env, rl::FirstEnvIndex(comm, rank_env.num_envs));
  rl::OnPolicyRunner runner(env.get(), config.policy, config.ppo, config.runner.seed, &comm);
  runner.RunIteration();  // warm-up: first reset, buffers
  double iteration_s = 0, collect_s = 0, update_s = 0;
  int64_t steps = 0;
  comm.Clear();
  for (int i = 0; i < o.iterations; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const rl::IterationLog log = runner.RunIteration();
    iteration_s += Seconds(start);
    collect_s += log.collection_s;
    update_s += log.update_s;
    steps += log.iteration_env_steps;
  }
  const rl::TimedCommunicator::Totals all = comm.all(), gradients = comm.largest();
  // The packed-gradient allreduce alone, repeated: its cost without the update's compute.
  int64_t num_params = 0;
  for (const nn::Param& p : runner.actor_critic().Parameters()) num_params += p.grad->size();
  std::vector<float> buffer(num_params, 1.0f);
  comm.Barrier();
  const int repeats = 200;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < repeats; ++i) Job().Sum(buffer.data(), static_cast<int>(num_params));
  const double allreduce_s = Seconds(start) / repeats;
  // The slowest rank sets the job's pace (all ranks meet at every minibatch step).
  double slowest = 0;
  for (uint64_t ns : Job().AllGather(static_cast<uint64_t>(iteration_s * 1e9))) {
    slowest = std::max(slowest, ns * 1e-9);
  }
  if (!comm.is_root()) return;
  const double n = o.iterations;
  const int minibatch_steps = config.ppo.num_learning_epochs * config.ppo.num_mini_batches;
  nlohmann::json result = {
      {"ranks", comm.size()},
      {"envs_per_rank", env->num_envs()},
      {"threads_per_rank", env->threads()},
      {"iterations", o.iterations},
      {"env_steps_per_s", steps / slowest},
      {"iteration_s", slowest / n},
      {"collection_s", collect_s / n},
      {"update_s", update_s / n},
      {"reductions_per_iteration", all.calls / n},
      {"reduction_bytes_per_iteration", all.bytes / n},
      {"reduction_s_per_iteration", all.seconds / n},
      {"gradient_allreduce_bytes", gradients.calls > 0 ? gradients.bytes / gradients.calls : 0},
      {"gradient_allreduces_per_iteration", gradients.calls / n},
      {"gradient_allreduce_s_in_update", gradients.calls > 0 ? gradients.seconds / gradients.calls : 0.0},
      {"gradient_allreduce_s_alone", allreduce_s},
      {"minibatch_steps_per_iteration", minibatch_steps},
      {"parameters", num_params},
  };
  WriteTextAtomically(o.out, result.dump(2) + "\n");
}

// The allreduce model of docs/distributed.md: a ring allreduce of B bytes over R ranks costs
// 2 ceil(log2 R) alpha (latency, tree-like start-up) + 2 (R - 1) / R * B / beta (bandwidth).
double AllreduceSeconds(double bytes, int ranks, double alpha, double beta) {
  if (ranks <= 1) return 0.0;
  return 2.0 * std::ceil(std::log2(ranks)) * alpha + 2.0 * (ranks - 1) / ranks * bytes / beta;
}

// Weak scaling: every rank keeps one rank's compute (`one`, measured alone) and pays the
// reductions `multi` (a measurement at >= 2 ranks) counted per iteration.
nlohmann::json ScalingModel(const nlohmann::json& one, const nlohmann::json& multi) {
  // Interconnect figures are assumptions (typical published values), not measured here.
  struct Link {
    const char* name;
    double alpha, beta;
  };
  const Link links[] = {{"10GbE TCP", 50e-6, 1.1e9}, {"InfiniBand HDR", 2e-6, 20e9}};
  const double compute = one["iteration_s"].get<double>();
  const double calls = multi["reductions_per_iteration"].get<double>();
  const double bytes = multi["reduction_bytes_per_iteration"].get<double>();
  nlohmann::json rows = nlohmann::json::array();
  for (const Link& link : links) {
    for (int r : {8, 16, 32, 64, 128}) {
      // Every reduction pays the latency term; the bytes the bandwidth term.
      const double comm = calls * AllreduceSeconds(0, r, link.alpha, link.beta) +
                          AllreduceSeconds(bytes, r, 0, link.beta);
      rows.push_back({{"interconnect", link.name},
                      {"ranks", r},
                      {"alpha_s", link.alpha},
                      {"beta_bytes_per_s", link.beta},
                      {"comm_s_per_iteration", comm},
                      {"efficiency", compute / (compute + comm)},
                      {"speedup", r * compute / (compute + comm)}});
    }
  }
  return rows;
}

// `name` itself when it holds a '/', else its first match on PATH (as a shell finds it).
std::string FindOnPath(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (size_t start = 0; start <= dirs.size();) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  throw std::runtime_error("--mpirun " + name + ": not found on PATH (install openmpi-bin, or "
                           "give the launcher's path)");
}

void RunBenchMpi(const BenchMpiOptions& o) {
  if (Job().distributed()) throw std::runtime_error("bench mpi starts mpirun itself: run it alone");
  const std::string mpirun = FindOnPath(o.mpirun);
  if (o.ranks.empty() || o.ranks.back() < 2) {
    throw std::runtime_error("--ranks: the last rank count must be >= 2 (the scaling model needs "
                             "the reductions of a data-parallel job), e.g. --ranks 1,2");
  }
  AppConfig config = o.config.Load();
  const RunDirectory run = RunDirectory::Create("bench-mpi", config.doc);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  nlohmann::json measured = nlohmann::json::array();
  for (int ranks : o.ranks) {
    const fs::path out = run.File("ranks_" + std::to_string(ranks) + ".json");
    std::vector<std::string> args = {"--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
                                     "--mca", "btl_vader_single_copy_mechanism", "none",
                                     "-np", std::to_string(ranks), self, "bench", "mpi-worker",
                                     "--iterations", std::to_string(o.iterations),
                                     "--out", out.string()};
    if (!o.config.config.empty()) args.insert(args.end(), {"--config", o.config.config});
    for (const std::string& kv : o.config.overrides) args.insert(args.end(), {"--set", kv});
    args.insert(args.end(), {"--set", "env.num_envs=" + std::to_string(ranks * o.envs_per_rank),
                             "--set", "env.threads=" + std::to_string(o.threads_per_rank)});
    spdlog::info("bench mpi: {} rank(s) x {} envs ...", ranks, o.envs_per_rank);
    const fs::path log = run.File("ranks_" + std::to_string(ranks) + ".log");
    const int status = WaitProcess(StartProcess(mpirun, args, log));
    if (status != 0 || !fs::exists(out)) {
      throw std::runtime_error("bench mpi: " + mpirun + " -np " + std::to_string(ranks) +
                               " failed (status " + std::to_string(status) + "); see " +
                               log.string());
    }
    std::ifstream in(out);
    measured.push_back(nlohmann::json::parse(in));
  }
  const nlohmann::json& base = measured[0];
  const double base_rate = base["env_steps_per_s"].get<double>() / base["ranks"].get<int>();
  for (nlohmann::json& m : measured) {
    m["efficiency"] = m["env_steps_per_s"].get<double>() / (m["ranks"].get<int>() * base_rate);
    m["reduction_share_of_update"] =
        m["reduction_s_per_iteration"].get<double>() / m["update_s"].get<double>();
  }
  nlohmann::json result = {{"config", o.config.config.empty() ? "defaults" : o.config.config},
                           {"measured", measured},
                           {"model", ScalingModel(measured.front(), measured.back())}};
  WriteTextAtomically(run.File("bench_mpi.json"), result.dump(2) + "\n");
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
    return;
  }
  for (const nlohmann::json& m : measured) {
    spdlog::info("{} rank(s) x {} envs x {} thread(s): {:.0f} env steps/s, iteration {:.3f} s "
                 "(collection {:.3f}, update {:.3f}), efficiency {:.2f}; reductions {:.0f} per "
                 "iteration, {:.1f} kB, {:.4f} s ({:.1f} % of the update); gradient allreduce "
                 "{:.0f} kB: {:.1f} us in the update, {:.1f} us alone",
                 m["ranks"].get<int>(), m["envs_per_rank"].get<int>(),
                 m["threads_per_rank"].get<int>(), m["env_steps_per_s"].get<double>(),
                 m["iteration_s"].get<double>(), m["collection_s"].get<double>(),
                 m["update_s"].get<double>(), m["efficiency"].get<double>(),
                 m["reductions_per_iteration"].get<double>(),
                 m["reduction_bytes_per_iteration"].get<double>() / 1e3,
                 m["reduction_s_per_iteration"].get<double>(),
                 100 * m["reduction_share_of_update"].get<double>(),
                 m["gradient_allreduce_bytes"].get<double>() / 1e3,
                 1e6 * m["gradient_allreduce_s_in_update"].get<double>(),
                 1e6 * m["gradient_allreduce_s_alone"].get<double>());
  }
  for (const nlohmann::json& row : result["model"]) {
    spdlog::info("model, {} x {} ranks: {:.4f} s of reductions per iteration, efficiency {:.2f}, "
                 "speedup {:.0f}",
                 row["interconnect"].get<std::string>(), row["ranks"].get<int>(),
                 row["comm_s_per_iteration"].get<double>(), row["efficiency"].get<double>(),
                 row["speedup"].get<double>());
  }
  spdlog::info("written: {}", run.File("bench_mpi.json"));
}

}  // namespace

void AddBenchMpiCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "mpi", "data-parallel training at 1, 2, ... ranks (mpirun), efficiency and allreduce cost");
  auto o = std::make_shared<BenchMpiOptions>();
  AddConfigOptions(cmd, &o->config, ResolveRepoPath("configs/train/flat.yaml"));
  cmd->add_option("--ranks", o->ranks, "rank counts to measure, the first is the baseline")
      ->delimiter(',')
      ->capture_default_str()
      ->check(InRange(1, 1024));
  cmd->add_option("--envs-per-rank", o->envs_per_rank, "envs on every rank (weak scaling)")
      ->capture_default_str()
      ->check(InRange(1, 65536));
  cmd->add_option("--threads-per-rank", o->threads_per_rank, "env.threads of every rank")
      ->capture_default_str()
      ->check(InRange(1, 1024));
  cmd->add_option("--iterations", o->iterations, "measured iterations per rank count")
      ->capture_default_str()
      ->check(InRange(1, 1e6));
  cmd->add_option("--mpirun", o->mpirun, "the MPI launcher")->capture_default_str();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunBenchMpi(*o); });

  auto* worker = bench.add_subcommand("mpi-worker", "one rank of `bench mpi` (started by it)");
  worker->group("");  // internal: not listed in --help
  auto w = std::make_shared<WorkerOptions>();
  AddConfigOptions(worker, &w->config, ResolveRepoPath("configs/train/flat.yaml"));
  worker->add_option("--iterations", w->iterations, "measured iterations")->check(InRange(1, 1e6));
  worker->add_option("--out", w->out, "rank 0's JSON result")->required();
  worker->callback([w]() { RunWorker(*w); });
}

}  // namespace hmloco::app
