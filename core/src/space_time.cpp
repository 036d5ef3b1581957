// fieldstar: the space-time reference planner (see space_time.hpp).
#include "fieldstar/space_time.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace fieldstar {

namespace {
// Move 0 waits; 1-4 straight, 5-8 diagonal.
constexpr int kDx[9] = {0, 1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[9] = {0, 0, 0, 1, -1, 1, -1, 1, -1};

// Ticks a move of `length` cells takes at `speed` (at least one).
std::uint32_t ticksFor(double length, const SpaceTimeParams& p) {
  return std::uint32_t(std::max(1.0, std::ceil(length / (p.speed * p.dt) - 1e-9)));
}
}  // namespace

SpaceTimePlanner::SpaceTimePlanner(const OccupancyGrid& grid, const std::vector<MovingDisc>& discs)
    : Planner(grid, Algorithm::AStar), discs_(&discs) {}

bool SpaceTimePlanner::later(const Open& a, const Open& b) {
  if (a.f != b.f) return a.f > b.f;
  if (a.tick != b.tick) return a.tick < b.tick;  // among equal f the later arrival (nearer the goal) first
  return a.cell > b.cell;
}

std::uint64_t SpaceTimePlanner::heuristic(std::uint32_t cell) const {
  const auto w = std::uint32_t(width_);
  const std::uint64_t dx = std::uint64_t(std::abs(int(cell % w) - int(goal_ % w)));
  const std::uint64_t dy = std::uint64_t(std::abs(int(cell / w) - int(goal_ / w)));
  const std::uint64_t lo = std::min(dx, dy), hi = std::max(dx, dy);
  return moveTicks_[5] * lo + moveTicks_[1] * (hi - lo);
}

const std::vector<Vec2>& SpaceTimePlanner::discsAtTick(std::uint32_t tick) {
  // Filled in tick order as the search reaches them: at most ticks_ rows.
  while (positions_.size() <= tick) {
    const double t = double(params_.startTick + std::int64_t(lead_.size()) + std::int64_t(positions_.size())) * params_.dt;
    std::vector<Vec2> row;
    row.reserve(discs_->size());
    for (const MovingDisc& d : *discs_) row.push_back(movingDiscPosition(d, t));
    positions_.push_back(std::move(row));
  }
  return positions_[tick];
}

bool SpaceTimePlanner::safe(const Vec2& p, std::uint32_t tick) {
  const std::vector<Vec2>& at = discsAtTick(tick);
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double reach = (*discs_)[i].radius + params_.robotRadius + clearance_;
    if ((p - at[i]).squaredNorm() < reach * reach) return false;
  }
  return true;
}

void SpaceTimePlanner::start(const Query& query) {
  width_ = grid_->width();
  cells_ = std::uint32_t(grid_->cellCount());
  const Cell g = cellOf(query.goal), s = cellOf(query.start);
  goal_ = std::uint32_t(g.y) * std::uint32_t(width_) + std::uint32_t(g.x);
  for (int m = 0; m < 9; ++m) moveTicks_[m] = ticksFor(std::hypot(kDx[m], kDy[m]), params_);
  moveTicks_[0] = 1;
  // The way from the query's start point to its cell's centre, at full speed.
  origin_ = query.start;
  lead_.clear();
  const Vec2 centre = centreOf(s);
  const double gap = (centre - origin_).norm();
  if (gap > 0.0) {
    const std::uint32_t n = ticksFor(gap, params_);
    for (std::uint32_t k = 1; k <= n; ++k)
      lead_.push_back(origin_ + (centre - origin_) * std::min(1.0, k * params_.speed * params_.dt / gap));
  }
  const std::int64_t first = params_.startTick + std::int64_t(lead_.size());
  const std::int64_t span = params_.endTick - first + 1;
  ticks_ = std::uint32_t(std::clamp<std::int64_t>(span, 0, std::int64_t(UINT32_MAX / 2)));
  positions_.clear();
  kept_ = 0.0;
  second_ = false;
  if (span <= 0) return searchFailed("no time left before max-time");
  if (std::uint64_t(cells_) * ticks_ > params_.maxStates)
    return searchFailed("the space-time search would need " + std::to_string(std::uint64_t(cells_) * ticks_) +
                        " states (cells x ticks), more than " + std::to_string(params_.maxStates));
  beginSearch(params_.clearance);
}

void SpaceTimePlanner::beginSearch(double clearance) {
  clearance_ = clearance;
  from_.assign(std::size_t(cells_) * ticks_, 0);
  open_.clear();
  // The lead in: its ticks come before the state grid's first tick, so they are checked here.
  const double t0 = double(params_.startTick) * params_.dt;
  for (std::size_t k = 0; k < lead_.size(); ++k) {
    const double t = t0 + double(k + 1) * params_.dt;
    for (const MovingDisc& d : *discs_) {
      const double reach = d.radius + params_.robotRadius + clearance_;
      if ((lead_[k] - movingDiscPosition(d, t)).squaredNorm() < reach * reach) return;  // no state: this search fails
    }
  }
  const Cell s = cellOf(lead_.empty() ? origin_ : lead_.back());
  const auto cell = std::uint32_t(s.y) * std::uint32_t(width_) + std::uint32_t(s.x);
  from_[cell] = 1;
  open_.push_back(Open{heuristic(cell), 0, cell});
}

bool SpaceTimePlanner::tryMove(std::uint32_t cell, std::uint32_t tick, int move) {
  const int x = int(cell % std::uint32_t(width_)), y = int(cell / std::uint32_t(width_));
  const int nx = x + kDx[move], ny = y + kDy[move];
  const OccupancyGrid& grid = *grid_;
  if (grid.blocked(nx, ny)) return false;
  if (kDx[move] != 0 && kDy[move] != 0 && (grid.blocked(nx, y) || grid.blocked(x, ny))) return false;
  const std::uint32_t arrival = tick + moveTicks_[move];
  if (arrival >= ticks_) return false;
  const auto next = std::uint32_t(ny) * std::uint32_t(width_) + std::uint32_t(nx);
  std::uint8_t& seen = from_[std::size_t(arrival) * cells_ + next];
  if (seen != 0) return false;
  // Every tick of the move: at full speed along it, then at its end.
  const Vec2 a(x, y), b(nx, ny);
  const double length = (b - a).norm(), stepLength = params_.speed * params_.dt;
  for (std::uint32_t k = 1; k <= moveTicks_[move]; ++k) {
    const Vec2 p = length > 0.0 ? Vec2(a + (b - a) * std::min(1.0, k * stepLength / length)) : a;
    if (!safe(p, tick + k)) return false;
  }
  seen = std::uint8_t(1 + move);
  open_.push_back(Open{arrival + heuristic(next), arrival, next});
  std::push_heap(open_.begin(), open_.end(), later);
  return true;
}

void SpaceTimePlanner::advance(std::int64_t budget) {
  for (std::int64_t n = 0; n < budget; ++n) {
    if (open_.empty()) {
      if (!second_ && clearance_ > 0.0) {
        second_ = true;  // no trajectory keeps the clearance: is there one at all?
        beginSearch(0.0);
        continue;
      }
      return searchFailed("no collision-free trajectory reaches the goal before max-time");
    }
    std::pop_heap(open_.begin(), open_.end(), later);
    const Open top = open_.back();
    open_.pop_back();
    ++result_.expansions;
    if (top.cell == goal_) return reconstruct(top.cell, top.tick);
    if (sinkWantsHighVolume())
      emit(EventType::NodeExpanded, Vec2(top.cell % std::uint32_t(width_), top.cell / std::uint32_t(width_)));
    for (int m = 0; m < 9; ++m) tryMove(top.cell, top.tick, m);
  }
}

void SpaceTimePlanner::reconstruct(std::uint32_t cell, std::uint32_t tick) {
  // Back along the moves that reached each state (each lowers the tick: at most ticks_ steps).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> states{{cell, tick}};
  while (tick > 0) {
    const int move = from_[std::size_t(tick) * cells_ + cell] - 1;
    const int x = int(cell % std::uint32_t(width_)) - kDx[move], y = int(cell / std::uint32_t(width_)) - kDy[move];
    cell = std::uint32_t(y) * std::uint32_t(width_) + std::uint32_t(x);
    tick -= moveTicks_[move];
    states.emplace_back(cell, tick);
  }
  std::reverse(states.begin(), states.end());
  std::vector<Vec2>& path = result_.path;
  const double stepLength = params_.speed * params_.dt;
  path.assign(1, origin_);
  path.insert(path.end(), lead_.begin(), lead_.end());
  const auto w = std::uint32_t(width_);
  for (std::size_t i = 1; i < states.size(); ++i) {
    const Vec2 a(states[i - 1].first % w, states[i - 1].first / w), b(states[i].first % w, states[i].first / w);
    const std::uint32_t ticks = states[i].second - states[i - 1].second;
    const double length = (b - a).norm();
    for (std::uint32_t k = 1; k <= ticks; ++k)
      path.push_back(length > 0.0 ? Vec2(a + (b - a) * std::min(1.0, k * stepLength / length)) : a);
  }
  // Out to the goal point from its cell's centre (inside the cell: the demo's goals are centres).
  const Vec2 centre = path.back(), out = query_.goal - centre;
  const double gap = out.norm();
  if (gap > 0.0)
    for (std::uint32_t k = 1, n = ticksFor(gap, params_); k <= n; ++k)
      path.push_back(centre + out * std::min(1.0, k * stepLength / gap));
  kept_ = clearance_;
  result_.segments = {Segment{algorithm(), 0, int(path.size()) - 1}};
  finish(Status::Reached, second_ ? "goal reached; no trajectory keeps the clearance, this one keeps 0" : "goal reached");
}

void SpaceTimePlanner::searchFailed(const std::string& why) {
  open_.clear();
  from_.clear();
  from_.shrink_to_fit();
  finish(Status::NoPath, why);
}

}  // namespace fieldstar
