// Plans Case II with the installed library; exit 0 only if the hybrid reaches the goal and the
// run's JSON (fieldstar::io, whose nlohmann-json interface comes with the package) says so.
#include <fieldstar/assets.hpp>
#include <fieldstar/fieldstar.hpp>
#include <fieldstar/io/run_json.hpp>

#include <cstdio>

int main() {
  const fieldstar::io::Scenario s = fieldstar::assets::loadScenario("case2");
  fieldstar::World world(s.grid, s.config.field);
  fieldstar::FusionPlanner hybrid(world.grid(), world.distance(), s.config);
  const auto& r = hybrid.plan({fieldstar::centreOf(s.start), fieldstar::centreOf(s.goal)});
  const auto json = fieldstar::io::resultJson(r, {false, false});
  std::printf("consumer: %s, length %.1f, %d local minima; JSON %s\n", std::string(fieldstar::statusName(r.status)).c_str(),
              r.length, r.localMinimumCount(), json.dump().c_str());
  return r.status == fieldstar::Status::Reached && json["status"] == "reached" ? 0 : 1;
}
