// fieldstar UI tests: Save SVG, touch and dropped files.
#include "ui_harness.hpp"

namespace {
/// A synthetic SDL finger event at screen point `p` of the 1280 x 800 harness window.
void finger(Uint32 type, SDL_FingerID id, ImVec2 p) {
  SDL_Event e{};
  e.type = type;
  e.tfinger.touchId = 1;
  e.tfinger.fingerId = id;
  e.tfinger.x = p.x / 1280.0f;
  e.tfinger.y = p.y / 800.0f;
  SDL_PushEvent(&e);
}
}  // namespace

TEST_CASE("Save SVG hands over the CLI's figure of the run", "[ui][export]") {
  Harness h("scenario=case2&algo=hybrid&speed=max");
  std::string kind, text;
  h.app().setExportHandler([&](const std::string& k, const std::string& t) {
    kind = k;
    text = t;
  });
  REQUIRE(h.runToEnd());
  h.click("save-svg");
  CHECK(kind == "svg");
  CHECK(h.app().lastExport() == "svg");
  REQUIRE(text.rfind("<?xml", 0) == 0);
  CHECK(text.find("case2: hybrid (robust mode), reached") != std::string::npos);
  CHECK(text.find("data:image/png;base64,") != std::string::npos);
#ifdef FIELDSTAR_CLI_PATH
  // The same bytes as `fieldstar plan --format svg` but for the measured time in the subtitle.
  const std::string cli = fscli::run("plan --scenario case2 --algo hybrid --format svg").out;
  auto withoutTime = [](std::string svg) {  // the subtitle is in the <desc> and in a <text>
    int found = 0;
    for (std::size_t at = svg.find(" APF steps, "); at != std::string::npos; at = svg.find(" APF steps, ", at + 1)) {
      const std::size_t ms = svg.find(" ms;", at);
      if (ms == std::string::npos) break;
      svg.erase(at, ms - at);
      ++found;
    }
    CHECK(found == 2);
    return svg;
  };
  CHECK(withoutTime(text) == withoutTime(cli));
#endif
}

TEST_CASE("touch: one finger drags the goal or pans (once), two fingers pinch-zoom", "[ui][touch]") {
  Harness h("scenario=case1&algo=astar&speed=max");
  REQUIRE(h.runToEnd());
  const fieldstar::Cell goal = h.app().scene().goal;
  const fieldstar::Cell target{goal.x - 40, goal.y + 30};
  REQUIRE(h.app().world().grid().free(target));
  const ImVec2 from = h.app().view().toScreen(fieldstar::centreOf(goal));
  const ImVec2 to = h.app().view().toScreen(fieldstar::centreOf(target));
  h.moveTo(from.x, from.y);  // the mouse over the map, not over a control
  h.frames(1);
  finger(SDL_FINGERDOWN, 7, from);
  h.frames(1);
  CHECK(h.state()["touch"]["gesture"] == "goal");
  for (int i = 1; i <= 4; ++i) {
    finger(SDL_FINGERMOTION, 7, ImVec2(from.x + (to.x - from.x) * float(i) / 4, from.y + (to.y - from.y) * float(i) / 4));
    h.frames(1);
  }
  finger(SDL_FINGERUP, 7, to);
  h.frames(1);
  CHECK(std::abs(h.app().scene().goal.x - target.x) <= 1);
  CHECK(std::abs(h.app().scene().goal.y - target.y) <= 1);
  REQUIRE(h.runToEnd());

  // One finger on free map: a pan by exactly the finger's way.
  const App::Rect area{h.state()["view"]["map_area"][0], h.state()["view"]["map_area"][1], h.state()["view"]["map_area"][2],
                       h.state()["view"]["map_area"][3]};
  const ImVec2 p(area.cx(), area.cy());
  REQUIRE(h.state()["touch"]["gesture"] == "none");
  const ImVec2 origin = h.app().view().origin;
  finger(SDL_FINGERDOWN, 8, p);
  h.frames(1);
  CHECK(h.state()["touch"]["gesture"] == "pan");
  finger(SDL_FINGERMOTION, 8, ImVec2(p.x + 20, p.y + 10));
  h.frames(1);
  finger(SDL_FINGERMOTION, 8, ImVec2(p.x + 40, p.y + 25));
  h.frames(1);
  finger(SDL_FINGERUP, 8, ImVec2(p.x + 40, p.y + 25));
  h.frames(1);
  CHECK(h.app().view().origin.x == Approx(origin.x + 40).margin(0.01));
  CHECK(h.app().view().origin.y == Approx(origin.y + 25).margin(0.01));

  // SDL's mouse events made from a finger (SDL_TOUCH_MOUSEID) do not move the map a second time.
  const ImVec2 origin2 = h.app().view().origin;
  SDL_Event e{};
  e.type = SDL_MOUSEBUTTONDOWN;
  e.button.which = SDL_TOUCH_MOUSEID;
  e.button.button = SDL_BUTTON_LEFT;
  e.button.state = SDL_PRESSED;
  e.button.x = int(p.x);
  e.button.y = int(p.y);
  SDL_PushEvent(&e);
  SDL_Event m{};
  m.type = SDL_MOUSEMOTION;
  m.motion.which = SDL_TOUCH_MOUSEID;
  m.motion.state = SDL_BUTTON_LMASK;
  m.motion.x = int(p.x) + 30;
  m.motion.y = int(p.y) + 30;
  SDL_PushEvent(&m);
  h.frames(1);
  e.type = SDL_MOUSEBUTTONUP;
  e.button.state = SDL_RELEASED;
  SDL_PushEvent(&e);
  h.frames(1);
  CHECK(h.app().view().origin.x == origin2.x);
  CHECK(h.app().view().origin.y == origin2.y);

  // Two fingers 100 px apart spreading to 200 px: twice the scale, the point between them stays.
  const float scale = h.app().view().scale;
  const Vec2 under = h.app().view().toCell(p);
  finger(SDL_FINGERDOWN, 9, ImVec2(p.x - 50, p.y));
  h.frames(1);
  finger(SDL_FINGERDOWN, 10, ImVec2(p.x + 50, p.y));
  h.frames(1);
  CHECK(h.state()["touch"]["gesture"] == "pinch");
  for (int i = 1; i <= 5; ++i) {
    finger(SDL_FINGERMOTION, 9, ImVec2(p.x - 50 - 10.0f * float(i), p.y));
    finger(SDL_FINGERMOTION, 10, ImVec2(p.x + 50 + 10.0f * float(i), p.y));
    h.frames(1);
  }
  finger(SDL_FINGERUP, 9, ImVec2(p.x - 100, p.y));
  finger(SDL_FINGERUP, 10, ImVec2(p.x + 100, p.y));
  h.frames(1);
  CHECK(h.app().view().scale == Approx(2.0f * scale).epsilon(1e-3));
  const Vec2 still = h.app().view().toCell(p);
  CHECK((still - under).norm() < 0.05);
  CHECK(h.state()["touch"]["pinches"] == 1);
  CHECK(h.app().scene().goal.x == h.state()["goal"][0].get<int>());
}

TEST_CASE("a dropped .map, .pgm, .png or scenario .json loads, a bad file leaves a notice naming it", "[ui][drop]") {
  Harness h("scenario=case2&speed=max");
  // A Moving AI map dropped on the window (SDL_DROPFILE, the desktop app).
  const std::string path = "/tmp/fieldstar-ui-drop-" + std::to_string(::getpid()) + ".map";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    REQUIRE(f != nullptr);
    std::fputs("type octile\nheight 4\nwidth 6\nmap\n......\n.@@@@.\n......\n......\n", f);
    std::fclose(f);
  }
  SDL_Event e{};
  e.type = SDL_DROPFILE;
  e.drop.file = SDL_strdup(path.c_str());
  SDL_PushEvent(&e);
  h.frames(2);
  std::remove(path.c_str());
  nlohmann::json s = h.state();
  CHECK(s["scenario"] == "custom");
  CHECK(s["map"]["width"] == 6);
  CHECK(s["map"]["height"] == 4);
  CHECK(s["map"]["blocked"] == 4);
  CHECK(s["notices"].empty());
  REQUIRE(h.runToEnd());
  CHECK(h.app().result().status == fieldstar::Status::Reached);

  // A PGM (dark = blocked) and a scenario file with an inline map.
  CHECK(h.app().loadFile("room.pgm", std::string("P2\n3 2\n255\n255 0 255\n255 255 255\n")));
  CHECK(h.app().world().grid().width() == 3);
  CHECK(h.app().world().grid().blockedCount() == 1);
  CHECK(h.app().loadFile("wall.JSON",
                         R"({"name": "wall", "map": {"width": 40, "height": 30, "obstacles": [{"rect": [18, 0, 21, 22]}]},
                                          "start": [3, 3], "goal": [36, 3], "parameters": {"repulsive-gain": 250}})"));
  s = h.state();
  CHECK(s["map"]["width"] == 40);
  CHECK(s["start"] == nlohmann::json::array({3, 3}));
  CHECK(s["goal"] == nlohmann::json::array({36, 3}));
  CHECK(s["parameters"]["repulsive-gain"] == "250");
  // A PNG: 4 x 2 pixels, one black (blocked), the others white.
  {
    const std::vector<std::uint8_t> pixels = {255, 255, 255, 0,   0,   0,   255, 255, 255, 255, 255, 255,
                                              255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255};
    const std::string b64 = fieldstar::io::encodePngBase64(4, 2, 3, pixels);
    std::string png;  // base64 back to bytes
    unsigned acc = 0;
    int bits = 0;
    for (char c : b64) {
      const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      const char* at = std::strchr(abc, c);
      if (c == '=' || at == nullptr) break;
      acc = (acc << 6) | unsigned(at - abc);
      bits += 6;
      if (bits >= 8) {
        bits -= 8;
        png += char((acc >> bits) & 0xff);
      }
    }
    CHECK(h.app().loadFile("tiny.png", png));
    CHECK(h.app().world().grid().width() == 4);
    CHECK(h.app().world().grid().height() == 2);
    CHECK(h.app().world().grid().blockedCount() == 1);
    CHECK(h.app().world().grid().blocked(1, 0));
  }
  REQUIRE(h.state()["notices"].empty());
  // Bad files: a notice naming the file and the problem; the map stays.
  CHECK_FALSE(h.app().loadFile("broken.map", "type octile\nheight 2\nwidth 3\nmap\n..\n"));
  CHECK_FALSE(h.app().loadFile("photo.png", "not a png at all"));
  CHECK_FALSE(h.app().loadFile("notes.txt", "hello"));
  s = h.state();
  REQUIRE(s["notices"].size() == 3);
  CHECK(s["notices"][0].get<std::string>().find("broken.map") != std::string::npos);
  CHECK(s["notices"][1].get<std::string>().find("could not load photo.png: photo.png") != std::string::npos);
  CHECK(s["notices"][1].get<std::string>().find("not a PNG file (bad signature)") !=
        std::string::npos);  // the cost-map reader's check
  CHECK(s["notices"][2].get<std::string>().find("notes.txt: not a .map, .pgm, .png or scenario .json file") != std::string::npos);
  CHECK(h.app().world().grid().width() == 4);
}
