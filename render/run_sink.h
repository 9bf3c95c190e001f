// RunRenderSink: what `silo run --out DIR` needs from render/ in one object. Each add_frame() draws a
// FrameInput headlessly and writes DIR/frames/frame_NNNNNN.png and/or appends to DIR/movie.mp4;
// finish() closes the movie and writes DIR/spacetime.png for the whole run. It keeps per-frame
// timings so the app can report them (summary.json) and judge the render cost.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/frame_builder.h"
#include "render/frame_input.h"
#include "render/image.h"

namespace silo::render {

class FrameRenderer;
class Mp4Writer;
class PngWriter;

// Output settings for a run (scene keys / CLI flags map onto these).
struct RenderOptions {
  int width_px = 1920;               // frame width (even, for the movie)
  int height_px = 1080;              // frame height (even)
  bool png = true;                   // write PNG frames
  bool mp4 = true;                   // write movie.mp4
  double fps = 30.0;                 // movie frame rate
  int crf = 20;                      // x264 quality (0-51, lower = better)
  std::string preset = "veryfast";   // x264 speed preset (render/mp4_writer.h x264_presets())
  std::string movie_comment;         // the movie's comment metadata (e.g. its playback speed); "" = none
  int encoder_threads = 1;           // x264 threads (1: the encoder stays off the simulation's cores; 0 = ffmpeg's choice)
  std::optional<WindowM> zoom;       // silo window (unset = the filled column)
  int spacetime_width_px = 1920;     // whole-run spacetime image size
  int spacetime_height_px = 1080;
  int first_frame_index = 0;         // index of the first PNG (a resumed run continues its numbering)
};

// Median timings per frame, ms.
struct RenderTimings {
  int frames = 0;                    // frames drawn
  double draw_ms = 0;                // the whole drawing (FramePhases::total_ms)
  FramePhases phases;                // its parts, each the median over the frames
  double png_ms = 0;                 // PNG encode + write
  double mp4_ms = 0;                 // pipe write to ffmpeg (blocks when ffmpeg lags)
  double encoder_cpu_ms = 0;         // ffmpeg's CPU time per frame (mean; known once the movie is closed)
};

// Parses "x0,y0,x1,y1" (metres) into a window; false if malformed or empty.
bool parse_window(const std::string& text, WindowM* out);

class RunRenderSink {
 public:
  // Creates the context and opens the movie in out_dir; throws std::runtime_error if the context fails.
  // A missing ffmpeg is not fatal: the movie is skipped and error() says why.
  RunRenderSink(const std::string& out_dir, const RenderOptions& opt);
  ~RunRenderSink();
  // Draws one frame (in.zoom is overridden by the options' zoom when that is set) and writes it.
  bool add_frame(FrameInput in);
  // Closes the movie and writes spacetime.png; returns false if any sink failed (see error()).
  bool finish(const SpacetimeField& field, const std::vector<FrontMark>& fronts, const FrameLabels& labels);
  // Writes another whole-run spacetime image (e.g. spacetime_anomaly.png) into the output folder.
  bool write_spacetime(const std::string& file_name, const SpacetimeField& field, const std::vector<FrontMark>& fronts,
                       const FrameLabels& labels);
  // Median timings so far.
  RenderTimings timings() const;
  // Last image drawn (for a GUI preview or a test).
  const RgbImage& last_image() const { return image_; }
  // Accumulated error messages ("" if none).
  const std::string& error() const { return error_; }

 private:
  std::string out_dir_;
  RenderOptions opt_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<PngWriter> png_;
  std::unique_ptr<Mp4Writer> mp4_;
  RgbImage image_;
  std::vector<double> png_ms_, mp4_ms_;
  std::vector<FramePhases> phases_;
  double encoder_cpu_s_ = 0;
  int movie_frames_ = 0;
  std::string error_;
  bool finished_ = false;
};

}  // namespace silo::render
