// rattle_validate_scenario FILE [--json]: checks a scenario file against the schema.
// Exit 0 when valid (with --json, prints it with defaults filled in), 2 when not (message names the key).
#include <cstring>
#include <iostream>

#include "rattle_core/scenario.h"
#include "rattle_core/scenario_json.h"

int main(int argc, char** argv) {
  const char* path = nullptr;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      json = true;
    } else if (!path) {
      path = argv[i];
    } else {
      path = nullptr;
      break;
    }
  }
  if (!path) {
    std::cerr << "usage: rattle_validate_scenario FILE [--json]\n";
    return 2;
  }
  try {
    const rattle::Scenario s = rattle::LoadScenarioFile(path);
    if (json) {
      std::cout << rattle::ScenarioToJson(s);
    } else {
      std::cout << path << ": ok (scenario '" << s.name << "', " << s.obstacles.size() << " obstacles, "
                << s.events.size() << " events)\n";
    }
  } catch (const rattle::ScenarioError& e) {
    std::cerr << "error: " << path << ": " << e.what() << "\n";
    return 2;
  }
  return 0;
}
