#include "app/gui/display.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>

namespace silo::gui {
namespace {
thread_local std::string g_glfw_error;
void remember_error(int, const char* description) { g_glfw_error = description ? description : "unknown error"; }
}  // namespace

bool display_available(std::string* why) {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland)) {
    if (why) *why = "no display: DISPLAY is not set (use `silo run` for headless output, or run under xvfb-run -a)";
    return false;
  }
  g_glfw_error.clear();
  GLFWerrorfun previous = glfwSetErrorCallback(remember_error);
  const bool ok = glfwInit() == GLFW_TRUE;
  if (ok) glfwTerminate();
  glfwSetErrorCallback(previous);
  if (!ok && why)
    *why = "no display: cannot open display '" + std::string(x11 ? x11 : wayland) + "' (GLFW: " + g_glfw_error + ")";
  return ok;
}

}  // namespace silo::gui
