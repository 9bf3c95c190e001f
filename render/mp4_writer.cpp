#include "render/mp4_writer.h"

#include "render/close_on_exec.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace silo::render {
namespace {

// Single-quotes s for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string tail_of(const std::string& path, std::size_t max_chars) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string s = ss.str();
  return s.size() > max_chars ? s.substr(s.size() - max_chars) : s;
}

// fwrite with SIGPIPE blocked on this thread, so a dead ffmpeg gives an error, not a killed program.
bool write_no_sigpipe(FILE* f, const void* data, std::size_t n) {
  sigset_t pipe_set, old;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old);
  const bool ok = std::fwrite(data, 1, n, f) == n;
  if (!ok) {  // consume the pending SIGPIPE before unblocking
    timespec zero{0, 0};
    while (sigtimedwait(&pipe_set, nullptr, &zero) > 0) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

}  // namespace

const std::vector<std::string>& x264_presets() {
  static const std::vector<std::string> p = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                             "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return p;
}

std::string find_executable(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::string p = (dir.empty() ? "." : dir) + "/" + name;
    if (access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

namespace {
double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

Mp4Writer::~Mp4Writer() {
  if (pipe_) close();
}

bool Mp4Writer::open(const std::string& path, int width_px, int height_px, const Mp4Options& opt) {
  if (pipe_) close();
  error_.clear();
  frames_ = 0;
  if (width_px <= 0 || height_px <= 0 || width_px % 2 || height_px % 2) {
    error_ = "Mp4Writer: size must be positive and even for yuv420p (got " + std::to_string(width_px) + "x" +
             std::to_string(height_px) + ")";
    return false;
  }
  const std::string exe = find_executable(opt.ffmpeg);
  if (exe.empty()) {
    error_ = "Mp4Writer: '" + opt.ffmpeg + "' not found in PATH; install ffmpeg (apt-get install ffmpeg) "
             "or run with --no-render / without the movie";
    return false;
  }
  width_ = width_px;
  height_ = height_px;
  path_ = path;
  log_path_ = path + ".log";
  std::ostringstream cmd;
  // RGB in; swscale converts it to BT.601 limited-range 4:2:0, and the stream is tagged so (untagged,
  // players may decode a 720p or larger movie as BT.709 and shift its colours). Converting here
  // instead was measured: ffmpeg's CPU 15.0 -> 14.1 ms per 720p frame for 1.4 ms of conversion here.
  cmd << shell_quote(exe) << " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " << width_px << "x"
      << height_px << " -r " << opt.fps << " -i - -c:v libx264 -preset " << shell_quote(opt.preset) << " -crf "
      << opt.crf << " -threads " << opt.threads
      << " -pix_fmt yuv420p -colorspace smpte170m -color_primaries smpte170m -color_trc smpte170m -color_range tv"
      << " -movflags +faststart ";
  if (!opt.comment.empty()) cmd << "-metadata " << shell_quote("comment=" + opt.comment) << " ";
  cmd << shell_quote(path) << " 2> "
      << shell_quote(log_path_);
  mark_descriptors_close_on_exec();  // ffmpeg gets its pipe and stdio, not run.h5 (render/close_on_exec.h)
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) {
    error_ = "Mp4Writer: cannot start ffmpeg: " + std::string(std::strerror(errno));
    return false;
  }
  return true;
}

bool Mp4Writer::write(const RgbImage& img) {
  if (!pipe_) {
    error_ = "Mp4Writer: not open";
    return false;
  }
  if (img.width != width_ || img.height != height_) {
    error_ = "Mp4Writer: frame is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
             ", movie is " + std::to_string(width_) + "x" + std::to_string(height_);
    return false;
  }
  if (!write_no_sigpipe(pipe_, img.rgb.data(), img.rgb.size())) {
    error_ = "Mp4Writer: ffmpeg stopped reading: " + tail_of(log_path_, 400);
    return false;
  }
  ++frames_;
  return true;
}

bool Mp4Writer::close() {
  if (!pipe_) return error_.empty();
  // ffmpeg's CPU time: what the children waited for so far grows by it when pclose reaps the shell
  // (which has reaped ffmpeg). Another child reaped at the same moment would be counted too.
  const double before = children_cpu_s();
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  encoder_cpu_s_ = children_cpu_s() - before;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error_ = "Mp4Writer: ffmpeg failed (status " + std::to_string(status) + "): " + tail_of(log_path_, 400);
    return false;
  }
  std::error_code ec;
  std::filesystem::remove(log_path_, ec);
  return error_.empty();
}

}  // namespace silo::render
