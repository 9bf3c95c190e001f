#include "render/offscreen_context.h"

#include <GL/osmesa.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <stdexcept>
#include <vector>

#include "render/gl_shim.h"

namespace silo::render {

struct OffscreenContext::Impl {
  OSMesaContext ctx = nullptr;
  int w = 0, h = 0;
  std::vector<unsigned char> buffer;  // RGBA, bottom row first
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkCallbackCommand> make_current, is_current;

  void bind() {
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }
};

namespace {

void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  auto* impl = static_cast<OffscreenContext::Impl*>(client);
  if (OSMesaGetCurrentContext() != impl->ctx) impl->bind();
}

void on_is_current(vtkObject*, unsigned long, void* client, void* call) {
  auto* impl = static_cast<OffscreenContext::Impl*>(client);
  *static_cast<bool*>(call) = OSMesaGetCurrentContext() == impl->ctx;
}

}  // namespace

OffscreenContext::OffscreenContext(int width_px, int height_px) : impl_(std::make_unique<Impl>()) {
  gl_shim_linked();
  if (width_px <= 0 || height_px <= 0) throw std::runtime_error("OffscreenContext: size must be positive");
  // Core profile: asking for 3.3 gives Mesa's 4.5 (STACK.md finding 1); VTK 9.1 needs >= 3.2.
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesaCreateContextAttribs failed (no core-profile OSMesa?)");
  impl_->w = width_px;
  impl_->h = height_px;
  impl_->buffer.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  impl_->bind();

  auto& win = impl_->window;
  win = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  impl_->make_current = vtkSmartPointer<vtkCallbackCommand>::New();
  impl_->make_current->SetCallback(on_make_current);
  impl_->make_current->SetClientData(impl_.get());
  impl_->is_current = vtkSmartPointer<vtkCallbackCommand>::New();
  impl_->is_current->SetCallback(on_is_current);
  impl_->is_current->SetClientData(impl_.get());
  win->AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->make_current);
  win->AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->is_current);
  win->SetOwnContext(false);
  win->SetMultiSamples(0);
  win->SetAlphaBitPlanes(1);  // keep coverage for the CPU composite  // deterministic, and faster on llvmpipe
  win->SetSize(width_px, height_px);
  win->SetIsCurrent(true);
  win->SetReadyForRendering(true);
  if (!win->InitializeFromCurrentContext())
    throw std::runtime_error("vtkGenericOpenGLRenderWindow::InitializeFromCurrentContext failed");
  win->SetFrameBlitModeToBlitToCurrent();
  impl_->renderer = vtkSmartPointer<vtkRenderer>::New();
  win->AddRenderer(impl_->renderer);
}

OffscreenContext::~OffscreenContext() {
  if (!impl_) return;
  if (impl_->ctx) {
    impl_->bind();
    impl_->window->Finalize();  // releases VTK's GL objects while the context is current
  }
  impl_->renderer = nullptr;
  impl_->window = nullptr;
  if (impl_->ctx) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(impl_->ctx);
  }
}

void OffscreenContext::resize(int width_px, int height_px) {
  if (width_px == impl_->w && height_px == impl_->h) return;
  impl_->w = width_px;
  impl_->h = height_px;
  impl_->buffer.assign(static_cast<std::size_t>(width_px) * height_px * 4, 0);
  impl_->bind();
  impl_->window->SetSize(width_px, height_px);
}

int OffscreenContext::width() const { return impl_->w; }
int OffscreenContext::height() const { return impl_->h; }
vtkRenderer* OffscreenContext::renderer() { return impl_->renderer; }
vtkRenderWindow* OffscreenContext::window() { return impl_->window; }

void OffscreenContext::render() {
  impl_->bind();
  impl_->window->Render();
  glFinish();
}

void OffscreenContext::read(RgbImage* out) const {
  const int w = impl_->w, h = impl_->h;
  if (out->width != w || out->height != h) out->resize(w, h);
  // OSMesa's buffer is bottom row first (OSMESA_Y_UP); the image is top row first.
  for (int j = 0; j < h; ++j) {
    const unsigned char* src = impl_->buffer.data() + static_cast<std::size_t>(h - 1 - j) * w * 4;
    std::uint8_t* dst = out->at(0, j);
    for (int i = 0; i < w; ++i) {
      dst[3 * i] = src[4 * i];
      dst[3 * i + 1] = src[4 * i + 1];
      dst[3 * i + 2] = src[4 * i + 2];
    }
  }
}

void OffscreenContext::composite_over(const std::uint8_t* canvas, RgbImage* out) const {
  const int w = impl_->w, h = impl_->h;
  if (out->width != w || out->height != h) out->resize(w, h);
  for (int j = 0; j < h; ++j) {
    const std::size_t row = static_cast<std::size_t>(h - 1 - j) * w;  // bottom-up source row
    const unsigned char* src = impl_->buffer.data() + row * 4;
    const std::uint8_t* bg = canvas + row * 3;
    std::uint8_t* dst = out->at(0, j);
    for (int i = 0; i < w; ++i) {
      const unsigned a = src[4 * i + 3];
      if (a == 0) {  // most pixels: canvas only
        dst[3 * i] = bg[3 * i];
        dst[3 * i + 1] = bg[3 * i + 1];
        dst[3 * i + 2] = bg[3 * i + 2];
        continue;
      }
      // out = src + bg * (255 - a) / 255, rounded; src is premultiplied so the sum stays <= 255.
      for (int c = 0; c < 3; ++c) {
        const unsigned v = src[4 * i + c] + (bg[3 * i + c] * (255u - a) + 127u) / 255u;
        dst[3 * i + c] = static_cast<std::uint8_t>(v > 255u ? 255u : v);
      }
    }
  }
}

std::string OffscreenContext::gl_renderer() const {
  const_cast<Impl*>(impl_.get())->bind();
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "";
}

std::string OffscreenContext::gl_version() const {
  const_cast<Impl*>(impl_.get())->bind();
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s ? s : "";
}

}  // namespace silo::render
