#pragma once
// Scenario -> JSON text with every default filled in, for tools outside C++ (the `rattle` command).

#include <string>

#include "rattle_core/scenario.h"

namespace rattle {

// The scenario as one JSON object, keys as in the YAML schema.
std::string ScenarioToJson(const Scenario& scenario);

}  // namespace rattle
