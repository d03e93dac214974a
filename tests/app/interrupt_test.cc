// InterruptScope: the first SIGINT or SIGTERM only sets the flag (the process goes on), and the
// handlers that were installed before the scope are back after it.
#include "app/interrupt.h"

#include <gtest/gtest.h>

#include <csignal>
#include <stdexcept>

namespace hmloco::app {
namespace {

volatile std::sig_atomic_t g_outer_calls = 0;
extern "C" void OuterHandler(int) { g_outer_calls = g_outer_calls + 1; }

TEST(InterruptScope, FirstSigintSetsTheFlagAndThePreviousHandlerReturns) {
  auto original = std::signal(SIGINT, OuterHandler);
  {
    InterruptScope scope;
    EXPECT_FALSE(scope.requested());
    std::raise(SIGINT);  // would end the test process without the scope's handler
    EXPECT_TRUE(scope.requested());
    EXPECT_TRUE(scope.flag().load());
    EXPECT_EQ(g_outer_calls, 0);
  }
  std::raise(SIGINT);
  EXPECT_EQ(g_outer_calls, 1);
  {
    InterruptScope next;  // a new scope starts clear
    EXPECT_FALSE(next.requested());
    EXPECT_THROW(InterruptScope nested, std::logic_error);
  }
  std::signal(SIGINT, original);
}

TEST(InterruptScope, SigtermIsAnInterruptTooAsSlurmAndMpirunSendIt) {
  g_outer_calls = 0;
  auto original = std::signal(SIGTERM, OuterHandler);
  {
    InterruptScope scope;
    std::raise(SIGTERM);  // would end the test process without the scope's handler
    EXPECT_TRUE(scope.requested());
    EXPECT_EQ(g_outer_calls, 0);
  }
  std::raise(SIGTERM);
  EXPECT_EQ(g_outer_calls, 1);
  std::signal(SIGTERM, original);
}

}  // namespace
}  // namespace hmloco::app
