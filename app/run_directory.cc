#include "app/run_directory.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>

namespace hmloco::app {
namespace fs = std::filesystem;

RunDirectory RunDirectory::Create(const std::string& name, const YamlDocument& config,
                                  const std::string& dir) {
  RunDirectory run;
  if (dir.empty()) {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char stamp[32];
    std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
    run.path_ = "runs/" + name + "-" + stamp;
    for (int i = 1; fs::exists(run.path_); ++i) {
      run.path_ = "runs/" + name + "-" + stamp + "-" + std::to_string(i);
    }
  } else {
    run.path_ = dir;
  }
  fs::create_directories(run.path_);
  {
    // Write through a temporary so an existing config is never left half-written.
    const std::string tmp = run.File("config.yaml.tmp");
    std::ofstream out(tmp);
    out << "# resolved configuration (" << config.main_file() << " with defaults and --set)\n"
        << config.Dump();
    out.close();
    fs::rename(tmp, run.File("config.yaml"));
  }
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(run.File("log.txt"), false);
  auto logger = std::make_shared<spdlog::logger>("hmloco", spdlog::sinks_init_list{console, file});
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
  spdlog::info("run directory: {}", run.path_);
  return run;
}

void InstallConsoleLogger() {
  spdlog::set_default_logger(spdlog::stderr_color_mt("hmloco-console"));
}

}  // namespace hmloco::app
