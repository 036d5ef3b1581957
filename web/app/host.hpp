// fieldstar demo: the window, the GL context and Dear ImGui's SDL2 + OpenGL3 backends, set up the
// same way for the browser (WebGL2 = GLES 3.0, "#version 300 es"), the desktop (GL 3.3 core or
// GLES 3.0) and the headless UI tests (SDL_VIDEODRIVER=offscreen, GLES 3.0 through EGL).
#pragma once

#include <SDL.h>

#include <string>

namespace fieldstar::app {

struct HostOptions {
  std::string title = "fieldstar";
  int width = 1280;
  int height = 800;
  bool preferGles = true;  ///< GLES 3.0 first (falls back to GL 3.3 core natively), else the reverse
  int swapInterval = 1;    ///< vsync natively (the browser paces frames itself)
};

/// The GLSL version line for Dear ImGui's OpenGL3 backend: "#version 300 es" on GLES 3.0 (and
/// WebGL 2), "#version 330" on GL 3.3 core.
const char* glslVersion(bool gles);

/// Starts Dear ImGui's OpenGL3 backend again on the current GL context (a new one after a loss or
/// a device reset): its shaders, buffers, font texture and its function loader's state belong to
/// the old context. Dropping the objects alone (ImGui_ImplOpenGL3_DestroyDeviceObjects) is not
/// enough natively: the frames after it drew nothing (tests/ui, "SDL_RENDER_DEVICE_RESET ...").
void restartGlBackend();

/// Owns SDL video, the window, the GL context and the ImGui context. One per process.
class GuiHost {
 public:
  /// Throws std::runtime_error with SDL's message when no window or GL context can be made.
  explicit GuiHost(const HostOptions& options = {});
  ~GuiHost();
  GuiHost(const GuiHost&) = delete;
  GuiHost& operator=(const GuiHost&) = delete;

  SDL_Window* window() const { return window_; }
  bool gles() const { return gles_; }
  /// "OpenGL ES 3.0 Mesa ..." / "WebGL 2.0 ...": GL_VERSION and GL_RENDERER.
  const std::string& glInfo() const { return glInfo_; }
#if !defined(__EMSCRIPTEN__)
  /// Deletes the GL context and makes a new one for the window: every GL object of the old one is
  /// gone, as after a device reset or a lost context (tests of App::onGraphicsRestored). Throws
  /// std::runtime_error with SDL's message when no new context can be made.
  void recreateContext();
#endif

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
  bool gles_ = true;
  std::string glInfo_;
};

}  // namespace fieldstar::app
