// A store write that fails (the disk full, here a file-size limit: `ulimit -f` with SIGXFSZ ignored
// makes write() fail with EFBIG as ENOSPC would) ends the run with the store's error and exit 2.
// It used to end in SIGSEGV (exit 139) after the message: HDF5's own shutdown at exit flushed the file
// that could not be closed again (app/store/library.h).
#include <gtest/gtest.h>

#include "cli_support.h"

namespace {

using namespace silo::test;

TEST(FullDisk, AFailedStoreWriteIsAnErrorNotACrash) {
  const std::string dir = fresh_dir("full-disk");
  const std::string cmd = "bash -c \"ulimit -f 100; trap '' XFSZ; " + cache_env() + std::string(SILO_BINARY) + " run " + tiny() +
                          " --no-render --set protocol.drain_time_s=2 --out " + dir + "/x\"";
  const Result r = run_silo_raw(cmd);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("run.h5.partial"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
}

}  // namespace
