// A run killed with SIGKILL between checkpoints and resumed (bench/soak.sh found this): the movie holds
// every stored frame once (the killed part was dropped, as movie.partial.mp4, and the frame at the
// checkpoint was drawn twice), and /frames holds each frame time once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <thread>

#include "app/store/store_reader.h"
#include "cli_support.h"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(ResumeKilled, TheMovieAndTheFramesHoldEveryFrameOnce) {
  const std::string dir = silo::test::fresh_dir("resume-killed");
  // Frames every 0.02 s make the run last seconds of wall time (drawing); checkpoints every 0.3 s, flushed
  // at once, so that the kill at frame 40 (t = 0.8 s) falls after the checkpoint at 0.6 s.
  const std::vector<std::string> set = {"--set", "protocol.drain_time_s=1.5", "--set", "output.frame_interval_s=0.02",
                                        "--set", "output.checkpoint_interval_s=0.3", "--set", "output.flush_interval_s=0.02",
                                        "--set", "output.vtk=false"};
  std::vector<std::string> args = {"run", silo::test::tiny(), "--out", dir};
  args.insert(args.end(), set.begin(), set.end());
  const pid_t pid = silo::test::spawn_silo(args);
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (!fs::exists(dir + "/frames/frame_000040.png") && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "the run ended before it could be killed";
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  // ffmpeg finishes the movie when its pipe closes: wait until the file stops growing.
  const std::string partial_movie = dir + "/movie.partial.mp4";
  for (std::uintmax_t last = 1, now = 0; last != now; std::this_thread::sleep_for(300ms)) {
    last = now;
    std::error_code ec;
    now = fs::file_size(partial_movie, ec);
  }
  ASSERT_TRUE(fs::exists(dir + "/run.h5.partial"));
  const auto r = silo::test::run_silo("run --resume " + dir + "/run.h5.partial");
  ASSERT_EQ(r.code, 0) << r.output;

  silo::store::StoreReader reader(dir + "/run.h5");
  std::set<long long> times_us;
  const auto frames = reader.list_frames();
  for (const auto& f : frames) times_us.insert(std::llround(f.time_s * 1e6));
  EXPECT_EQ(times_us.size(), frames.size()) << "a frame time stored twice";
  EXPECT_EQ(frames.size(), 76u) << "0 to 1.5 s every 0.02 s";
  const auto probe = silo::test::run_silo_raw("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                              "stream=nb_read_frames -of csv=p=0 '" + dir + "/movie.mp4'");
  EXPECT_EQ(probe.output, std::to_string(frames.size()) + "\n") << "the movie should hold every stored frame once";
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(dir + "/frames")) pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 76);
}
