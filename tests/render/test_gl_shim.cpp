// The OSMesa shim: a VTK context comes up with no DISPLAY, reports Mesa's renderer, and really draws.
#include <gtest/gtest.h>

#include <vtkRenderer.h>

#include <GL/osmesa.h>

#include <dlfcn.h>

#include <cstdlib>
#include <string>

#include "render/gl_shim.h"
#include "render/image.h"
#include "render/offscreen_context.h"

using namespace silo::render;

extern "C" void (*glXGetProcAddressARB(const unsigned char* name))();  // the shim's definition

TEST(GlShim, ContextWithoutDisplayIsMesa) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr) << "test_main must unset DISPLAY";
  OffscreenContext ctx(64, 48);
  const std::string renderer = ctx.gl_renderer();
  EXPECT_TRUE(renderer.find("llvmpipe") != std::string::npos || renderer.find("Mesa") != std::string::npos)
      << "GL_RENDERER = '" << renderer << "'";
  EXPECT_NE(ctx.gl_version().find("Core Profile"), std::string::npos) << ctx.gl_version();
  // VTK's glewInit went through the shim and its GLX-only error was accepted.
  EXPECT_GE(gl_shim_accepted_glew_errors(), 1);
}

TEST(GlShim, RenderedPixelsReachTheBuffer) {
  // If gl* calls went to glvnd instead of OSMesa, the buffer would stay black (STACK.md finding 2).
  OffscreenContext ctx(64, 48);
  ctx.renderer()->SetBackground(0.2, 0.4, 0.6);  // -> (51, 102, 153)
  ctx.render();
  RgbImage img;
  ctx.read(&img);
  ASSERT_EQ(img.width, 64);
  ASSERT_EQ(img.height, 48);
  for (int y : {0, 24, 47})
    for (int x : {0, 32, 63}) {
      EXPECT_NEAR(img.at(x, y)[0], 51, 1);
      EXPECT_NEAR(img.at(x, y)[1], 102, 1);
      EXPECT_NEAR(img.at(x, y)[2], 153, 1);
    }
}

TEST(GlShim, ProcAddressGoesToOsMesaOnlyWhileItsContextIsCurrent) {
  const auto* name = reinterpret_cast<const unsigned char*>("glDrawArrays");
  {
    OffscreenContext ctx(16, 16);
    ctx.gl_renderer();  // makes the context current
    ASSERT_NE(OSMesaGetCurrentContext(), nullptr);
    EXPECT_EQ(glXGetProcAddressARB(name), OSMesaGetProcAddress("glDrawArrays"));
  }
  // The context is gone: the shim forwards to the real GLX loader (glvnd answers with its dispatch
  // stub), so an X window in the same program keeps working.
  ASSERT_EQ(OSMesaGetCurrentContext(), nullptr);
  const auto real = glXGetProcAddressARB(name);
  EXPECT_NE(real, nullptr);
  EXPECT_NE(real, OSMesaGetProcAddress("glDrawArrays"));
}

TEST(GlShim, CoreGlSymbolsBindToOsMesaNotGlvnd) {
  // The link-order trap (STACK.md finding 2): if glvnd's libGL/libOpenGL came before libOSMesa, a
  // direct glGetString / glFinish would resolve there and silently do nothing under OSMesa.
  for (const char* sym : {"glGetString", "glFinish", "glClear", "glViewport"}) {
    void* p = dlsym(RTLD_DEFAULT, sym);
    ASSERT_NE(p, nullptr) << sym;
    Dl_info info{};
    ASSERT_NE(dladdr(p, &info), 0) << sym;
    EXPECT_NE(std::string(info.dli_fname).find("OSMesa"), std::string::npos) << sym << " -> " << info.dli_fname;
  }
}
