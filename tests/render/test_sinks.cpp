// Sinks: PNG round trip, atomic write, and an MP4 checked with ffprobe (frame count, size, codec).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "render/demo/synthetic_scene.h"
#include "render/frame_renderer.h"
#include "render/mp4_writer.h"
#include "render/png_io.h"
#include "render/run_sink.h"

using namespace silo::render;
namespace fs = std::filesystem;

namespace {

fs::path out_dir(const std::string& name) {
  const fs::path p = fs::path(SILO_RENDER_OUTPUT_DIR) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  pclose(f);
  return out;
}

}  // namespace

TEST(Png, RoundTripIsExactAndLeavesNoTempFile) {
  RgbImage img;
  img.resize(37, 23);  // odd sizes on purpose
  for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<std::uint8_t>((i * 7919) % 251);
  const fs::path dir = out_dir("png");
  PngWriter w(dir.string());
  const std::string path = w.write(img);
  ASSERT_FALSE(path.empty()) << w.error();
  EXPECT_EQ(fs::path(path).filename(), "frame_000000.png");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  RgbImage back;
  ASSERT_TRUE(read_png(path, &back));
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, img.rgb);
  EXPECT_EQ(fs::path(w.write(img)).filename(), "frame_000001.png");
}

TEST(Mp4, FfprobeSeesTenH264FramesOfTheRightSize) {
  ASSERT_FALSE(find_executable("ffprobe").empty()) << "ffprobe missing: apt-get install ffmpeg";
  const fs::path movie = out_dir("mp4") / "movie.mp4";
  FrameRenderer r(160, 96);
  Mp4Writer w;
  Mp4Options opt;
  opt.fps = 10;
  ASSERT_TRUE(w.open(movie.string(), 160, 96, opt)) << w.error();
  FrameInput in;
  RgbImage img;
  for (int k = 0; k < 10; ++k) {
    demo::make_synthetic_scene(&in, 200, 0.2 * k, 0.05);
    r.render(in, &img);
    ASSERT_TRUE(w.write(img)) << w.error();
  }
  ASSERT_TRUE(w.close()) << w.error();
  const std::string probe = run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" + movie.string() + "'");
  // csv order follows ffprobe's stream fields: codec_name, width, height, nb_read_frames.
  EXPECT_EQ(probe, "h264,160,96,10\n");
}

TEST(Mp4, TheMovieDecodesToTheFrameColours) {
  // Flat quadrants of the colour map's ends, its centre and the page colour, through x264 and back
  // with ffmpeg's decoder (which reads the movie's BT.601 tags): each quadrant's centre within 6
  // levels of what was drawn. (Decoded as BT.709, what a player may assume for an untagged HD movie,
  // the red end (180, 4, 38) comes back as (194, 22, 36).)
  const fs::path movie = out_dir("mp4_colours") / "movie.mp4";
  const int w = 64, h = 48;
  const std::uint8_t colours[4][3] = {{59, 76, 192}, {180, 4, 38}, {221, 221, 221}, {236, 226, 198}};
  RgbImage img;
  img.resize(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) std::copy_n(colours[(y >= h / 2) * 2 + (x >= w / 2)], 3, img.at(x, y));
  Mp4Writer m;
  ASSERT_TRUE(m.open(movie.string(), w, h, {})) << m.error();
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(m.write(img)) << m.error();
  ASSERT_TRUE(m.close()) << m.error();
  const fs::path raw = movie.parent_path() / "back.rgb";
  ASSERT_EQ(std::system(("ffmpeg -loglevel error -y -i '" + movie.string() + "' -frames:v 1 -f rawvideo -pix_fmt rgb24 '" +
                         raw.string() + "'").c_str()), 0);
  ASSERT_EQ(fs::file_size(raw), static_cast<std::uintmax_t>(w * h * 3));
  std::vector<unsigned char> back(w * h * 3);
  FILE* f = std::fopen(raw.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(std::fread(back.data(), 1, back.size(), f), back.size());
  std::fclose(f);
  for (int q = 0; q < 4; ++q) {
    const int x = (q % 2) * w / 2 + w / 4, y = (q / 2) * h / 2 + h / 4;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(back[(static_cast<std::size_t>(y) * w + x) * 3 + c], colours[q][c], 6) << "quadrant " << q << " channel " << c;
  }
}

TEST(Mp4, MissingFfmpegAndOddSizesAreReportedClearly) {
  Mp4Writer w;
  Mp4Options opt;
  opt.ffmpeg = "/nonexistent/ffmpeg";
  EXPECT_FALSE(w.open((fs::path(SILO_RENDER_OUTPUT_DIR) / "never.mp4").string(), 160, 96, opt));
  EXPECT_NE(w.error().find("not found"), std::string::npos) << w.error();
  EXPECT_FALSE(w.open((fs::path(SILO_RENDER_OUTPUT_DIR) / "never.mp4").string(), 161, 96));
  EXPECT_NE(w.error().find("even"), std::string::npos) << w.error();
}

// ffmpeg inherited every descriptor of the run, run.h5's among them (issue 15). A stand-in encoder
// lists the descriptors it was given; a file the parent holds open must not be among them.
TEST(Mp4, TheEncoderInheritsOnlyItsPipeAndStdio) {
  const fs::path dir = out_dir("mp4_fds");
  const fs::path held = dir / "held_open.h5", listing = dir / "fds.txt", fake = dir / "fake_ffmpeg.sh";
  {
    std::FILE* f = std::fopen(fake.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "#!/bin/sh\nls -l /proc/$$/fd > '%s'\ncat > /dev/null\n", listing.c_str());
    std::fclose(f);
    fs::permissions(fake, fs::perms::owner_all);
  }
  std::FILE* open_file = std::fopen(held.c_str(), "w");  // opened without close-on-exec, as HDF5 does
  ASSERT_NE(open_file, nullptr);
  Mp4Writer w;
  Mp4Options opt;
  opt.ffmpeg = fake.string();
  ASSERT_TRUE(w.open((dir / "movie.mp4").string(), 16, 16, opt)) << w.error();
  EXPECT_TRUE(w.close()) << w.error();
  std::fclose(open_file);
  std::FILE* l = std::fopen(listing.c_str(), "r");
  ASSERT_NE(l, nullptr);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, l)) text += buf;
  std::fclose(l);
  EXPECT_NE(text.find("pipe:"), std::string::npos) << "the listing should show the encoder's stdin pipe:\n" << text;
  EXPECT_EQ(text.find("held_open.h5"), std::string::npos) << "the encoder inherited the parent's file:\n" << text;
}

TEST(SpacetimeImage, WholeRunPngIsWritten) {
  FrameInput in;
  demo::make_synthetic_scene(&in, 300, 4.0, 0.05);
  const fs::path p = out_dir("spacetime") / "spacetime.png";
  std::string err;
  ASSERT_TRUE(write_spacetime_png(p.string(), in.spacetime, in.fronts, in.labels, 320, 180, &err)) << err;
  RgbImage img;
  ASSERT_TRUE(read_png(p.string(), &img));
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 180);
}

TEST(RunRenderSink, WritesFramesMovieAndSpacetimeIntoTheOutFolder) {
  const fs::path dir = out_dir("run");
  RenderOptions opt;
  opt.width_px = 160;
  opt.height_px = 96;
  opt.spacetime_width_px = 200;
  opt.spacetime_height_px = 120;
  FrameInput in;
  {
    RunRenderSink sink(dir.string(), opt);
    for (int k = 0; k < 3; ++k) {
      demo::make_synthetic_scene(&in, 100, 0.5 * k, 0.05);
      ASSERT_TRUE(sink.add_frame(in)) << sink.error();
    }
    ASSERT_TRUE(sink.finish(in.spacetime, in.fronts, in.labels)) << sink.error();
    EXPECT_EQ(sink.timings().frames, 3);
  }
  for (const char* f : {"frames/frame_000000.png", "frames/frame_000002.png", "movie.mp4", "spacetime.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "frames/frame_000003.png"));
  RgbImage st;
  ASSERT_TRUE(read_png((dir / "spacetime.png").string(), &st));
  EXPECT_EQ(st.width, 200);
  const std::string probe = run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=nb_read_frames -of csv=p=0 '" + (dir / "movie.mp4").string() + "'");
  EXPECT_EQ(probe, "3\n");
}

TEST(RunRenderSink, ParsesZoomWindows) {
  WindowM w;
  ASSERT_TRUE(parse_window("20,-2,43,12", &w));
  EXPECT_DOUBLE_EQ(w.x0_m, 20);
  EXPECT_DOUBLE_EQ(w.y0_m, -2);
  EXPECT_DOUBLE_EQ(w.x1_m, 43);
  EXPECT_DOUBLE_EQ(w.y1_m, 12);
  EXPECT_FALSE(parse_window("20,-2,43", &w));
  EXPECT_FALSE(parse_window("5,5,1,10", &w));  // x1 < x0
  EXPECT_FALSE(parse_window("1,2,3,4x", &w));
}
