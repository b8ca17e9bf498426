// renderer/cli/main.cpp — the md3render executable: hands argv to the command dispatcher.
#include "renderer/cli/commands.h"

int main(int argc, char** argv) { return md3r::cli::run(argc, argv); }
