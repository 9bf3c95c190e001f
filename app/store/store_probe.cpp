#include "app/store/store_probe.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "app/store/layout.h"
#include "app/store/store_error.h"
#include "app/store/store_reader.h"

namespace silo::store {

void read_everything(const StoreReader& r) {
  read_for_render(r);
  if (r.has_checkpoint()) {
    (void)r.read_checkpoint();
    (void)r.read_checkpoint_attributes();
  }
}

void read_for_render(const StoreReader& r) {
  read_for_analysis(r);
  for (const FrameInfo& f : r.list_frames()) {
    (void)r.read_frame(f.index);
    (void)r.read_frame_fronts(f.index);
  }
  (void)r.read_waves(layout::kWaves);
  (void)r.read_waves(layout::kWavesStatic);
}

void read_for_analysis(const StoreReader& r) {
  (void)r.read_scene_attributes();
  if (r.has_spacetime()) (void)r.read_spacetime();
  (void)r.read_exits();
}

double read_time_limit_s(std::uintmax_t bytes) {
  if (const char* env = std::getenv("SILO_READ_TIME_LIMIT_S")) {  // tests, and very slow disks
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && *end == '\0' && v > 0.0 && v < 1e6) return v;
  }
  return 30.0 + static_cast<double>(bytes) / 10.0e6;
}

namespace {

// Waits for `child` up to `limit_s`; kills it past that. True if it ended by itself (status filled).
bool wait_or_kill(pid_t child, double limit_s, int& status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  auto pause = std::chrono::microseconds(200);
  for (;;) {
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child) return true;
    if (done < 0 && errno != EINTR) return true;  // no such child any more: treat as ended
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
  kill(child, SIGKILL);
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  return false;
}

}  // namespace

std::optional<std::string> crash_reading(const std::filesystem::path& path, const StoreReads& reads,
                                         std::optional<double> time_limit_s) {
  std::error_code size_error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, size_error);
  const double limit_s = time_limit_s.value_or(read_time_limit_s(size_error ? 0 : bytes));
  const pid_t child = fork();
  if (child < 0) return std::nullopt;  // no child to spare: read it in process, as before
  if (child == 0) {
    // A crash kills the child outright (a sanitizer's or a fuzzer's handler would report it as its own).
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) signal(sig, SIG_DFL);
    int code = 0;
    try {
      const StoreReader reader(path);
      reads(reader);
    } catch (const StoreError&) {
      code = 2;
    } catch (...) {
      code = 3;
    }
    _exit(code);  // no atexit handlers, no HDF5 shutdown of the parent's state
  }
  int status = 0;
  if (!wait_or_kill(child, limit_s, status)) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.0f", limit_s);
    return "cannot read '" + path.string() + "': HDF5 did not finish reading it within " + limit +
           " s (a sound file of its size takes a few seconds); its HDF5 metadata is damaged, so the file cannot be used";
  }
  if (WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 2)) return std::nullopt;
  const std::string how = WIFSIGNALED(status)
                              ? "HDF5 crashed reading it (signal " + std::to_string(WTERMSIG(status)) + ", " +
                                    strsignal(WTERMSIG(status)) + ")"
                              : "reading it failed inside HDF5 (exit " + std::to_string(WEXITSTATUS(status)) + ")";
  return "cannot read '" + path.string() + "': " + how +
         "; its HDF5 metadata is damaged (a checksum guards the data, not the metadata), so the file cannot be used";
}

void refuse_if_reading_crashes(const std::filesystem::path& path, const StoreReads& reads) {
  if (auto m = crash_reading(path, reads)) throw StoreError(*m);
}

}  // namespace silo::store
