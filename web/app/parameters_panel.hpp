// fieldstar demo: the "Parameters" section: a control for every row of fieldstar::parameterTable()
// (a slider for numbers and integers, a checkbox for booleans, a combo for choices; the mode is
// chosen with the algorithm), checked with validate() before the session re-plans.
#pragma once

#include "notices.hpp"
#include "session.hpp"
#include "ui.hpp"

namespace fieldstar::app {

class ParametersPanel {
 public:
  ParametersPanel(Session& session, Notices& notices) : session_(session), notices_(notices) {}
  void draw(ItemRects& items);

 private:
  Session& session_;
  Notices& notices_;
};

}  // namespace fieldstar::app
