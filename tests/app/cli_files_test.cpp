// The run's files as scripts use them: frames asked for by time match their baselines, a stored
// run analyzes to the same waves, Ctrl-C leaves valid files, and foreign or corrupt HDF5 input is
// refused clearly.
#include <algorithm>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli_support.h"
#include "image_compare.h"
#include "render/png_io.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;

// Frames picked by simulated time (output.frame_times_s) are written, and match the baselines in
// tests/app/baselines within 2% of pixels (a pixel differs when a channel is off by more than 12).
// The run is deterministic, so only rasterisation differences of another machine's Mesa could move them.
TEST(CliFiles, FramesPickedByTimeMatchTheirBaselines) {
  const std::string out = fresh_dir("cli-frames");
  const Result r = run_silo("run " + tiny() + " --quiet --out " + out +
                        " --set output.frame_interval_s=0 --set output.frame_times_s=[0.3,0.6] --set output.movie=false");
  ASSERT_EQ(r.code, 0) << r.output;
  int n = 0;
  for (const auto& e : fs::directory_iterator(out + "/frames")) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 2);
  // summary.json lists what the folder holds (it listed run.h5 only).
  const nlohmann::json outputs = read_json(out + "/summary.json")["outputs"];
  for (const char* name : {"run.h5", "spacetime.png", "spacetime_anomaly.png", "frames/ (2 PNG)", "summary.json"})
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), name), outputs.end()) << name << " in " << outputs.dump();
  EXPECT_EQ(std::find(outputs.begin(), outputs.end(), "movie.mp4"), outputs.end()) << outputs.dump();  // output.movie = false
  const char* names[] = {"tiny_t0.3", "tiny_t0.6"};
  for (int k = 0; k < 2; ++k) {
    silo::render::RgbImage img;
    std::string err;
    ASSERT_TRUE(silo::render::read_png(out + "/frames/frame_00000" + std::to_string(k) + ".png", &img, &err)) << err;
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
    const auto c = silo::render::test::compare_with_baseline(img, names[k], 0.02);
    EXPECT_TRUE(c.pass) << c.message;
  }
  EXPECT_TRUE(fs::exists(out + "/spacetime.png"));
}

// silo analyze on the stored file gives the waves and the discharge of the live run.
TEST(CliFiles, AnalyzeReproducesTheRunFromTheStoredFile) {
  const std::string out = fresh_dir("cli-analyze");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + out).code, 0);
  const Result a = run_silo("analyze " + out + "/run.h5 --json");
  ASSERT_EQ(a.code, 0) << a.output;
  const auto j = nlohmann::json::parse(a.output.substr(a.output.find('{')));
  const auto s = read_json(out + "/summary.json");
  EXPECT_EQ(j["waves"], s["waves"]);
  EXPECT_EQ(j["waves_static"], s["waves_static"]);
  EXPECT_EQ(j["particles_discharged"], s["particles_discharged"]);
  EXPECT_EQ(j["discharge"], s["discharge"]);
}

// silo render replays the stored columns through the run's trackers and renderer: its frames are the
// run's frames (no pixel off by more than 12 in any channel), panel, header and marks included.
TEST(CliFiles, RenderRedrawsTheRunsFramesExactly) {
  const std::string out = fresh_dir("cli-render-same");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --out " + out + " --set output.frame_interval_s=0.2 --set output.movie=false").code, 0);
  const Result r = run_silo("--quiet render " + out + "/run.h5 --out " + out + "/again");
  ASSERT_EQ(r.code, 0) << r.output;
  int compared = 0;
  for (const auto& e : fs::directory_iterator(out + "/frames")) {
    silo::render::RgbImage a, b;
    std::string err;
    ASSERT_TRUE(silo::render::read_png(e.path().string(), &a, &err)) << err;
    ASSERT_TRUE(silo::render::read_png(out + "/again/frames/" + e.path().filename().string(), &b, &err)) << err;
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    std::size_t off = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) off += std::abs(int(a.rgb[i]) - int(b.rgb[i])) > silo::render::test::kPixelTolerance;
    EXPECT_EQ(off, 0u) << e.path().filename();
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

// silo render --set changes how a stored run is drawn (here the frame size), never what was simulated.
TEST(CliFiles, RenderTakesDrawingKeys) {
  const std::string out = fresh_dir("cli-render-set");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --out " + out + " --set output.frame_interval_s=0.4 --set output.movie=false").code, 0);
  const Result r = run_silo("--quiet render " + out + "/run.h5 --out " + out + "/small --set output.frame_width_px=480 --set output.frame_height_px=360");
  ASSERT_EQ(r.code, 0) << r.output;
  silo::render::RgbImage img;
  std::string err;
  ASSERT_TRUE(silo::render::read_png(out + "/small/frames/frame_000000.png", &img, &err)) << err;
  EXPECT_EQ(img.width, 480);
  EXPECT_EQ(img.height, 360);
  const Result bad = run_silo("--quiet render " + out + "/run.h5 --out " + out + "/bad --set E=1e6");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("only output.* and render.* keys"), std::string::npos) << bad.output;
}

// SIGINT: the run stops at the next chunk, closes run.h5 and the movie valid, and summary.json says
// it was interrupted and when.
TEST(CliFiles, InterruptStopsCleanlyWithValidFiles) {
  const std::string out = fresh_dir("cli-sigint");
  const pid_t pid = spawn_silo({"run", tiny(), "--quiet", "--out", out, "--set", "drain=60"});
  ASSERT_GE(pid, 0);
  // Wait until the drain has started (run.h5.partial exists), then half a second more.
  for (int k = 0; k < 600 && !fs::exists(out + "/run.h5.partial"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(s["interrupted"]["signal"], SIGINT);
  EXPECT_GT(s["interrupted"]["at_simulated_time_s"].get<double>(), 0.0);
  EXPECT_LT(s["interrupted"]["at_simulated_time_s"].get<double>(), 60.0);
  EXPECT_TRUE(fs::exists(out + "/movie.mp4"));
  EXPECT_EQ(run_silo("analyze " + out + "/run.h5").code, 0);
  // And it can be continued from its last checkpoint.
  const Result resumed = run_silo("run --resume " + out + "/run.h5 --quiet --no-render --set drain=" +
                              std::to_string(s["interrupted"]["at_simulated_time_s"].get<double>() + 0.2));
  EXPECT_EQ(resumed.code, 0) << resumed.output;
}

// A resumed run's frames continue the numbering: the frames written before the stop are kept as they
// were (they used to be overwritten from frame_000000 on), and the new ones follow them.
TEST(CliFiles, ResumeContinuesTheFrameNumbering) {
  const std::string out = fresh_dir("cli-resume-frames");
  const pid_t pid = spawn_silo({"run", tiny(), "--quiet", "--out", out, "--set", "drain=60", "--set", "output.movie=false"});
  ASSERT_GE(pid, 0);
  for (int k = 0; k < 600 && !fs::exists(out + "/frames/frame_000002.png"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130);
  auto frames = [&]() {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(out + "/frames"))
      if (e.path().extension() == ".png") v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  };
  auto bytes = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::vector<std::string> before = frames();
  ASSERT_GE(before.size(), 3u);
  const std::string first = bytes(out + "/frames/" + before.front());
  const double t = read_json(out + "/summary.json")["interrupted"]["at_simulated_time_s"].get<double>();
  const Result r = run_silo("run --resume " + out + "/run.h5 --quiet --set output.movie=false --set drain=" + std::to_string(t + 0.5));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<std::string> after = frames();
  EXPECT_GT(after.size(), before.size());
  EXPECT_EQ(bytes(out + "/frames/" + before.front()), first);  // not overwritten
  char next[32];
  std::snprintf(next, sizeof next, "frame_%06zu.png", before.size());
  EXPECT_TRUE(fs::exists(out + "/frames/" + next)) << "the first resumed frame is " << next;
  // The resumed summary lists the folder's files (it listed none) and says where its packing was measured.
  const nlohmann::json s = read_json(out + "/summary.json");
  const nlohmann::json outputs = s["outputs"];
  for (const char* name : {"run.h5", "summary.json"})
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), name), outputs.end()) << name << " in " << outputs.dump();
  EXPECT_EQ(s["packing_settled"]["measured_at"], "resume point");
}

// A resumed run's movie holds the whole run: the part before the stop joined to the resumed part, one
// movie frame per PNG frame (counted by ffprobe).
TEST(CliFiles, ResumeJoinsTheMovie) {
  const std::string out = fresh_dir("cli-resume-movie");
  const pid_t pid = spawn_silo({"run", tiny(), "--quiet", "--out", out, "--set", "drain=60"});
  ASSERT_GE(pid, 0);
  for (int k = 0; k < 600 && !fs::exists(out + "/frames/frame_000003.png"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130);
  ASSERT_TRUE(fs::exists(out + "/movie.mp4"));
  const double t = read_json(out + "/summary.json")["interrupted"]["at_simulated_time_s"].get<double>();
  const Result r = run_silo("run --resume " + out + "/run.h5 --quiet --set drain=" + std::to_string(t + 0.5));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out + "/movie.before-resume.mp4"));
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out + "/frames")) pngs += e.path().extension() == ".png";
  const Result probe = run_silo_raw("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 " +
                                    out + "/movie.mp4");
  ASSERT_EQ(probe.code, 0) << probe.output;
  EXPECT_EQ(std::atoi(probe.output.c_str()), pngs) << probe.output;
  const nlohmann::json s = read_json(out + "/summary.json");
  for (const auto& w : s["warnings"]) EXPECT_EQ(w.get<std::string>().find("movie"), std::string::npos) << w;
}

// --resume refuses what it cannot honour (it used to ignore --out and a scene file, and to continue
// under a changed modulus while summary.json and /scene disagreed), and still takes the drain time.
TEST(CliFiles, ResumeRefusesWhatItCannotHonour) {
  const std::string out = fresh_dir("cli-resume-refuse");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + out + " --set drain=0.6").code, 0);
  const std::string h5 = out + "/run.h5";
  Result r = run_silo("run --resume " + h5 + " --quiet --no-render --set E=1e6");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("cannot change particles.youngs_modulus_pa"), std::string::npos) << r.output;
  r = run_silo("run --resume " + h5 + " --quiet --no-render --out " + out + "-elsewhere");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("drop --out"), std::string::npos) << r.output;
  r = run_silo("run " + tiny() + " --resume " + h5 + " --quiet --no-render");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("drop the scene file"), std::string::npos) << r.output;
  EXPECT_EQ(read_json(out + "/summary.json")["scene"]["particles.youngs_modulus_pa"], 1e5);  // untouched
  r = run_silo("run --resume " + h5 + " --quiet --no-render --out " + out + " --set drain=0.8");
  EXPECT_EQ(r.code, 0) << r.output;  // its own folder named, and a longer drain: fine
}

// Ctrl-C while settling (the default scene, 4000 spheres, settled afresh: several seconds) stops the run
// with exit 130 and a summary that says it was interrupted while settling; nothing is cached. SIGTERM in
// the drain exits 143 (128 + 15), and its summary says which signal.
TEST(CliFiles, InterruptWhileSettlingWritesASummary) {
  const std::string out = fresh_dir("cli-sigint-settle");
  const pid_t pid = spawn_silo({"--no-cache", "run", "--no-render", "--out", out});
  ASSERT_GE(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  ASSERT_TRUE(fs::exists(out + "/summary.json"));
  const auto s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(s["interrupted"]["signal"], SIGINT);
  EXPECT_EQ(s["interrupted"]["phase"], "settle");
  EXPECT_EQ(s["particles_discharged"], 0);
  for (const auto& e : fs::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".partial") << e.path();
}

TEST(CliFiles, TerminateExits143) {
  const std::string out = fresh_dir("cli-sigterm");
  const pid_t pid = spawn_silo({"run", tiny(), "--quiet", "--no-render", "--out", out, "--set", "drain=60"});
  ASSERT_GE(pid, 0);
  for (int k = 0; k < 600 && !fs::exists(out + "/run.h5.partial"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const auto s = read_json(out + "/summary.json");
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(s["interrupted"]["signal"], SIGTERM);
  EXPECT_EQ(s["interrupted"]["phase"], "drain");
}

TEST(CliFiles, CorruptAndForeignFilesAreRefusedClearly) {
  const std::string dir = fresh_dir("cli-foreign");
  fs::create_directories(dir);
  const std::string text = dir + "/notes.h5";
  std::ofstream(text) << "this is not HDF5\n";
  // A foreign HDF5 file without the spacetime datasets.
  const std::string foreign = dir + "/foreign.h5";
  const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t g = H5Gcreate2(f, "/something_else", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(g);
  H5Fclose(f);
  for (const std::string& cmd : {"analyze " + text, "render " + text + " --out " + dir + "/r1", "run --resume " + text}) {
    const Result r = run_silo(cmd);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.output.find(text), std::string::npos) << cmd << ": " << r.output;
  }
  Result r = run_silo("analyze " + foreign);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/spacetime"), std::string::npos) << r.output;
  r = run_silo("render " + foreign + " --out " + dir + "/r2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not a silo run file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/r2/movie.mp4"));
  r = run_silo("run --resume " + foreign);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("checkpoint"), std::string::npos) << r.output;
  r = run_silo("analyze /no/such/run.h5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/no/such/run.h5"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// silo run --resume: a run of 2n steps and a run of n steps resumed for n more end in the same state
// hash (the checkpoint holds positions, velocities, spins, contact histories, exits, step and time).
TEST(CliFiles, ResumeGivesTheStateOfTheUninterruptedRun) {
  const std::string full = fresh_dir("cli-resume-full"), half = fresh_dir("cli-resume-half");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + full).code, 0);
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + half + " --set drain=0.4").code, 0);
  const Result r = run_silo("run --resume " + half + "/run.h5 --quiet --no-render --set drain=0.8");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto a = read_json(full + "/summary.json"), b = read_json(half + "/summary.json");
  EXPECT_EQ(b["resumed_from_step"], 4000);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["state_hash"], b["state_hash"]);
  EXPECT_EQ(a["particles_discharged"], b["particles_discharged"]);
}

}  // namespace
