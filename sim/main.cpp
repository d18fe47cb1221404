#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"sceam-sim: the sceam simulator and command-line tools"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
