// The command line without silent traps (issue 14): a scene file's base said, `silo scene show`, errors
// that name where a bad value came from, only the documented exit codes, and a movie that states its
// playback speed. Each runs the silo binary (tiny scene; seconds).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;

std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A stored run of the tiny scene with frames (no PNG or movie), for render and resume.
std::string stored_run(const std::string& name) {
  const std::string out = fresh_dir(name);
  const Result r = run_silo("run " + tiny() + " --quiet --out " + out +
                            " --set output.frame_interval_s=0.4 --set output.png=false --set output.movie=false --set drain=0.4");
  EXPECT_EQ(r.code, 0) << r.output;
  return out + "/run.h5";
}

TEST(CliTraps, ListKeysSaysWhichBaseAPartialFileInherited) {
  const std::string f = write_text("partial.toml", "[gravity]\ng = 2\n");
  const Result r = run_silo("run " + f + " --list-keys");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("# inherits base default: the built-in default scene"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("count = 4000"), std::string::npos) << r.output;  // not the paper's 30000
  const Result p = run_silo("run " + write_text("partial_paper.toml", "base = \"paper\"\n[gravity]\ng = 2\n") + " --list-keys");
  ASSERT_EQ(p.code, 0) << p.output;
  EXPECT_NE(p.output.find("# inherits base paper"), std::string::npos) << p.output;
  EXPECT_NE(p.output.find("count = 30000"), std::string::npos) << p.output;
}

TEST(CliTraps, SceneShowPrintsEachValuesOrigin) {
  const Result r = run_silo("scene show " + tiny() + " --set G=2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("it inherits base paper"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("g = 2.0  # --set G=2\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("count = 300  # " + tiny() + "\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("restitution = 0.66  # base paper\n"), std::string::npos) << r.output;
  // What it prints runs as the same scene.
  const std::string shown = write_text("shown_tiny.toml", r.output);
  const Result a = run_silo("run " + shown + " --list-keys"), b = run_silo("run " + tiny() + " --set G=2 --list-keys");
  ASSERT_EQ(a.code, 0) << a.output;
  EXPECT_EQ(a.output.substr(a.output.find("\nname")), b.output.substr(b.output.find("\nname")));
  EXPECT_EQ(run_silo("scene").code, 2);  // no action named
}

TEST(CliTraps, RunSetErrorNamesTheSet) {
  const Result r = run_silo("run --set particles.youngs_modulus_pa=-1e5 --quiet --out " + fresh_dir("traps-set"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set particles.youngs_modulus_pa=-1e5: particles.youngs_modulus_pa = -100000: must be > 0 Pa"),
            std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("(built-in default): particles.youngs_modulus_pa"), std::string::npos) << r.output;
}

TEST(CliTraps, FileErrorNamesTheFile) {
  const std::string f = write_text("bad_modulus.toml", "[particles]\nyoungs_modulus_pa = -1e5\n");
  const Result r = run_silo("run " + f + " --quiet --out " + fresh_dir("traps-file"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(f + ": particles.youngs_modulus_pa = -100000: must be > 0 Pa"), std::string::npos) << r.output;
}

TEST(CliTraps, RenderAndResumeSetErrorsNameTheSet) {
  const std::string h5 = stored_run("traps-stored");
  Result r = run_silo("--quiet render " + h5 + " --out " + fresh_dir("traps-render") + " --set output.movie_crf=60");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set output.movie_crf=60: output.movie_crf = 60: must be from 0"), std::string::npos) << r.output;
  r = run_silo("--quiet render " + h5 + " --out " + fresh_dir("traps-render2") + " --set output.frame_interval_s=0.1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("the stored frames are drawn"), std::string::npos) << r.output;
  r = run_silo("run --resume " + h5 + " --quiet --no-render --set output.frame_width_px=333");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set output.frame_width_px=333: output.frame_width_px = 333: must be an even number"), std::string::npos)
      << r.output;
  // The new movie keys are drawing keys: silo render takes them.
  const std::string again = fresh_dir("traps-render3");
  r = run_silo("--quiet render " + h5 + " --out " + again + " --set output.movie=true --set output.movie_preset=ultrafast --set output.movie_crf=30 --set output.png=false");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(again + "/movie.mp4"));
}

TEST(CliTraps, SweepAxisErrorNamesTheAxis) {
  const std::string f = write_text("bad_axis_sweep.toml", "[sweep]\nscene = \"" + tiny() + "\"\n[[axis]]\nkey = \"E\"\nvalues = [1e5, -1]\n");
  const Result r = run_silo("sweep " + f + " --quiet --out " + fresh_dir("traps-sweep"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(f + " [[axis]] E = -1: particles.youngs_modulus_pa = -1: must be > 0 Pa"), std::string::npos) << r.output;
}

TEST(CliTraps, UnknownOptionExits2) {
  const Result r = run_silo("run --no-such-option");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--no-such-option"), std::string::npos) << r.output;
}

TEST(CliTraps, SetWithoutAValueExits2) {
  const Result r = run_silo("run --set foo --quiet --out " + fresh_dir("traps-set-foo"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set foo: expected key=value"), std::string::npos) << r.output;
}

TEST(CliTraps, MissingFilesExit2InEverySubcommand) {
  for (const std::string cmd : {"run /no/such.toml", "bench /no/such.toml", "scene show /no/such.toml", "render /no/such.h5",
                                "analyze /no/such.h5", "sweep /no/such.toml", "accuracy /no/such.toml"}) {
    const Result r = run_silo(cmd);
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find("/no/such"), std::string::npos) << cmd << "\n" << r.output;
  }
}

TEST(CliTraps, HelpListsTheExitCodes) {
  for (const std::string cmd : {"--help", "run --help", "scene show --help", "sweep --help"}) {
    const Result r = run_silo(cmd);
    EXPECT_EQ(r.code, 0) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find("Exit codes: 0 done; 1 "), std::string::npos) << cmd << "\n" << r.output;
    EXPECT_NE(r.output.find("143 stopped by SIGTERM"), std::string::npos) << cmd << "\n" << r.output;
  }
}

TEST(CliTraps, BadMoviePresetIsRefusedBeforeAnythingRuns) {
  const std::string out = fresh_dir("traps-preset");
  const Result r = run_silo("run " + tiny() + " --set output.movie_preset=quick --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("expected one of \"ultrafast\", \"superfast\", \"veryfast\""), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "the run started";
  EXPECT_EQ(r.output.find("settle:"), std::string::npos) << r.output;
}

TEST(CliTraps, TheMovieStatesItsPlaybackSpeed) {
  // tiny: a frame every 0.2 s simulated; at 10 frames/s a second of movie is 2 s simulated.
  const std::string out = fresh_dir("traps-movie");
  const Result r = run_silo("run " + tiny() + " --quiet --out " + out +
                            " --set output.png=false --set output.movie_fps=10 --set output.movie_crf=28 --set output.movie_preset=ultrafast");
  ASSERT_EQ(r.code, 0) << r.output;
  const Result probe = run_silo_raw("ffprobe -v error -show_entries format_tags=comment:stream=r_frame_rate -of default=nw=1 " + out +
                                    "/movie.mp4");
  ASSERT_EQ(probe.code, 0) << probe.output;
  EXPECT_NE(probe.output.find("r_frame_rate=10/1"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("TAG:comment=silo: 1 s of movie = 2 s simulated (2x real time): a frame every 0.2 s simulated at 10 frames/s"),
            std::string::npos) << probe.output;
  const nlohmann::json s = read_json(out + "/summary.json");
  EXPECT_EQ(s["movie"]["fps"], 10);
  EXPECT_DOUBLE_EQ(s["movie"]["simulated_s_per_movie_s"].get<double>(), 2.0);
  EXPECT_EQ(s["movie"]["crf"], 28);
  EXPECT_EQ(s["movie"]["preset"], "ultrafast");
  EXPECT_EQ(s["scene"]["output.movie_preset"], "ultrafast");
}

}  // namespace
