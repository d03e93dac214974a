#include "app/cli.h"

int main(int argc, char** argv) { return hmloco::app::RunCli(argc, argv); }
