#include "envs/mujoco_handlers.h"

#include <mujoco/mujoco.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace hmloco {
namespace {

void ThrowOnError(const char* message) {
  throw std::runtime_error(std::string("MuJoCo error: ") + message);
}

void LogWarning(const char* message) { spdlog::warn("MuJoCo: {}", message); }

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowOnError;
    mju_user_warning = LogWarning;
  });
}

}  // namespace hmloco
