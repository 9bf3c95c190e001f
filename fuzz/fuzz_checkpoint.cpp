// libFuzzer target: the settled-packing cache and checkpoint loader (sim/checkpoint_io.h) and the checks
// the engine makes before it indexes anything with a checkpoint (sim/checkpoint_check.h).
// Input: a checkpoint body; the harness frames it with the magic and its checksum, so that mutations
// reach the parser and the checks instead of stopping at the checksum. A body that parses and passes
// the checks is loaded into an engine of the tiny scene and stepped.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "sim/checkpoint_io.h"
#include "sim/engine.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/silo-fuzz-checkpoint-" + std::to_string(getpid()) + ".bin";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    const std::uint64_t magic = silo::sim::kCheckpointMagic;
    const std::uint64_t sum = silo::sim::checkpoint_body_checksum(reinterpret_cast<const char*>(data), size);
    std::fwrite(&magic, sizeof magic, 1, f);
    std::fwrite(data, 1, size, f);
    std::fwrite(&sum, sizeof sum, 1, f);
    std::fclose(f);
  }
  silo::sim::Checkpoint cp;
  if (!silo::sim::read_checkpoint_binary(path, cp)) return 0;
  silo::sim::SimConfig cfg;  // the tiny scene's geometry: 300 spheres, W = 12, H = 40, D = 5
  cfg.count = 300;
  cfg.width_m = 12;
  cfg.height_m = 40;
  cfg.outlet_width_m = 5;
  try {
    silo::sim::Engine engine(cfg, cp);
    engine.step(3);
  } catch (const silo::sim::SimError&) {
  }
  return 0;
}
