#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>

#include "app/cli.h"
#include "policy/nn/hdf5_error.h"

int main(int argc, char** argv) {
  const int code = hmloco::app::RunCli(argc, argv);
  if (hmloco::nn::Hdf5FileAbandoned()) {
    // HDF5's at-exit teardown would crash on the file it could not close (hdf5_error.h); the
    // error is already reported and every other output is closed.
    spdlog::shutdown();
    std::fflush(nullptr);
    std::_Exit(code != 0 ? code : 1);
  }
  return code;
}
