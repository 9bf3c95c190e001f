// A compact binary form of a Checkpoint (for the settled-packing cache and quick restarts): the magic
// "silocp03", the body, and an FNV-1a 64-bit checksum of the body, so that a damaged or tampered file
// is refused before it is parsed (what it holds is then checked by checkpoint_check.h in the engine).
// The HDF5 store (app/) is the user-facing format; this one is private to the program.
#pragma once
#include <string>

#include "sim/checkpoint.h"

namespace silo::sim {

void write_checkpoint_binary(const std::string& path, const Checkpoint& cp);   // atomic (tmp + rename)
// False if absent or invalid; *why (optional) says which: "absent", an older format, a checksum
// mismatch, a truncation.
bool read_checkpoint_binary(const std::string& path, Checkpoint& cp, std::string* why = nullptr);

}  // namespace silo::sim
