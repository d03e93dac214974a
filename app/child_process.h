// Running another program (the hmloco binary itself, for sweeps and the kill tests) with its
// stdout and stderr appended to a log file.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hmloco::app {

// Starts `binary ARGS...` (posix_spawn, this process's environment); returns its pid, or -1 when
// it could not be started.
pid_t StartProcess(const std::string& binary, const std::vector<std::string>& args,
                   const std::filesystem::path& log);
// Waits for `pid`; returns its exit status, 128 + signal when a signal ended it, 127 for pid -1.
int WaitProcess(pid_t pid);

}  // namespace hmloco::app
