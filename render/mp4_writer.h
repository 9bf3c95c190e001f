// Mp4Writer: H.264 MP4 through an ffmpeg child process fed raw RGB frames on a pipe:
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -preset P -crf Q -pix_fmt yuv420p
//          -colorspace smpte170m -color_primaries smpte170m -color_trc smpte170m -color_range tv
//          [-metadata comment=TEXT] out.mp4      (BT.601, limited range: what swscale converts to)
// (Debian's VTK has no vtkFFMPEGWriter, STACK.md finding 7.) close() waits for ffmpeg so the file is
// complete and valid; the destructor closes too. ffmpeg's messages go to "<path>.log", kept on failure.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "render/image.h"

namespace silo::render {

// Movie encoding settings.
struct Mp4Options {
  double fps = 30.0;                 // frames per second of the movie
  int crf = 20;                      // x264 quality (lower = better, 18-23 typical)
  std::string preset = "veryfast";   // x264 speed preset
  std::string ffmpeg = "ffmpeg";     // executable (searched in PATH unless it contains '/')
  int threads = 0;                   // x264 threads (0 = ffmpeg's choice; 1 keeps the encoder on one core)
  std::string comment;               // the container's comment metadata (ffprobe format_tags=comment); "" = none
};

// x264's speed presets, fastest first (what Mp4Options::preset accepts).
const std::vector<std::string>& x264_presets();

// Full path of an executable found in PATH (or the name itself if it contains '/' and exists); "" if none.
std::string find_executable(const std::string& name);

class Mp4Writer {
 public:
  Mp4Writer() = default;
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Starts ffmpeg writing path at width x height (both must be even for yuv420p).
  // Returns false with error() set if ffmpeg is missing or cannot start.
  bool open(const std::string& path, int width_px, int height_px, const Mp4Options& opt = {});
  // Appends one frame (must match the opened size). False on a size mismatch or a broken pipe.
  bool write(const RgbImage& img);
  // Finishes the movie and waits for ffmpeg; false if ffmpeg reported an error.
  bool close();
  // True between a successful open() and close().
  bool is_open() const { return pipe_ != nullptr; }
  // Frames written so far.
  int frames() const { return frames_; }
  // CPU time (user + system) ffmpeg used, s, known once close() has waited for it (0 before).
  double encoder_cpu_s() const { return encoder_cpu_s_; }
  // Last error message (includes the tail of ffmpeg's log when it failed).
  const std::string& error() const { return error_; }

 private:
  FILE* pipe_ = nullptr;
  int width_ = 0, height_ = 0, frames_ = 0;
  double encoder_cpu_s_ = 0;
  std::string path_, log_path_, error_;
};

}  // namespace silo::render
