// fieldstar demo: the replay slider.
#include "replay.hpp"

#include <algorithm>
#include <limits>

namespace fieldstar::app {

namespace {
/// Counted work of a run: the timeline's iteration (APF steps + A* expansions).
std::int64_t progress(const PlanResult& r) { return r.iterations + r.expansions; }
/// Session steps while finishing its run [units]: as plan()'s, about a millisecond each.
constexpr std::int64_t kFinishStep = 1 << 14;
}  // namespace

std::int64_t Replay::iterations() const { return progress(session_.result()); }

std::int64_t Replay::iteration() const { return active() ? std::min(target_, iterations()) : iterations(); }

std::int64_t Replay::reached() const { return planner_ ? progress(planner_->result()) : iterations(); }

int Replay::eventRow() const {
  const auto& events = session_.result().events;
  const std::int64_t k = iteration();
  // Events come in iteration order: the last one at or before k.
  const auto after =
      std::upper_bound(events.begin(), events.end(), k, [](std::int64_t v, const Event& e) { return v < e.iteration; });
  return int(after - events.begin()) - 1;
}

void Replay::reset() {
  target_ = -1;
  planner_.reset();
  searchReplayed_ = false;
}

void Replay::scrub(std::int64_t k) {
  target_ = std::max<std::int64_t>(k, 0);
  if (session_.finished() && target_ >= iterations() && !searchReplayed_) reset();
}

void Replay::stop() {
  if (!active()) return;
  if (!searchReplayed_) {
    reset();
    return;
  }
  // The search area shows an earlier iteration: replay to the end (bounded per frame) to restore it.
  target_ = std::numeric_limits<std::int64_t>::max();
}

void Replay::seek(std::int64_t k) {
  scrub(k);
  work(std::numeric_limits<std::int64_t>::max() / 4);
}

void Replay::work(std::int64_t units) {
  if (!active()) return;
  std::int64_t left = units;
  // The final figures first: the session's run to its end. Each pass costs at least one unit.
  while (!session_.finished() && left > 0) {
    const std::int64_t before = iterations();
    session_.step(std::min(left, kFinishStep));
    left -= std::max<std::int64_t>(iterations() - before, 1);
  }
  if (!session_.finished()) return;
  const std::int64_t total = iterations();
  target_ = std::min(target_, total);
  if (target_ >= total && !searchReplayed_) {  // the end, and the search area is the live run's
    reset();
    return;
  }
  if (!planner_ || reached() > target_) {
    planner_ = makePlanner(session_.algorithm(), session_.world(), session_.config());
    planner_->setEventSink(this);
    searchArea_.runRestarted();  // the search area from nothing, as the replayed run paints it
    steps_.runRestarted();
    searchReplayed_ = true;
    planner_->reset(session_.query());
  }
  // step(b) does at most b units of counted work, so the run stops exactly at the target.
  while (left > 0 && !planner_->finished() && reached() < target_) {
    const std::int64_t before = reached();
    planner_->step(std::min(left, target_ - before));
    left -= std::max<std::int64_t>(reached() - before, 1);
  }
  if (target_ >= total && (reached() >= total || planner_->finished())) reset();  // at the end: the live run
}

void Replay::onEvent(const Event& event) {
  if (event.type == EventType::NodeExpanded) searchArea_.runEvent(event);
  else if (event.type == EventType::ApfStep) steps_.runEvent(event);
}

nlohmann::json Replay::toJson() const {
  nlohmann::json j = {{"active", active()},
                      {"iteration", iteration()},
                      {"iterations", iterations()},
                      {"reached", reached()},
                      {"event", eventRow()}};
  const PlanResult& shown = planner_ && active() ? planner_->result() : session_.result();
  j["path_points"] = shown.path.size();
  j["status"] = std::string(statusName(shown.status));
  if (!shown.path.empty()) j["path_end"] = {shown.path.back().x(), shown.path.back().y()};
  return j;
}

void Replay::draw(ItemRects& items) {
  const std::int64_t total = iterations();
  if (total <= 0) return;
  std::int64_t k = iteration();
  const std::int64_t zero = 0;
  if (ImGui::SliderScalar("Replay", ImGuiDataType_S64, &k, &zero, &total, "iteration %lld")) scrub(k);
  items.track("replay");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The run as it was at an iteration (APF steps + A* expansions): path, search area, markers");
  if (active()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("end")) stop();
    items.track("replay-end");
  }
}

void Replay::drawOnMap(const MapCanvas& canvas) const {
  if (!active() || !planner_) return;
  drawRun(canvas, *planner_, layers_);
}

}  // namespace fieldstar::app
