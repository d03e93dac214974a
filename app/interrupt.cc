#include "app/interrupt.h"

#include <csignal>
#include <stdexcept>

namespace hmloco::app {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<bool> g_scope_active{false};

extern "C" void OnInterrupt(int) {
  g_interrupted.store(true);     // async-signal-safe: a lock-free atomic store
  std::signal(SIGINT, SIG_DFL);  // the second signal ends the process
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

InterruptScope::InterruptScope() {
  if (g_scope_active.exchange(true)) throw std::logic_error("InterruptScope: one at a time");
  g_interrupted.store(false);
  previous_int_ = std::signal(SIGINT, OnInterrupt);
  previous_term_ = std::signal(SIGTERM, OnInterrupt);
}

InterruptScope::~InterruptScope() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
  g_scope_active.store(false);
}

const std::atomic<bool>& InterruptScope::flag() const { return g_interrupted; }

}  // namespace hmloco::app
