// fieldstar demo: window + GL context + ImGui backends.
#include "host.hpp"

#include "gl.hpp"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fieldstar::app {

namespace {
bool tryCreate(bool gles, const HostOptions& o, SDL_Window*& window, SDL_GLContext& context) {
  SDL_GL_ResetAttributes();
  if (gles) {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 0);
  } else {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
  }
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);
  SDL_GL_SetAttribute(SDL_GL_STENCIL_SIZE, 0);
  SDL_GL_SetAttribute(SDL_GL_RED_SIZE, 8);
  SDL_GL_SetAttribute(SDL_GL_GREEN_SIZE, 8);
  SDL_GL_SetAttribute(SDL_GL_BLUE_SIZE, 8);
  const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI;
  window = SDL_CreateWindow(o.title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.width, o.height, flags);
  if (window == nullptr) return false;
  context = SDL_GL_CreateContext(window);
  if (context == nullptr) {
    SDL_DestroyWindow(window);
    window = nullptr;
    return false;
  }
  return true;
}
}  // namespace

const char* glslVersion(bool gles) { return gles ? "#version 300 es" : "#version 330"; }

void restartGlBackend() {
#if defined(__EMSCRIPTEN__)
  const bool gles = true;  // WebGL 2
#else
  int profile = 0;
  SDL_GL_GetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, &profile);
  const bool gles = profile == SDL_GL_CONTEXT_PROFILE_ES;
#endif
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplOpenGL3_Init(glslVersion(gles));
}

GuiHost::GuiHost(const HostOptions& o) {
  SDL_SetHint(SDL_HINT_MOUSE_FOCUS_CLICKTHROUGH, "1");
  if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_TIMER) != 0) throw std::runtime_error(std::string("SDL_Init failed: ") + SDL_GetError());
#if defined(__EMSCRIPTEN__)
  const bool order[1] = {true};  // WebGL2
  const int tries = 1;
#else
  const bool order[2] = {o.preferGles, !o.preferGles};
  const int tries = 2;
#endif
  std::string errors;
  for (int i = 0; i < tries && window_ == nullptr; ++i) {
    if (tryCreate(order[i], o, window_, context_)) {
      gles_ = order[i];
    } else {
      errors += std::string(order[i] ? "GLES 3.0: " : "GL 3.3 core: ") + SDL_GetError() + "; ";
    }
  }
  if (window_ == nullptr) {
    SDL_Quit();
#if defined(__EMSCRIPTEN__)
    throw std::runtime_error("no WebGL 2 context: " + errors);
#else
    throw std::runtime_error("no OpenGL context: " + errors);
#endif
  }
  SDL_GL_MakeCurrent(window_, context_);
#if !defined(__EMSCRIPTEN__)
  SDL_GL_SetSwapInterval(o.swapInterval);
#endif
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  glInfo_ = std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini next to the program or in the browser's FS
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.Colors[ImGuiCol_WindowBg].w = 0.92f;
  // HiDPI: rasterise the built-in font at the device scale (ImGui lays out in window units and the
  // backend scales to the framebuffer), so text stays sharp instead of being magnified.
  int ww = 0, wh = 0, dw = 0, dh = 0;
  SDL_GetWindowSize(window_, &ww, &wh);
  SDL_GL_GetDrawableSize(window_, &dw, &dh);
  const float scale = ww > 0 ? float(dw) / float(ww) : 1.0f;
  if (scale > 1.25f) {
    const float k = std::min(4.0f, std::round(scale));
    ImFontConfig font;
    font.SizePixels = 13.0f * k;
    io.Fonts->AddFontDefault(&font);
    io.FontGlobalScale = 1.0f / k;
  }
  ImGui_ImplSDL2_InitForOpenGL(window_, context_);
  ImGui_ImplOpenGL3_Init(glslVersion(gles_));
}

#if !defined(__EMSCRIPTEN__)
void GuiHost::recreateContext() {
  SDL_GL_MakeCurrent(window_, nullptr);
  SDL_GL_DeleteContext(context_);
  context_ = SDL_GL_CreateContext(window_);  // the attributes of the first one still hold
  if (context_ == nullptr) throw std::runtime_error(std::string("no new OpenGL context: ") + SDL_GetError());
  SDL_GL_MakeCurrent(window_, context_);
}
#endif

GuiHost::~GuiHost() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
  if (context_ != nullptr) SDL_GL_DeleteContext(context_);
  if (window_ != nullptr) SDL_DestroyWindow(window_);
  SDL_Quit();
}

}  // namespace fieldstar::app
