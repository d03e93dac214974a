// The code version written into checkpoints: the project version and the git commit it was
// built from (generated at configure time into build/app/version.cc).
#pragma once

namespace hmloco::app {

const char* CodeVersion();

}  // namespace hmloco::app
