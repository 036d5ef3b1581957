// fieldstar demo: the parameters section.
#include "parameters_panel.hpp"

#include <algorithm>
#include <cmath>

namespace fieldstar::app {

void ParametersPanel::draw(ItemRects& items) {
  PlannerConfig c = session_.config();
  bool changed = false;
  ImGui::PushID("params");
  const PlannerConfig defaults = defaultPlannerConfig();
  for (const ParameterInfo& p : parameterTable()) {
    if (p.name == "mode") continue;        // chosen with the algorithm ("hybrid (paper)")
    if (!p.deprecation.empty()) continue;  // no effect: accepted from URLs and files, no control
    const std::string name(p.name);
    const double v = p.get(c);
    if (p.kind == ParameterKind::Choice || p.kind == ParameterKind::Bool) {
      bool edit = false;
      double edited = v;
      if (p.kind == ParameterKind::Bool) {
        bool on = v != 0.0;
        edit = ImGui::Checkbox(name.c_str(), &on);
        edited = on ? 1.0 : 0.0;
      } else {
        int index = int(v);
        std::string list;
        for (std::string_view choice : p.choices) list.append(choice).push_back('\0');
        edit = ImGui::Combo(name.c_str(), &index, list.c_str());
        edited = double(index);
      }
      if (edit) {
        setParameter(c, p.name, edited);
        changed = true;
      }
      items.track("param:" + name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(p.description).c_str());
      continue;
    }
    // A slider over the range, or over two decades around the value when the range is huge.
    const double d = p.get(defaults);
    double lo = p.minimum, hi = p.maximum;
    if (hi - lo > 1e4) {
      const double centre = std::max({std::abs(v), std::abs(d), 1e-3});
      lo = std::max(lo, lo <= 0.0 ? 0.0 : centre / 100.0);
      hi = std::min(hi, std::max(centre * 100.0, lo + 1.0));
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    const bool logarithmic = lo >= 0.0 && hi / std::max(lo, 1e-9) > 50.0;
    double edited = v;
    if (ImGui::SliderScalar(name.c_str(), ImGuiDataType_Double, &edited, &lo, &hi,
                            p.kind == ParameterKind::Integer ? "%.0f" : "%.4g",
                            logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None)) {
      if (p.kind == ParameterKind::Integer) edited = std::round(edited);
      try {
        setParameter(c, p.name, edited);
        changed = true;
      } catch (const std::exception& e) {
        notices_.add(e.what());
      }
    }
    items.track("param:" + name);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s [%s]\nrange %g .. %g (ctrl+click to type)", std::string(p.description).c_str(),
                        std::string(p.unit).c_str(), p.minimum, p.maximum);
  }
  if (ImGui::Button("Scenario defaults")) {
    c = session_.baseConfig();
    changed = true;
  }
  items.track("param-defaults");
  ImGui::PopID();
  if (!changed) return;
  try {
    validate(c);
  } catch (const std::exception& e) {
    notices_.add(e.what());
    return;
  }
  session_.setConfig(c);
}

}  // namespace fieldstar::app
