// fieldstar UI tests: compare mode.
#include "ui_harness.hpp"

TEST_CASE("compare mode runs every algorithm and fills the table", "[ui][compare]") {
  Harness h("scenario=case2&algo=hybrid&autoplay=0");
  h.click("compare");
  nlohmann::json s;
  for (int i = 0; i < 5000; ++i) {
    h.frames(1);
    s = h.state();
    if (s["compare"]["finished"] == true) break;
  }
  REQUIRE(s["compare"]["finished"] == true);
  const auto& rows = s["compare"]["rows"];
  REQUIRE(rows.size() == 10);
  std::map<std::string, std::string> status;
  std::map<std::string, double> length;
  for (const auto& row : rows) {
    status[row["id"].get<std::string>()] = row["status"].get<std::string>();
    length[row["id"].get<std::string>()] = row["length"].get<double>();
  }
  // The post-smoothed baselines beside the hybrid: JPS is as short as A*, smoothing shortens both.
  for (const char* id : {"astar-ps", "jps", "jps-ps"}) CHECK(status[id] == "reached");
  CHECK(length["jps"] == Approx(length["astar"]).epsilon(1e-9));
  CHECK(length["astar-ps"] < length["astar"]);
  CHECK(length["jps-ps"] < length["jps"]);
  CHECK(status["astar"] == "reached");
  CHECK(status["theta"] == "reached");
  CHECK(status["apf"] == "local_minimum");
  CHECK(status["hybrid"] == "reached");
  for (const auto& row : rows)
    for (const char* f : {"algo", "status", "length", "time_ms", "expansions"}) CHECK(row.contains(f));
}
