// Descriptors a child process must not inherit. popen() passes every open descriptor of the process
// to ffmpeg, among them run.h5's (HDF5 opens files without O_CLOEXEC): a movie encoder that outlives
// its run would hold the store open, and a shell child could write to it. Marking them close-on-exec
// just before the spawn leaves the parent's use of them untouched.
#pragma once

namespace silo::render {

// Sets FD_CLOEXEC on every open descriptor >= first_fd (listed from /proc/self/fd); returns how many
// it marked.
int mark_descriptors_close_on_exec(int first_fd = 3);

}  // namespace silo::render
