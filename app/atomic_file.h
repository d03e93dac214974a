// Whole-or-nothing text outputs: the text goes to PATH.tmp beside the target, is flushed, and is
// renamed over PATH only when complete, so a crash or a full disk never leaves half a file (and
// never destroys the previous one).
#pragma once

#include <string>

namespace hmloco::app {

// Throws std::runtime_error naming the file and the OS reason.
void WriteTextAtomically(const std::string& path, const std::string& text);

}  // namespace hmloco::app
