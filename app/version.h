// The program's version and the commit it was built from (cmake/version.cmake), for --version,
// summary.json and run.h5.
#pragma once
#include <string>

namespace silo::app {

// "0.1.0" (CMake's project version).
std::string silo_version();
// The git commit of the source tree, 12 hex digits, "-dirty" with uncommitted changes; "unknown"
// outside a git checkout.
std::string silo_commit();
// "silo 0.1.0 (commit abcdef012345)".
std::string silo_version_line();

}  // namespace silo::app
