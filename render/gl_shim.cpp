// OSMesa GL-loader shim for Debian's VTK 9.1 (STACK.md finding 3). Keep it in this one file.
//
// Why: Debian builds VTK for X only. Its GLEW loads every GL entry point with glXGetProcAddressARB and
// glewInit() fails with GLX-only errors when no X display exists, so vtkGenericOpenGLRenderWindow
// over an OSMesa context segfaults (null function pointers). This file interposes two symbols:
//   - glXGetProcAddressARB: while an OSMesa context is current, answer with OSMesaGetProcAddress;
//     otherwise forward to the real GLX function (so a GLFW/X window in the same program still works).
//   - glewInit: call the real one; when an OSMesa context is current accept GLEW_ERROR_NO_GLX_DISPLAY
//     and GLEW_ERROR_GLX_VERSION_11_ONLY (they come from glxewInit, after the core GL pointers are set).
// The executable exports both (render/CMakeLists.txt adds --export-dynamic-symbol), and the dynamic
// linker resolves libGLEW's and VTK's references to them before libGLX's and libGLEW's own.
// Never link glvnd's libGL/libOpenGL ahead of libOSMesa: gl* calls would go to glvnd and do nothing.
#include "render/gl_shim.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <atomic>

// GLEW's error codes (GL/glew.h), repeated so this file needs no GLEW header.
#define SILO_GLEW_OK 0
#define SILO_GLEW_ERROR_GLX_VERSION_11_ONLY 3
#define SILO_GLEW_ERROR_NO_GLX_DISPLAY 4

namespace {
std::atomic<int> g_accepted{0};
using ProcFn = void (*)();
}  // namespace

extern "C" {

__attribute__((visibility("default"))) ProcFn glXGetProcAddressARB(const unsigned char* name) {
  if (OSMesaGetCurrentContext() != nullptr) return OSMesaGetProcAddress(reinterpret_cast<const char*>(name));
  using Real = ProcFn (*)(const unsigned char*);
  static Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  return real ? real(name) : nullptr;
}

__attribute__((visibility("default"))) unsigned int glewInit() {
  using Real = unsigned int (*)();
  static Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "glewInit"));
  if (!real) return 1;  // GLEW_ERROR_NO_GL_VERSION
  const unsigned int r = real();
  if (OSMesaGetCurrentContext() != nullptr &&
      (r == SILO_GLEW_ERROR_NO_GLX_DISPLAY || r == SILO_GLEW_ERROR_GLX_VERSION_11_ONLY)) {
    ++g_accepted;
    return SILO_GLEW_OK;
  }
  return r;
}

}  // extern "C"

namespace silo::render {

bool gl_shim_linked() { return true; }
int gl_shim_accepted_glew_errors() { return g_accepted.load(); }

}  // namespace silo::render
