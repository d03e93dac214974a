// MuJoCo's default error handler prints "Press Enter to exit" and waits on stdin, then exits:
// a batch job or a test would hang. Errors become C++ exceptions instead (caught by the CLI and
// reported with the message), and warnings go to the log.
#pragma once

namespace hmloco {

// Idempotent and thread-safe; called by BuildSceneModel before anything touches MuJoCo.
void InstallMujocoHandlers();

}  // namespace hmloco
