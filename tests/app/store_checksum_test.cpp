// run.h5's datasets carry Fletcher32 checksums (app/store): one flipped bit in a chunk of
// /discharge/time (which moved an exit from 2.689 to 5.378 s and the rate from 46.14 to 42.05 /s with
// exit 0, issue 15) is now a read error that names the dataset, for silo analyze and silo render.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;

// The file offset of the first chunk of a dataset.
haddr_t first_chunk_offset(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  unsigned filter_mask = 0;
  haddr_t addr = HADDR_UNDEF;
  hsize_t size = 0, offset[2] = {0, 0};
  H5Dget_chunk_info(d, space, 0, offset, &filter_mask, &addr, &size);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return addr;
}

TEST(StoreChecksum, AFlippedBitInADatasetIsAReadErrorNamingIt) {
  const std::string dir = fresh_dir("store-checksum");
  const Result run = run_silo("run " + tiny() + " --set protocol.drain_time_s=1 --no-render --out " + dir + "/run");
  ASSERT_EQ(run.code, 0) << run.output;
  const std::string file = dir + "/run/run.h5";
  ASSERT_EQ(run_silo("analyze " + file).code, 0);
  const haddr_t at = first_chunk_offset(file, "/discharge/time");
  ASSERT_NE(at, HADDR_UNDEF);
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(at + 9));
    char b = 0;
    f.read(&b, 1);
    b ^= 0x10;
    f.seekp(static_cast<std::streamoff>(at + 9));
    f.write(&b, 1);
  }
  const Result r = run_silo("analyze " + file);
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cannot read dataset '/discharge/time'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Fletcher32"), std::string::npos) << r.output;
}

}  // namespace
