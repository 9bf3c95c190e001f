// A compact binary form of a Checkpoint (for the settled-packing cache and quick restarts).
// The HDF5 store (app/) is the user-facing format; this one is private to the program.
#pragma once
#include <string>

#include "sim/checkpoint.h"

namespace silo::sim {

void write_checkpoint_binary(const std::string& path, const Checkpoint& cp);   // atomic (tmp + rename)
bool read_checkpoint_binary(const std::string& path, Checkpoint& cp);          // false if absent or invalid

}  // namespace silo::sim
