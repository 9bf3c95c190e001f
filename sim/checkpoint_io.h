// A compact binary form of a Checkpoint (for the settled-packing cache and quick restarts): the magic
// "silocp03", the body, and an FNV-1a 64-bit checksum of the body, so that a damaged or tampered file
// is refused before it is parsed (what it holds is then checked by checkpoint_check.h in the engine).
// The HDF5 store (app/) is the user-facing format; this one is private to the program.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/checkpoint.h"

namespace silo::sim {

// The file's framing: kCheckpointMagic ("silocp03"), the body, checkpoint_body_checksum(body).
// (Public for the fuzz target, fuzz/fuzz_checkpoint.cpp, which frames mutated bodies.)
inline constexpr std::uint64_t kCheckpointMagic = 0x73696c6f63703033ULL;
std::uint64_t checkpoint_body_checksum(const char* body, std::size_t size);   // FNV-1a 64

void write_checkpoint_binary(const std::string& path, const Checkpoint& cp);   // atomic (tmp + rename)
// False if absent or invalid; *why (optional) says which: "absent", an older format, a checksum
// mismatch, a truncation.
bool read_checkpoint_binary(const std::string& path, Checkpoint& cp, std::string* why = nullptr);

}  // namespace silo::sim
