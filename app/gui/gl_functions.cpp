#include "app/gui/gl_functions.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace silo::gui {

namespace {
template <class F>
bool load_one(F* f, const char* name) {
  *f = reinterpret_cast<F>(glfwGetProcAddress(name));
  return *f != nullptr;
}
}  // namespace

bool GlFunctions::load() {
  bool ok = true;
  ok &= load_one(&GenTextures, "glGenTextures");
  ok &= load_one(&DeleteTextures, "glDeleteTextures");
  ok &= load_one(&BindTexture, "glBindTexture");
  ok &= load_one(&TexParameteri, "glTexParameteri");
  ok &= load_one(&TexImage2D, "glTexImage2D");
  ok &= load_one(&PixelStorei, "glPixelStorei");
  ok &= load_one(&Viewport, "glViewport");
  ok &= load_one(&ClearColor, "glClearColor");
  ok &= load_one(&Clear, "glClear");
  ok &= load_one(&ReadPixels, "glReadPixels");
  ok &= load_one(&ReadBuffer, "glReadBuffer");
  ok &= load_one(&Finish, "glFinish");
  ok &= load_one(&GetString, "glGetString");
  return ok;
}

}  // namespace silo::gui
