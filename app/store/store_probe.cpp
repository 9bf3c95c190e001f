#include "app/store/store_probe.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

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

std::optional<std::string> crash_reading(const std::filesystem::path& path, const StoreReads& reads) {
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
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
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
