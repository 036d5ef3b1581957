// fieldstar: every numeric planner parameter by name, in one table. The CLI makes its flags from
// it, scenario files and the demo's sliders use the same names, so a parameter exists once.
#pragma once

#include "fieldstar/fusion.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace fieldstar {

struct ParameterInfo {
  std::string_view name;         ///< "attractive-gain": CLI flag; JSON keys may use '_' for '-'
  std::string_view description;  ///< one line, for --help and tooltips
  std::string_view unit;         ///< "cells", "deg", "steps", "1", ...
  double minimum;                ///< inclusive valid range
  double maximum;
  bool integer;
  double (*get)(const PlannerConfig&);
  void (*set)(PlannerConfig&, double);
};

const std::vector<ParameterInfo>& parameterTable();
/// Looks a parameter up by name; '_' and '-' are interchangeable. nullptr when unknown.
const ParameterInfo* findParameter(std::string_view name);
/// Sets a parameter, refusing unknown names, NaN, infinities, out-of-range and non-integer values
/// for integer parameters with std::invalid_argument("parameter NAME: VALUE is ...").
void setParameter(PlannerConfig& config, std::string_view name, double value);

}  // namespace fieldstar
