#include "app/version.h"

#include "version.inc"

namespace silo::app {

std::string silo_version() { return SILO_VERSION; }
std::string silo_commit() { return SILO_COMMIT; }
std::string silo_version_line() { return std::string("silo ") + SILO_VERSION + " (commit " + SILO_COMMIT + ")"; }

}  // namespace silo::app
