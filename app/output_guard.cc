#include "app/output_guard.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace hmloco::app {

void RequireDistinctFiles(const NamedPath& out, const std::vector<NamedPath>& inputs) {
  namespace fs = std::filesystem;
  if (out.path.empty()) return;
  for (const NamedPath& input : inputs) {
    if (input.path.empty()) continue;
    std::error_code ec;  // a file that does not exist yet is not the same as any input
    if (fs::equivalent(out.path, input.path, ec) && !ec) {
      throw std::runtime_error(out.path + ": " + out.flag + " is the same file as " + input.flag +
                               " (" + input.path + "); write the output elsewhere");
    }
  }
}

}  // namespace hmloco::app
