// An output must never be one of the command's inputs: `dataset --checkpoint P --out P` or
// `export-policy --out dir/./model.h5` would destroy the file being read. Compared by file
// identity (std::filesystem::equivalent: the same inode through links, "./" or ".."), not by
// string.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hmloco::app {

struct NamedPath {
  std::string flag;  // e.g. "--checkpoint"
  std::string path;  // empty: not given, skipped
};

// Throws std::runtime_error "<out>: <out.flag> is the same file as <input.flag> (<input.path>)"
// when `out` exists and is the same file as one of `inputs`.
void RequireDistinctFiles(const NamedPath& out, const std::vector<NamedPath>& inputs);

}  // namespace hmloco::app
