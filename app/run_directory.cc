#include "app/run_directory.h"

#include <fcntl.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/atomic_file.h"

namespace hmloco::app {
namespace fs = std::filesystem;
namespace {

std::string& CommandLineStorage() {
  static std::string line = "hmloco";
  return line;
}

std::string Now(const char* format) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[64];
  std::strftime(text, sizeof(text), format, std::localtime(&now));
  return text;
}

}  // namespace

struct RunDirectory::Lock {
  int fd = -1;
  ~Lock() {
    if (fd >= 0) ::close(fd);  // closing releases the flock
  }
};

RunDirectory RunDirectory::Open(const std::string& name, const std::string& dir) {
  RunDirectory run;
  if (dir.empty()) {
    const std::string stamp = Now("%Y%m%d-%H%M%S");
    run.path_ = "runs/" + name + "-" + stamp;
    for (int i = 1; fs::exists(run.path_); ++i) {
      run.path_ = "runs/" + name + "-" + stamp + "-" + std::to_string(i);
    }
  } else {
    run.path_ = dir;
  }
  std::error_code ec;
  fs::create_directories(run.path_, ec);
  if (ec || !fs::is_directory(run.path_)) {
    throw std::runtime_error(run.path_ + ": cannot create the run directory (" +
                             (ec ? ec.message() : std::string("not a directory")) + ")");
  }
  const std::string lock_path = run.File("run.lock");
  run.lock_ = std::make_shared<Lock>();
  run.lock_->fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (run.lock_->fd < 0) {
    throw std::runtime_error(lock_path + ": cannot open the run lock (" + std::strerror(errno) +
                             ")");
  }
  if (::flock(run.lock_->fd, LOCK_EX | LOCK_NB) != 0) {
    std::ifstream in(lock_path);
    std::string owner;
    std::getline(in, owner);
    throw std::runtime_error(run.path_ + ": the run directory is in use by another process (" +
                             (owner.empty() ? std::string("unknown") : owner) +
                             "); wait for it to finish or use another directory");
  }
  const std::string owner = "pid " + std::to_string(::getpid()) + ": " + CommandLine() + "\n";
  if (::ftruncate(run.lock_->fd, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::write(run.lock_->fd, owner.data(), owner.size());
  }
  return run;
}

RunDirectory RunDirectory::Create(const std::string& name, const YamlDocument& config,
                                  const std::string& dir, const std::vector<std::string>& outputs) {
  RunDirectory run = Open(name, dir);
  for (const std::string& output : outputs) {
    if (fs::exists(run.File(output))) {
      throw std::runtime_error(run.path() + ": holds " + output + " from an earlier run; give "
                               "another --out (or remove it) so this run's result is its own");
    }
  }
  run.WriteConfig(config);
  run.InstallLogger();
  return run;
}

void RunDirectory::WriteConfig(const YamlDocument& config) const {
  WriteTextAtomically(File("config.yaml"), "# resolved configuration (" + config.main_file() +
                                               " with defaults and --set)\n" + config.Dump());
}

void RunDirectory::InstallLogger() const {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(File("log.txt"), false);
  auto logger = std::make_shared<spdlog::logger>("hmloco", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
  spdlog::info("run directory: {}", path_);
}

void RunDirectory::RecordInvocation() const {
  std::ofstream out(File("invocations.txt"), std::ios::app);
  out << Now("%Y-%m-%d %H:%M:%S") << "  " << CommandLine() << "\n";
}

bool RunDirectory::HoldsRun() const {
  return fs::exists(File("checkpoint.h5")) || fs::exists(File("metrics.csv"));
}

void RunDirectory::RemoveRunFiles() const {
  for (const auto& entry : fs::directory_iterator(path_)) {
    const std::string name = entry.path().filename().string();
    const bool snapshot = name.rfind("model_", 0) == 0 && entry.path().extension() == ".h5";
    const bool run_file = name == "checkpoint.h5" || name == "config.yaml" || name == "log.txt" ||
                          name == "invocations.txt" || name.rfind("metrics.csv", 0) == 0;
    if (snapshot || run_file) fs::remove(entry.path());
  }
}

void InstallConsoleLogger() {
  // Not registered by name: every in-process command (the tests run many) installs a fresh one.
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("hmloco", console));
}

void SetCommandLine(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + std::string(argv[i]);
  CommandLineStorage() = line;
}

const std::string& CommandLine() { return CommandLineStorage(); }

}  // namespace hmloco::app
