// Shared test helpers: repository paths, small models, and a guard that fails a test on any
// MuJoCo warning.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace hmloco::testing {

// Absolute path of a repository file ("assets/g1/g1.xml", "tests/data/x.xml").
std::string RepoPath(const std::string& relative);

// Loads an MJCF from the repository; fails the test (ADD_FAILURE) and returns null on error.
mjModel* LoadTestModel(const std::string& relative);

// Number of MuJoCo warnings (all kinds) recorded in d.
int CountWarnings(const mjData* d);

}  // namespace hmloco::testing
