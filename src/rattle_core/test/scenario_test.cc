// Scenario loader and validator: the shipped scenarios load; every file in data/bad_scenarios fails
// with the key named on its "# expect:" line; the command-line validator exits 2 on each.
#include "rattle_core/scenario.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "rattle_core/scenario_json.h"

namespace rattle {
namespace {

std::vector<std::string> YamlFiles(const std::string& dir) {
  std::vector<std::string> files;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* ent = readdir(d)) {
      const std::string name = ent->d_name;
      if (name.size() > 5 && name.substr(name.size() - 5) == ".yaml") files.push_back(dir + "/" + name);
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string ExpectedKey(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  return first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : "";
}

int RunValidator(const std::string& path) {
  const std::string cmd = std::string(RATTLE_VALIDATE_BIN) + " '" + path + "' > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Scenario, MinimalScenarioTakesDefaultsAndSortsEvents) {
  const Scenario s = ParseScenario(R"(
name: minimal
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
events:
  - {t: 20, type: attach_payload, mass: 4.0, inertia: [0.05, 0.05, 0.05]}
  - {t: 5, type: add_obstacle, obstacle: {name: astronaut, center: [10.6, -8.3, 4.8], semi_axes: [0.2, 0.2, 0.4]}}
  - {t: 30, type: remove_obstacle, name: astronaut}
)");
  EXPECT_DOUBLE_EQ(s.duration_limit, 400.0);
  EXPECT_DOUBLE_EQ(s.robot.radius, 0.25);
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<rattle::AddObstacleEvent>(s.events[0].action));
  EXPECT_TRUE(std::holds_alternative<rattle::AttachPayloadEvent>(s.events[1].action));
  ASSERT_TRUE(std::holds_alternative<rattle::RemoveObstacleEvent>(s.events[2].action));
  EXPECT_EQ(std::get<rattle::RemoveObstacleEvent>(s.events[2].action).name, "astronaut");
  EXPECT_NE(ScenarioToJson(s).find("\"astronaut\""), std::string::npos);
  // An event's obstacle is perceived by default (the robot sees it appear), the module's own are not.
  EXPECT_TRUE(std::get<rattle::AddObstacleEvent>(s.events[0].action).obstacle.perceived);
  const Scenario t = ParseScenario(R"(
name: perceived
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
obstacles:
  - {name: rack, center: [10.6, -8.9, 4.8], semi_axes: [0.2, 0.1, 0.5]}
  - {name: bag, center: [10.9, -8.9, 4.8], semi_axes: [0.1, 0.1, 0.1], perceived: true}
events:
  - {t: 5, type: add_obstacle, obstacle: {name: box, center: [10.6, -8.3, 4.8], semi_axes: [0.2, 0.2, 0.2], perceived: false}}
)");
  EXPECT_FALSE(t.obstacles[0].perceived);
  EXPECT_TRUE(t.obstacles[1].perceived);
  EXPECT_FALSE(std::get<rattle::AddObstacleEvent>(t.events[0].action).obstacle.perceived);
  EXPECT_NE(ScenarioToJson(t).find("\"perceived\": true"), std::string::npos);
}

TEST(Scenario, EveryMalformedFileFailsNamingItsKey) {
  const auto files = YamlFiles(std::string(RATTLE_CORE_TEST_DATA) + "/bad_scenarios");
  ASSERT_GE(files.size(), 10u);
  for (const auto& f : files) {
    const std::string key = ExpectedKey(f);
    ASSERT_FALSE(key.empty()) << f << " has no '# expect:' line";
    try {
      LoadScenarioFile(f);
      ADD_FAILURE() << f << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), key) << f << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    EXPECT_EQ(RunValidator(f), 2) << f;
  }
}

TEST(Scenario, MissingFileIsAnError) {
  EXPECT_THROW(LoadScenarioFile("/nonexistent/scenario.yaml"), ScenarioError);
  EXPECT_EQ(RunValidator("/nonexistent/scenario.yaml"), 2);
}

TEST(Scenario, InertiaFeasibility) {
  EXPECT_TRUE(InertiaFeasible({0.15, 0.14, 0.16}));
  EXPECT_TRUE(InertiaFeasible({1, 1, 2}));  // flat plate limit
  EXPECT_FALSE(InertiaFeasible({1, 1, 2.01}));
  EXPECT_FALSE(InertiaFeasible({0, 1, 1}));
  EXPECT_FALSE(InertiaFeasible({-1, 1, 1}));
}

}  // namespace
}  // namespace rattle
