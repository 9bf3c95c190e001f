#include "render/close_on_exec.h"

#include <dirent.h>
#include <fcntl.h>

#include <cstdlib>
#include <vector>

namespace silo::render {

int mark_descriptors_close_on_exec(int first_fd) {
  // The list first, then the marks: the directory stream holds a descriptor of its own.
  std::vector<int> fds;
  if (DIR* d = opendir("/proc/self/fd")) {
    const int own = dirfd(d);
    while (const dirent* e = readdir(d)) {
      char* end = nullptr;
      const long fd = std::strtol(e->d_name, &end, 10);
      if (end != e->d_name && *end == '\0' && fd >= first_fd && fd != own) fds.push_back(static_cast<int>(fd));
    }
    closedir(d);
  }
  int marked = 0;
  for (int fd : fds) {
    const int flags = fcntl(fd, F_GETFD);
    if (flags >= 0 && !(flags & FD_CLOEXEC) && fcntl(fd, F_SETFD, flags | FD_CLOEXEC) == 0) ++marked;
  }
  return marked;
}

}  // namespace silo::render
