// fieldstar: every planner parameter by name, in one table (after OMPL's ParamSet): its kind,
// range, default and unit. The CLI makes its flags from it, scenario files, the page's URL and
// JS API and the demo's sliders use the same names, and validate() checks against it, so a
// parameter and its range exist once.
#pragma once

#include "fieldstar/config.hpp"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fieldstar {

enum class ParameterKind : std::uint8_t {
  Number,   ///< a finite double in [minimum, maximum]
  Integer,  ///< a whole number in [minimum, maximum]
  Bool,     ///< "true" / "false" (numerically 1 / 0)
  Choice,   ///< one of `choices` (numerically its index)
};
/// "number", "integer", "bool", "choice".
std::string_view parameterKindName(ParameterKind kind);

/// Which definition struct of PlannerConfig a parameter lives in.
enum class ParameterGroup : std::uint8_t {
  Fusion,
  AStar,
  Field,
  Apf,
  ModifiedApf,
  ModifiedAStar,
  Footprint,
  Costs,
  Shorten,
  Prediction
};

struct ParameterInfo {
  std::string_view name;         ///< "attractive-gain": CLI flag; JSON and URL keys may use '_' for '-'
  std::string_view description;  ///< one line, for --help and tooltips
  std::string_view unit;         ///< "cells", "deg", "steps", "1", ...
  ParameterKind kind;
  ParameterGroup group;
  double minimum;  ///< inclusive valid range (Bool: 0..1, Choice: 0..choices-1)
  double maximum;
  std::vector<std::string_view> choices;  ///< Choice: the value names, by index
  double (*get)(const PlannerConfig&);    ///< the value as a number (Bool 0/1, Choice the index)
  void (*set)(PlannerConfig&, double);    ///< unchecked; use setParameter()
  /// Non-empty for a parameter that has no effect any more: why, for the one-line notice the
  /// CLI prints when it is given (it is still accepted and validated); the demo shows no control.
  std::string_view deprecation = {};

  /// The default (from defaultPlannerConfig()).
  double defaultValue() const;
  /// The value as it is written on a command line or in JSON: "2000", "8", "octile", "true".
  std::string text(const PlannerConfig& config) const;
  /// Text of a numeric value of this parameter (as text() would print it).
  std::string format(double value) const;
  /// "[cells; 0.001 to 100; default 1]" style summary for --help and tooltips.
  std::string summary() const;
};

/// The rows in the order they are applied (mode first: paper mode also sets other parameters,
/// which a later row may override).
const std::vector<ParameterInfo>& parameterTable();
/// Looks a parameter up by name; '_' and '-' are interchangeable. nullptr when unknown.
const ParameterInfo* findParameter(std::string_view name);

/// Sets a parameter from a number (Bool 0/1, Choice index), refusing unknown names, NaN,
/// infinities, values outside the range and non-integers for Integer, Bool and Choice, with
/// std::invalid_argument("parameter NAME: VALUE is ...").
void setParameter(PlannerConfig& config, std::string_view name, double value);
/// Sets a parameter from its text form: a number for Number and Integer, "true"/"false" (or 1/0)
/// for Bool, a choice name for Choice. Same errors as setParameter, quoting the text.
void setParameterText(PlannerConfig& config, std::string_view name, std::string_view text);
/// Applies several name/text settings in table order (so "mode" comes first whatever the order
/// given); the first bad one throws. Names may repeat: the last value wins.
void setParametersText(PlannerConfig& config, const std::vector<std::pair<std::string, std::string>>& settings);

/// Throws std::invalid_argument for the first parameter of `group` that is outside its range in
/// `config`, or that breaks a rule between two parameters (minimum-distance < influence).
void validateGroup(const PlannerConfig& config, ParameterGroup group);

}  // namespace fieldstar
