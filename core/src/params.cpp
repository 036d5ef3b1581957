// fieldstar: the parameter table.
#include "fieldstar/params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fieldstar {

namespace {
#define FS_PARAM(NAME, DESC, UNIT, LO, HI, INT, FIELD)                                   \
  ParameterInfo {                                                                        \
    NAME, DESC, UNIT, LO, HI, INT, [](const PlannerConfig& c) { return double(c.FIELD); }, \
        [](PlannerConfig& c, double v) { c.FIELD = static_cast<decltype(c.FIELD)>(v); }  \
  }

std::string formatNumber(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}
}  // namespace

const std::vector<ParameterInfo>& parameterTable() {
  static const std::vector<ParameterInfo> table = {
      FS_PARAM("attractive-gain", "attractive gain xi", "1/cell^2", 1e-9, 1e9, false, field.attractiveGain),
      FS_PARAM("attractive-distance", "d*: attractive potential quadratic within, conic beyond", "cells", 1e-6, 1e9,
               false, field.attractiveDistance),
      FS_PARAM("repulsive-gain", "repulsive gain eta", "cell^2", 0.0, 1e12, false, field.repulsiveGain),
      FS_PARAM("influence", "rho0: obstacles further away do not repel", "cells", 1e-3, 1e6, false,
               field.influenceDistance),
      FS_PARAM("minimum-distance", "rho is clamped to at least this", "cells", 1e-6, 1e3, false, field.minimumDistance),
      FS_PARAM("step", "APF step length", "cells", 1e-3, 100.0, false, apf.stepLength),
      FS_PARAM("max-iterations", "APF iteration bound per run", "steps", 1, 1e9, true, apf.maxIterations),
      FS_PARAM("goal-tolerance", "APF reaches the goal within this distance", "cells", 1e-6, 1e6, false,
               apf.goalTolerance),
      FS_PARAM("stall-iterations", "traditional APF: steps without a new best potential = local minimum", "steps", 1,
               1e9, true, apf.stallIterations),
      FS_PARAM("oscillation-angle", "Algorithm 1: angles below this are oscillation", "deg", 0.0, 180.0, false,
               modifiedApf.oscillationAngleDeg),
      FS_PARAM("local-minimum-radius", "distance of the 8 probe points of the local-minimum test", "cells", 1e-3,
               100.0, false, modifiedApf.localMinimumProbeRadius),
      FS_PARAM("local-minimum-ratio", "force cancellation ratio below which a point is a local minimum", "1", 0.0,
               1.0, false, modifiedApf.localMinimumRatio),
      FS_PARAM("modified-stall-iterations", "modified APF (robust): steps without progress = local minimum; 0 off",
               "steps", 0, 1e9, true, modifiedApf.stallIterations),
      FS_PARAM("max-expansions", "A* expansion bound", "expansions", 1, 4e9, true, astar.maxExpansions),
      FS_PARAM("heuristic-weight", "A* heuristic weight (1 = optimal)", "1", 1.0, 100.0, false, astar.heuristicWeight),
      FS_PARAM("border-score", "Algorithm 2: direction-matrix score that counts as toward the goal (2 or 3)", "1", 2,
               3, true, modifiedAStar.borderMinScore),
      FS_PARAM("border-min-distance", "route points closer to the minimum are never border points", "cells", 0.0,
               1e6, false, modifiedAStar.minBorderDistance),
      FS_PARAM("repulsive-gain-factor", "repulsive gain multiplier while re-planning a stretch", "1", 1e-6, 1.0, false,
               fusion.repulsiveGainFactor),
      FS_PARAM("max-handoffs", "fusion manager: bound on APF -> A* handoffs", "handoffs", 1, 1e6, true,
               fusion.maxHandoffs),
      FS_PARAM("max-border-probes", "robust: border candidates tried per minimum", "probes", 1, 1e6, true,
               fusion.maxBorderProbes),
      FS_PARAM("border-probe-skip", "robust: route points skipped after a rejected candidate", "points", 0, 1e6, true,
               fusion.borderProbeSkip),
      FS_PARAM("minimum-merge-radius", "two local minima closer than this are the same", "cells", 0.0, 1e6, false,
               fusion.minimumMergeRadius),
      FS_PARAM("minimum-progress", "robust: a new minimum must be this much closer to the goal", "cells", 0.0, 1e6,
               false, fusion.minimumProgress),
  };
  return table;
}
#undef FS_PARAM

const ParameterInfo* findParameter(std::string_view name) {
  std::string key(name);
  for (char& ch : key)
    if (ch == '_') ch = '-';
  for (const ParameterInfo& p : parameterTable())
    if (p.name == key) return &p;
  return nullptr;
}

void setParameter(PlannerConfig& config, std::string_view name, double value) {
  const ParameterInfo* p = findParameter(name);
  if (p == nullptr) throw std::invalid_argument("unknown parameter '" + std::string(name) + "'");
  const std::string label = "parameter " + std::string(p->name) + ": " + formatNumber(value);
  if (!std::isfinite(value)) throw std::invalid_argument(label + " is not a finite number");
  if (value < p->minimum || value > p->maximum)
    throw std::invalid_argument(label + " is outside [" + formatNumber(p->minimum) + ", " + formatNumber(p->maximum) +
                                "]");
  if (p->integer && value != std::floor(value)) throw std::invalid_argument(label + " must be an integer");
  p->set(config, value);
}

}  // namespace fieldstar
