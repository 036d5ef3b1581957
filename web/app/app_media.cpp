// fieldstar demo: the App's replay (replay.hpp), its SVG figure (the CLI's, fieldstar/io/svg.hpp)
// and the files dropped on it (dropped_file.hpp).
#include "app.hpp"
#include "dropped_file.hpp"

#include "fieldstar/io/files.hpp"
#include "fieldstar/io/svg.hpp"

#include <algorithm>
#include <limits>

namespace fieldstar::app {

std::string App::svgFigure() const {
  const Scene& scene = session_.scene();
  const World& world = session_.world();
  const PlanResult& r = session_.result();
  const io::RunInfo info = runInfoOf(scene, session_.algorithm());
  // The search area of the run so far: the same planner again up to the same work.
  const auto again = makePlanner(session_.algorithm(), world, scene.config);
  const io::SvgScene figure =
      io::planFigure(world, info, session_.query(), r, io::searchAreaOf(*again, session_.query(), r.iterations + r.expansions));
  return io::renderSvg(figure);
}

std::string App::replayJson(std::int64_t k) {
  replay_.seek(k < 0 ? std::numeric_limits<std::int64_t>::max() : k);
  keepReplayAndCompareApart();
  timeline_.setReplay(replay_.active() ? replay_.eventRow() : -1, replay_.active() ? replay_.iteration() : -1);
  return stateJson();
}

bool App::loadFile(const std::string& name, std::string_view bytes) {
  try {
    session_.setScene(sceneFromFile(name, bytes));
    session_.setPlaying(true);
    return true;
  } catch (const std::exception& e) {
    notices_.add("could not load " + name + ": " + e.what());
    return false;
  }
}

void App::onDropFile(const char* path) {
  if (path == nullptr) return;
  const std::string file(path);
  const std::string name = file.substr(file.find_last_of("/\\") + 1);
  try {
    loadFile(name, io::readFile(file, pageReadLimits().maxFileBytes));
  } catch (const std::exception& e) {
    notices_.add("could not load " + name + ": " + e.what());
  }
}

}  // namespace fieldstar::app
