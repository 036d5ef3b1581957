// Plans Case II with the installed library; exit 0 only if the hybrid reaches the goal.
#include <fieldstar/assets.hpp>
#include <fieldstar/fieldstar.hpp>

#include <cstdio>

int main() {
  const fieldstar::io::Scenario s = fieldstar::assets::loadScenario("case2");
  fieldstar::World world(s.grid, s.config.field);
  fieldstar::FusionPlanner hybrid(world.grid(), world.distance(), s.config);
  const auto& r = hybrid.plan({fieldstar::centreOf(s.start), fieldstar::centreOf(s.goal)});
  std::printf("consumer: %s, length %.1f, %d local minima\n", std::string(fieldstar::statusName(r.status)).c_str(),
              r.length, r.localMinimumCount());
  return r.status == fieldstar::Status::Reached ? 0 : 1;
}
