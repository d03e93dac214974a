#include "tests/test_support.h"

#include <gtest/gtest.h>

namespace hmloco::testing {

std::string RepoPath(const std::string& relative) {
  return std::string(HMLOCO_SOURCE_DIR) + "/" + relative;
}

mjModel* LoadTestModel(const std::string& relative) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(RepoPath(relative).c_str(), nullptr, error, sizeof(error));
  if (!m) ADD_FAILURE() << "cannot load " << relative << ": " << error;
  return m;
}

int CountWarnings(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

}  // namespace hmloco::testing
