// SceneDrawer: turns a DrawList (or a FrameInput) into VTK actors in a given vtkRenderer.
// It does not know where the renderer draws (OSMesa buffer here, a GLFW/X window in the GUI): the
// caller owns the render window and calls Render(). The camera maps world (x, y) to pixels 1:1, so
// the canvas, lines and text share the DrawList's pixel coordinates.
#pragma once
#include <memory>
#include <vector>

#include "render/draw_list.h"
#include "render/frame_input.h"
#include "render/layout.h"

class vtkRenderer;

namespace silo::render {

class SceneDrawer {
 public:
  // Attaches the drawer's actors to renderer (which must outlive the drawer).
  explicit SceneDrawer(vtkRenderer* renderer);
  ~SceneDrawer();
  SceneDrawer(const SceneDrawer&) = delete;
  SceneDrawer& operator=(const SceneDrawer&) = delete;

  // Updates the actors to show d (canvas size = viewport size in pixels).
  void draw(const DrawList& d);
  // Builds the movie frame for in at width x height and draws it; returns its layout.
  Layout draw_frame(const FrameInput& in, int width_px, int height_px);
  // Builds the whole-run spacetime image and draws it; returns its layout.
  Layout draw_spacetime(const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                        const FrameLabels& labels, int width_px, int height_px);
  // Shows the canvas as a VTK image (true, the default: a window sees the whole frame) or leaves it out
  // (false: only lines and text are rendered, over a transparent black background, and the caller
  // composites them over the canvas on the CPU; this is the fast headless path, see FrameRenderer).
  void set_canvas_in_scene(bool on);
  // The last DrawList built by draw_frame / draw_spacetime.
  const DrawList& draw_list() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace silo::render
