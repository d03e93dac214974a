// Runs `hmloco ARGS...` in-process through the real CLI (app/cli.h) and returns its exit code
// (RunHmloco) or its exit code and what it wrote to stderr (RunCapturing).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli.h"

namespace hmloco::app {

// `--set` arguments that make a training run tiny (4 envs, 1 thread, a 2-level map of `types`,
// 1 iteration of 8 steps in one minibatch): the app tests' policies, in well under a second.
inline std::vector<std::string> TinyTrainSets(const std::string& types = "[flat,rough]") {
  return {"--set", "env.num_envs=4",        "--set", "env.threads=1",
          "--set", "terrain.num_levels=2",  "--set", "terrain.types=" + types,
          "--set", "ppo.max_iterations=1",  "--set", "ppo.num_steps_per_env=8",
          "--set", "ppo.num_mini_batches=1"};
}

inline int RunHmloco(std::vector<std::string> args) {
  setenv("OMP_WAIT_POLICY", "passive", 0);  // RunCli would re-execute the process otherwise
  args.insert(args.begin(), "hmloco");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return RunCli(static_cast<int>(argv.size()), argv.data());
}

struct Outcome {
  int rc = 0;
  std::string err;  // stderr
};
inline Outcome RunCapturing(const std::vector<std::string>& args) {
  ::testing::internal::CaptureStderr();
  const int rc = RunHmloco(args);
  return {rc, ::testing::internal::GetCapturedStderr()};
}

}  // namespace hmloco::app
