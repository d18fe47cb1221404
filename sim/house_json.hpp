#pragma once

// Generated houses on disk: the reference generator's JSON (`outer`, `holes`, and `meta`
// with the room boxes that score "rooms visited"), which every floor-plan reader of core
// accepts, and the room boxes read back from any plan JSON that carries them.

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "sceam/simulation/house_generator.hpp"

namespace sceam::sim {

nlohmann::json HouseToJson(const GeneratedHouse& house, const HouseOptions& options);

// `meta.rooms` as [x_min, y_min, x_max, y_max] boxes; none when the text is not JSON or
// has no such list.
std::optional<std::vector<BoundingBox>> MetaRoomBoxes(std::string_view plan_json);

}  // namespace sceam::sim
