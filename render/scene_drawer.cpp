// VTK side of the drawing: one vtkImageActor for the canvas (nearest sampling, borders on, so canvas
// pixel (i, j) lands on frame pixel (i, j) with its exact colour), one line actor per line width
// (cell colours, unlit), and a pool of vtkTextActors (DejaVu Sans; VTK's own Arial if missing).
#include "render/scene_drawer.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageSliceMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "render/frame_builder.h"

namespace silo::render {
namespace {

const char* kFontRegular = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
const char* kFontBold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

struct LineGroup {
  vtkSmartPointer<vtkPolyData> poly;
  vtkSmartPointer<vtkActor> actor;
};

}  // namespace

struct SceneDrawer::Impl {
  vtkRenderer* renderer = nullptr;
  vtkSmartPointer<vtkImageData> image;
  vtkSmartPointer<vtkImageActor> image_actor;
  std::map<int, LineGroup> lines;  // by width
  std::vector<vtkSmartPointer<vtkTextActor>> texts;
  DrawList list;
  bool have_fonts = std::filesystem::exists(kFontRegular) && std::filesystem::exists(kFontBold);
  int cam_w = -1, cam_h = -1;
  bool canvas_in_scene = true;

  void set_camera(int w, int h) {
    if (w == cam_w && h == cam_h) return;
    cam_w = w;
    cam_h = h;
    // Parallel projection with half-height H/2 centred on (W/2, H/2): world (x, y) = pixel (x, y).
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(0.5 * w, 0.5 * h, 0.0);
    cam->SetPosition(0.5 * w, 0.5 * h, 100.0);
    cam->SetViewUp(0, 1, 0);
    cam->SetParallelScale(0.5 * h);
    cam->SetClippingRange(1.0, 1000.0);
  }

  void draw_canvas(const Canvas& c) {
    int* dims = image->GetDimensions();
    if (dims[0] != c.width || dims[1] != c.height) {
      image->SetDimensions(c.width, c.height, 1);
      image->SetOrigin(0.5, 0.5, 0.0);  // pixel centres
      image->SetSpacing(1.0, 1.0, 1.0);
      image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    }
    std::memcpy(image->GetScalarPointer(), c.rgb.data(), c.rgb.size());
    image->Modified();
  }

  LineGroup& group(int width) {
    auto it = lines.find(width);
    if (it != lines.end()) return it->second;
    LineGroup g;
    g.poly = vtkSmartPointer<vtkPolyData>::New();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(g.poly);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    g.actor = vtkSmartPointer<vtkActor>::New();
    g.actor->SetMapper(mapper);
    g.actor->GetProperty()->SetLineWidth(static_cast<float>(width));
    g.actor->GetProperty()->LightingOff();
    g.actor->SetPosition(0, 0, 1.0);  // in front of the canvas (z = 0)
    renderer->AddActor(g.actor);
    return lines.emplace(width, g).first->second;
  }

  void draw_lines(const std::vector<LineSeg>& segs) {
    std::map<int, std::vector<const LineSeg*>> by_width;
    for (const LineSeg& s : segs) by_width[std::max(1, s.width_px)].push_back(&s);
    for (auto& [w, g] : lines) g.actor->SetVisibility(by_width.count(w) ? 1 : 0);
    for (auto& [w, list_w] : by_width) {
      LineGroup& g = group(w);
      auto pts = vtkSmartPointer<vtkPoints>::New();
      auto cells = vtkSmartPointer<vtkCellArray>::New();
      auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
      colors->SetNumberOfComponents(3);
      pts->Allocate(2 * list_w.size());
      for (const LineSeg* s : list_w) {
        const vtkIdType a = pts->InsertNextPoint(s->x0, s->y0, 0.0);
        const vtkIdType b = pts->InsertNextPoint(s->x1, s->y1, 0.0);
        const vtkIdType ids[2] = {a, b};
        cells->InsertNextCell(2, ids);
        const unsigned char rgb[3] = {s->color.r, s->color.g, s->color.b};
        colors->InsertNextTypedTuple(rgb);
      }
      g.poly->SetPoints(pts);
      g.poly->SetLines(cells);
      g.poly->GetCellData()->SetScalars(colors);
      g.poly->Modified();
      g.actor->SetVisibility(1);
    }
  }

  void draw_texts(const std::vector<TextItem>& items) {
    while (texts.size() < items.size()) {
      auto a = vtkSmartPointer<vtkTextActor>::New();
      a->SetTextScaleModeToNone();
      renderer->AddActor2D(a);
      texts.push_back(a);
    }
    for (std::size_t k = 0; k < texts.size(); ++k) {
      vtkTextActor* a = texts[k];
      if (k >= items.size()) {
        a->SetVisibility(0);
        continue;
      }
      const TextItem& t = items[k];
      a->SetVisibility(1);
      a->SetInput(t.text.c_str());
      vtkTextProperty* p = a->GetTextProperty();
      if (have_fonts) {
        p->SetFontFamily(VTK_FONT_FILE);
        p->SetFontFile(t.bold ? kFontBold : kFontRegular);
      } else {
        p->SetFontFamilyToArial();
        p->SetBold(t.bold);
      }
      p->SetFontSize(std::max(6, static_cast<int>(std::lround(t.size_px))));
      p->SetColor(t.color.r / 255.0, t.color.g / 255.0, t.color.b / 255.0);
      p->SetOrientation(t.angle_deg);
      p->SetJustification(t.halign == HAlign::Left ? VTK_TEXT_LEFT
                                                   : (t.halign == HAlign::Center ? VTK_TEXT_CENTERED : VTK_TEXT_RIGHT));
      p->SetVerticalJustification(t.valign == VAlign::Bottom ? VTK_TEXT_BOTTOM
                                                             : (t.valign == VAlign::Center ? VTK_TEXT_CENTERED : VTK_TEXT_TOP));
      p->SetBackgroundColor(1.0, 1.0, 1.0);
      p->SetBackgroundOpacity(t.background ? 0.7 : 0.0);
      p->SetShadow(0);
      a->SetPosition(std::round(t.x), std::round(t.y));
    }
  }
};

SceneDrawer::SceneDrawer(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  impl_->renderer = renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  impl_->image = vtkSmartPointer<vtkImageData>::New();
  impl_->image_actor = vtkSmartPointer<vtkImageActor>::New();
  auto* mapper = vtkImageSliceMapper::SafeDownCast(impl_->image_actor->GetMapper());
  if (mapper) mapper->BorderOn();  // the quad spans whole pixels, not centre to centre
  impl_->image_actor->GetMapper()->SetInputData(impl_->image);
  impl_->image_actor->GetProperty()->SetInterpolationTypeToNearest();
  impl_->image_actor->GetProperty()->SetColorWindow(255.0);
  impl_->image_actor->GetProperty()->SetColorLevel(127.5);
  renderer->AddActor(impl_->image_actor);
}

SceneDrawer::~SceneDrawer() {
  if (!impl_ || !impl_->renderer) return;
  impl_->renderer->RemoveActor(impl_->image_actor);
  for (auto& [w, g] : impl_->lines) impl_->renderer->RemoveActor(g.actor);
  for (auto& t : impl_->texts) impl_->renderer->RemoveActor2D(t);
}

void SceneDrawer::draw(const DrawList& d) {
  impl_->set_camera(d.canvas.width, d.canvas.height);
  if (impl_->canvas_in_scene) impl_->draw_canvas(d.canvas);
  impl_->draw_lines(d.lines);
  impl_->draw_texts(d.texts);
}

Layout SceneDrawer::draw_frame(const FrameInput& in, int width_px, int height_px) {
  Layout L = build_frame(in, width_px, height_px, &impl_->list);
  draw(impl_->list);
  return L;
}

Layout SceneDrawer::draw_spacetime(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                                   const FrameLabels& labels, int width_px, int height_px) {
  Layout L = build_spacetime_image(field, fronts, labels, width_px, height_px, &impl_->list);
  draw(impl_->list);
  return L;
}

void SceneDrawer::set_canvas_in_scene(bool on) {
  impl_->canvas_in_scene = on;
  impl_->image_actor->SetVisibility(on ? 1 : 0);
  // Overlay mode clears to (0, 0, 0, 0) so the frame holds premultiplied colour and coverage.
  impl_->renderer->SetBackground(on ? 1.0 : 0.0, on ? 1.0 : 0.0, on ? 1.0 : 0.0);
  impl_->renderer->SetBackgroundAlpha(on ? 1.0 : 0.0);
}

const DrawList& SceneDrawer::draw_list() const { return impl_->list; }

}  // namespace silo::render
