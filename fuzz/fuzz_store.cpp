// libFuzzer target: the HDF5 store reader behind `silo analyze`, `silo render` and `--resume`
// (app/store/store_reader.h, store_probe.h). Input: the bytes of a file. As the commands do, the file is
// read first in a child process; a file that crashes HDF5 there is refused (store_probe.h), and only one
// that the child survived is read in process, every read the commands make. Bad files must end in a
// StoreError naming the dataset. (HDF5 is Debian's, not instrumented: the coverage is the reader's own.)
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "app/store/store_error.h"
#include "app/store/store_probe.h"
#include "app/store/store_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/silo-fuzz-store-" + std::to_string(getpid()) + ".h5";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  // Refused: HDF5 crashed on it in the child, or read it for more than 5 s (a sound file of this size
  // takes 50 ms; libFuzzer's own limit is 20 s).
  if (silo::store::crash_reading(path, silo::store::read_everything, 5.0)) return 0;
  try {
    silo::store::read_everything(silo::store::StoreReader(path));
  } catch (const silo::store::StoreError&) {
  }
  return 0;
}
