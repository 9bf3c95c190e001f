// Stop flag: a real SIGINT/SIGTERM sets it, records which signal and when; a second signal kills.
#include <gtest/gtest.h>

#include <csignal>

#include "app/pipeline/signals.h"

namespace silo::pipeline {
namespace {

class StopFlag : public ::testing::Test {
 protected:
  void SetUp() override { clear_stop_request(); }
  void TearDown() override {
    uninstall_stop_handlers();
    clear_stop_request();
  }
};

TEST_F(StopFlag, NothingRequestedInitially) {
  EXPECT_FALSE(stop_requested());
  EXPECT_EQ(stop_signal(), 0);
  EXPECT_LT(stop_time_s(), 0.0);
}

// raise() delivers the signal to this thread before it returns; the handler must have run and
// recorded SIGINT at a time between the two clock readings around the raise.
TEST_F(StopFlag, SigintSetsFlagSignalAndTime) {
  install_stop_handlers();
  const double before = monotonic_now_s();
  ASSERT_EQ(std::raise(SIGINT), 0);
  const double after = monotonic_now_s();
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal(), SIGINT);
  EXPECT_GE(stop_time_s(), before);
  EXPECT_LE(stop_time_s(), after);
}

// The first request is the one recorded: a later request_stop() does not overwrite the signal.
TEST_F(StopFlag, FirstRequestWins) {
  install_stop_handlers();
  ASSERT_EQ(std::raise(SIGTERM), 0);
  const double t = stop_time_s();
  request_stop();
  EXPECT_EQ(stop_signal(), SIGTERM);
  EXPECT_EQ(stop_time_s(), t);
}

TEST_F(StopFlag, RequestStopFromCodeRecordsSignalZero) {
  request_stop();
  EXPECT_TRUE(stop_requested());
  EXPECT_EQ(stop_signal(), 0);
  EXPECT_GE(stop_time_s(), 0.0);
  clear_stop_request();
  EXPECT_FALSE(stop_requested());
}

// SA_RESETHAND: the first SIGTERM only sets the flag, the second gets the default action and kills.
TEST_F(StopFlag, SecondSignalKillsTheProcess) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        install_stop_handlers();
        std::raise(SIGTERM);
        if (!stop_requested()) std::_Exit(3);  // the first one must not have killed us
        std::raise(SIGTERM);
        std::_Exit(4);  // not reached
      },
      ::testing::KilledBySignal(SIGTERM), "");
}

}  // namespace
}  // namespace silo::pipeline
