// Runs `hmloco ARGS...` in-process through the real CLI (app/cli.h) and returns its exit code.
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli.h"

namespace hmloco::app {

inline int RunHmloco(std::vector<std::string> args) {
  setenv("OMP_WAIT_POLICY", "passive", 0);  // RunCli would re-execute the process otherwise
  args.insert(args.begin(), "hmloco");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return RunCli(static_cast<int>(argv.size()), argv.data());
}

}  // namespace hmloco::app
