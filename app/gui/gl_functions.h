// The handful of GL entry points the window calls itself (texture upload, clear, read-back), loaded
// through glfwGetProcAddress for the window's own context. silo_gui therefore links no libGL: in the
// `silo` executable libOSMesa must come first for render/ (STACK.md finding 2), and plain gl* symbols
// would bind to OSMesa, not to the window. Dear ImGui's OpenGL3 backend loads its own pointers the same way.
#pragma once
#include <GL/glcorearb.h>

namespace silo::gui {

/// Pointers to the GL functions used outside the ImGui backend.
struct GlFunctions {
  PFNGLGENTEXTURESPROC GenTextures = nullptr;
  PFNGLDELETETEXTURESPROC DeleteTextures = nullptr;
  PFNGLBINDTEXTUREPROC BindTexture = nullptr;
  PFNGLTEXPARAMETERIPROC TexParameteri = nullptr;
  PFNGLTEXIMAGE2DPROC TexImage2D = nullptr;
  PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
  PFNGLVIEWPORTPROC Viewport = nullptr;
  PFNGLCLEARCOLORPROC ClearColor = nullptr;
  PFNGLCLEARPROC Clear = nullptr;
  PFNGLREADPIXELSPROC ReadPixels = nullptr;
  PFNGLREADBUFFERPROC ReadBuffer = nullptr;
  PFNGLFINISHPROC Finish = nullptr;
  PFNGLGETSTRINGPROC GetString = nullptr;

  /// Load every pointer from the current GLFW context; false if any is missing.
  bool load();
};

}  // namespace silo::gui
