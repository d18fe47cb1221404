#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "sceam/common/allocator_tuning.hpp"

int main(int argc, char** argv) {
  sceam::TuneAllocatorForLargeBuffers();
  CLI::App app{"sceam-sim: explore floor plans and laser logs with the sceam pipeline"};
  app.require_subcommand(1);
  sceam::sim::AddViewpointsCommand(app);
  sceam::sim::AddReplayCommand(app);
  sceam::sim::AddRunCommand(app);
  sceam::sim::AddBenchCommand(app);
  sceam::sim::AddMakeHouseCommand(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
