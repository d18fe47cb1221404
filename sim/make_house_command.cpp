#include <iostream>
#include <memory>

#include "commands.hpp"
#include "house_json.hpp"
#include "run_outputs.hpp"
#include "sceam/simulation/house_generator.hpp"

namespace sceam::sim {
namespace {

struct MakeHouseArguments {
  HouseOptions house;
  bool no_corridor = false;
  std::string out;
};

void RunMakeHouse(MakeHouseArguments arguments) {
  if (arguments.house.door_min_m > arguments.house.door_max_m) {
    std::cerr << "sceam-sim make-house: --door-min must not exceed --door-max\n";
    throw CLI::RuntimeError(2);
  }
  arguments.house.corridor = !arguments.no_corridor;
  const GeneratedHouse house = GenerateHouse(arguments.house);
  const std::string text = HouseToJson(house, arguments.house).dump(1) + "\n";
  if (arguments.out.empty() || arguments.out == "-") {
    std::cout << text;
    return;
  }
  const Result<Valid> written = WriteTextFile(arguments.out, text);
  if (!written) {
    std::cerr << "sceam-sim make-house: " << written.error().ToString() << "\n";
    throw CLI::RuntimeError(2);
  }
  std::cerr << arguments.out << ": " << house.rooms.size() << " rooms"
            << (house.corridor_room >= 0 ? " (corridor included)" : "") << ", "
            << house.doors.size() << " doors, " << house.pillars.size() << " pillars, footprint "
            << house.footprint.x() << " x " << house.footprint.y() << " m\n";
}

}  // namespace

void AddMakeHouseCommand(CLI::App& app) {
  auto arguments = std::make_shared<MakeHouseArguments>();
  CLI::App* command =
      app.add_subcommand("make-house", "Generate a synthetic house floor plan (JSON)");
  command->add_option("--rooms", arguments->house.rooms, "Rooms besides the corridor")
      ->check(CLI::Range(1, 60));
  command->add_option("--seed", arguments->house.seed, "Seed of the generator");
  command->add_option("--out", arguments->out, "Output file (default: stdout)");
  command->add_option("--pillars", arguments->house.pillars, "Up to this many pillars")
      ->check(CLI::Range(0, 100));
  command->add_flag("--no-corridor", arguments->no_corridor, "Rooms only, no corridor");
  command->add_option("--door-min", arguments->house.door_min_m, "Narrowest door in metres")
      ->check(CLI::Range(0.2, 3.0));
  command->add_option("--door-max", arguments->house.door_max_m, "Widest door in metres")
      ->check(CLI::Range(0.2, 3.0));
  command->callback([arguments] { RunMakeHouse(*arguments); });
}

}  // namespace sceam::sim
