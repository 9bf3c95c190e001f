#include "app/gui/gui_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "app/gui/display.h"
#include "app/gui/gl_functions.h"

namespace silo::gui {

namespace {

constexpr float kPanelWidthPx = 330.0f;
constexpr float kSliderWidthPx = 200.0f;

// "value +/- error unit", or "unresolved".
std::string measured(double value, double error, const char* unit, const std::string& reason = "") {
  return measured_text(value, error, unit, reason);
}

}  // namespace

void ScriptedInput::click(const std::string& widget, float fx, float fy) {
  // Hover first (ImGui needs one frame to see the item hovered), press, release.
  steps_.push_back({widget, fx, fy, false});
  steps_.push_back({widget, fx, fy, true});
  steps_.push_back({widget, fx, fy, false});
}

void ScriptedInput::key(int glfw_key) {
  // The 1.86 GLFW backend changes KeysDown only on key events, so the release must be scripted too.
  steps_.push_back({{}, 0.5f, 0.5f, true, glfw_key});
  steps_.push_back({{}, 0.5f, 0.5f, false, glfw_key});
}

void ScriptedInput::idle(int frames) {
  for (int i = 0; i < frames; ++i) steps_.push_back({});
}

struct GuiWindow::Impl {
  GLFWwindow* window = nullptr;
  bool glfw_initialised = false;
  bool imgui_initialised = false;
  GlFunctions gl;
  GLuint texture = 0;
  int texture_width = 0, texture_height = 0;
  char png_path[512] = {};
};

GuiWindow::GuiWindow(GuiControls controls, GuiOptions options)
    : impl_(std::make_unique<Impl>()), controls_(std::move(controls)) {
  values_ = controls_.initial;
  std::snprintf(impl_->png_path, sizeof impl_->png_path, "%s", values_.png_path.c_str());
  std::string why;
  if (!display_available(&why)) throw std::runtime_error(why);
  if (glfwInit() != GLFW_TRUE) throw std::runtime_error("no display: glfwInit failed");
  impl_->glfw_initialised = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  impl_->window = glfwCreateWindow(options.width_px, options.height_px, options.title.c_str(), nullptr, nullptr);
  if (!impl_->window) throw std::runtime_error("cannot create a GLFW window with an OpenGL 3.3 core context");
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(options.vsync ? 1 : 0);
  if (!impl_->gl.load()) throw std::runtime_error("cannot load the OpenGL functions of the window");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's directory
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForOpenGL(impl_->window, true) || !ImGui_ImplOpenGL3_Init("#version 150"))
    throw std::runtime_error("cannot initialise Dear ImGui's GLFW/OpenGL3 backends");
  impl_->imgui_initialised = true;
  impl_->gl.GenTextures(1, &impl_->texture);
}

GuiWindow::~GuiWindow() {
  if (impl_->window) glfwMakeContextCurrent(impl_->window);
  if (impl_->texture) impl_->gl.DeleteTextures(1, &impl_->texture);
  if (impl_->imgui_initialised) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (impl_->window) glfwDestroyWindow(impl_->window);
  if (impl_->glfw_initialised) glfwTerminate();
}

void GuiWindow::request_close() {
  if (impl_->window) glfwSetWindowShouldClose(impl_->window, GLFW_TRUE);
}

std::optional<ScreenRect> GuiWindow::widget_rect(const std::string& name) const {
  const auto it = rects_.find(name);
  if (it == rects_.end()) return std::nullopt;
  return it->second;
}

std::string GuiWindow::gl_renderer() const {
  const GLubyte* s = impl_->gl.GetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

void GuiWindow::track(const std::string& name, float frame_width_px) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  // A labelled widget's item rect includes its label; frame_width_px keeps just the frame (the slider).
  rects_[name] = ScreenRect{a.x, a.y, frame_width_px > 0 ? a.x + frame_width_px : b.x, b.y};
}

void GuiWindow::run() {
  while (frame()) {
  }
}

bool GuiWindow::frame() {
  if (closed_) return false;
  Impl& m = *impl_;
  glfwMakeContextCurrent(m.window);
  glfwPollEvents();
  if (glfwWindowShouldClose(m.window)) {
    closed_ = true;
    if (controls_.on_quit) controls_.on_quit();
    return false;
  }

  // The newest frame from the app, uploaded as an RGB texture.
  if (controls_.poll && controls_.poll(&image_, &readout_) && image_.width > 0 && image_.height > 0) {
    m.gl.BindTexture(GL_TEXTURE_2D, m.texture);
    m.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    m.gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    m.gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    m.gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image_.width, image_.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
                    image_.rgb.data());
    m.texture_width = image_.width;
    m.texture_height = image_.height;
  }

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  // Scripted input replaces the mouse for this frame (after the backend has read the real one).
  if (!script_.steps_.empty()) {
    const ScriptedInput::Step step = script_.steps_.front();
    script_.steps_.pop_front();
    ImGuiIO& io = ImGui::GetIO();
    if (step.key >= 0 && step.key < IM_ARRAYSIZE(io.KeysDown)) io.KeysDown[step.key] = step.down;
    if (!step.widget.empty() && step.key < 0) {
      if (const std::optional<ScreenRect> r = widget_rect(step.widget)) {
        io.MousePos = ImVec2(r->x0 + step.fx * (r->x1 - r->x0), r->y0 + step.fy * (r->y1 - r->y0));
        io.MouseDown[0] = step.down;
      } else {
        status_ = "script: no widget named '" + step.widget + "'";
      }
    }
  }
  ImGui::NewFrame();

  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::Begin("silo", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  const float image_width = std::max(64.0f, ImGui::GetContentRegionAvail().x - kPanelWidthPx);
  ImGui::BeginChild("view", ImVec2(image_width, 0));
  draw_image();
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("panel", ImVec2(0, 0));
  draw_panel();
  ImGui::EndChild();
  ImGui::End();

  ImGui::Render();
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(m.window, &fb_width, &fb_height);
  m.gl.Viewport(0, 0, fb_width, fb_height);
  m.gl.ClearColor(0.1f, 0.1f, 0.11f, 1.0f);
  m.gl.Clear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture_on_ && fb_width > 0 && fb_height > 0) {
    // Read the back buffer before the swap; GL rows are bottom-up, RgbImage rows top-down.
    render::RgbImage flipped;
    flipped.resize(fb_width, fb_height);
    m.gl.ReadBuffer(GL_BACK);
    m.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    m.gl.ReadPixels(0, 0, fb_width, fb_height, GL_RGB, GL_UNSIGNED_BYTE, flipped.rgb.data());
    capture_.resize(fb_width, fb_height);
    const std::size_t row = static_cast<std::size_t>(fb_width) * 3;
    for (int y = 0; y < fb_height; ++y)
      std::memcpy(capture_.rgb.data() + y * row, flipped.rgb.data() + (fb_height - 1 - y) * row, row);
  }
  glfwSwapBuffers(m.window);
  return true;
}

void GuiWindow::draw_image() {
  const Impl& m = *impl_;
  if (m.texture_width == 0) {
    ImGui::TextUnformatted("waiting for the first frame...");
    track("image");
    return;
  }
  // Fit the frame into the view, keeping its aspect ratio.
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float scale = std::min(avail.x / static_cast<float>(m.texture_width),
                               avail.y / static_cast<float>(m.texture_height));
  const ImVec2 size(std::max(1.0f, scale * m.texture_width), std::max(1.0f, scale * m.texture_height));
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(m.texture)), size);
  track("image");
}

void GuiWindow::draw_panel() {
  GuiControls& c = controls_;
  GuiValues& v = values_;
  const GuiReadout& r = readout_;

  // Keyboard shortcuts (the 1.86 GLFW backend indexes KeysDown by GLFW key codes).
  if (!ImGui::GetIO().WantTextInput) {
    if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) {
      if (r.running && c.on_pause) c.on_pause();
      if (!r.running && c.on_play) c.on_play();
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_S, false) && !r.running && c.on_step) c.on_step();
    if (ImGui::IsKeyPressed(GLFW_KEY_O, false) && !r.outlet_open && c.on_open_outlet) c.on_open_outlet();
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) request_close();
  }

  ImGui::TextUnformatted(r.running ? "running" : "paused");
  if (!r.phase.empty()) {
    ImGui::SameLine();
    ImGui::Text("(%s)", r.phase.c_str());
  }
  ImGui::BeginDisabled(!c.on_play || r.running);
  if (ImGui::Button("Play") && c.on_play) c.on_play();
  track("Play");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!c.on_pause || !r.running);
  if (ImGui::Button("Pause") && c.on_pause) c.on_pause();
  track("Pause");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!c.on_step || r.running);
  if (ImGui::Button("Step") && c.on_step) c.on_step();
  track("Step");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!c.on_open_outlet || r.outlet_open);
  if (ImGui::Button("Open outlet") && c.on_open_outlet) c.on_open_outlet();
  track("Open outlet");
  ImGui::EndDisabled();

  ImGui::Separator();
  ImGui::TextUnformatted("Scene (live)");
  ImGui::PushItemWidth(kSliderWidthPx);
  if (ImGui::SliderScalar("G (g)", ImGuiDataType_Double, &v.gravity_g, &c.gravity_min_g, &c.gravity_max_g, "%.3g") &&
      c.on_gravity_g)
    c.on_gravity_g(v.gravity_g);
  track("G", kSliderWidthPx);
  if (ImGui::SliderScalar("E (Pa)", ImGuiDataType_Double, &v.youngs_modulus_pa, &c.modulus_min_pa, &c.modulus_max_pa,
                          "%.3g", ImGuiSliderFlags_Logarithmic) &&
      c.on_youngs_modulus_pa)
    c.on_youngs_modulus_pa(v.youngs_modulus_pa);
  track("E", kSliderWidthPx);

  ImGui::Separator();
  ImGui::TextUnformatted("View");
  static const double kVyLow = -20.0, kVyZero = 0.0, kVyHigh = 20.0;
  bool range_changed = ImGui::SliderScalar("vy min (m/s)", ImGuiDataType_Double, &v.vy_min_m_per_s, &kVyLow,
                                           &kVyZero, "%.2f");
  track("vy min", kSliderWidthPx);
  range_changed |= ImGui::SliderScalar("vy max (m/s)", ImGuiDataType_Double, &v.vy_max_m_per_s, &kVyZero, &kVyHigh,
                                       "%.2f");
  track("vy max", kSliderWidthPx);
  if (range_changed && c.on_color_range) c.on_color_range(v.vy_min_m_per_s, v.vy_max_m_per_s);
  static const double kZoomMin = 1.0, kZoomMax = 20.0, kZero = 0.0, kOne = 1.0;
  bool zoom_changed = ImGui::SliderScalar("Zoom", ImGuiDataType_Double, &v.zoom, &kZoomMin, &kZoomMax, "%.1fx",
                                          ImGuiSliderFlags_Logarithmic);
  track("Zoom", kSliderWidthPx);
  zoom_changed |= ImGui::SliderScalar("Zoom centre", ImGuiDataType_Double, &v.zoom_center_fraction, &kZero, &kOne,
                                      "%.2f");
  track("Zoom centre", kSliderWidthPx);
  if (zoom_changed && c.on_zoom) c.on_zoom(v.zoom, v.zoom_center_fraction);
  ImGui::InputText("##png", impl_->png_path, sizeof impl_->png_path);
  v.png_path = impl_->png_path;
  ImGui::SameLine();
  ImGui::BeginDisabled(!c.on_export_png);
  if (ImGui::Button("Export PNG") && c.on_export_png) {
    std::string error;
    status_ = c.on_export_png(v.png_path, &error) ? "wrote " + v.png_path : "export failed: " + error;
  }
  track("Export PNG");
  ImGui::EndDisabled();
  ImGui::PopItemWidth();

  ImGui::Separator();
  ImGui::TextUnformatted("Run");
  ImGui::Text("t = %.4f s   step %lld", r.time_s, static_cast<long long>(r.step));
  ImGui::Text("particles %lld   discharged %lld", static_cast<long long>(r.particles),
              static_cast<long long>(r.discharged));
  ImGui::Text("discharge rate: %s",
              measured(r.discharge_rate_per_s, r.discharge_rate_err_per_s, "1/s", r.discharge_reason).c_str());
  ImGui::Text("throughput: %s", measured(r.particle_steps_per_s, kNaN, "particle-steps/s").c_str());
  ImGui::Separator();
  ImGui::TextUnformatted("Flow waves (the paper's c, f, lambda)");
  ImGui::Text("fronts: %d (%d live)", r.fronts, r.fronts_live);
  ImGui::TextWrapped("speed: %s", measured(r.wave_speed_m_per_s, r.wave_speed_err_m_per_s, "m/s", r.wave_speed_reason).c_str());
  ImGui::TextWrapped("frequency: %s", measured(r.frequency_hz, r.frequency_err_hz, "Hz", r.frequency_reason).c_str());
  ImGui::TextWrapped("wavelength: %s", measured(r.wavelength_m, r.wavelength_err_m, "m", r.wavelength_reason).c_str());
  ImGui::TextUnformatted("Static front (opening front, static packing)");
  ImGui::Text("fronts: %d", r.static_fronts);
  ImGui::TextWrapped("speed: %s",
                     measured(r.static_speed_m_per_s, r.static_speed_err_m_per_s, "m/s", r.static_speed_reason).c_str());
  if (!r.message.empty() || !status_.empty()) ImGui::Separator();
  if (!r.message.empty()) ImGui::TextWrapped("%s", r.message.c_str());
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
}

}  // namespace silo::gui
