// The hmloco command line: one CLI11 subcommand per file in app/commands/.
#pragma once

namespace hmloco::app {

int RunCli(int argc, char** argv);

}  // namespace hmloco::app
