// HDF5's library-wide settings that the program makes once, first thing in main().
#pragma once

namespace silo::store {

// HDF5 installs an atexit handler that closes every file still open and flushes it. A file whose close
// failed (the disk full: its flush throws before H5Fclose can succeed) is then flushed again during
// that shutdown, which crashed the program with SIGSEGV (exit 139) after the clear ENOSPC message.
// silo closes its files itself on every path that can close them, so it asks HDF5 not to (H5dont_atexit);
// must be called before any other HDF5 call.
void skip_library_shutdown_at_exit();

}  // namespace silo::store
