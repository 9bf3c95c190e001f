// run.h5's /scene and /waves as scripts read them (issue 14): the values of summary.json, plain text
// and float64 lists, the same names; and files of the previous layout (silo-run-1: quoted TOML text,
// `<name>_<unit>_err`, fronts' end_*) still analyze, render and resume.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "app/scene_keys.h"
#include "app/store/store_reader.h"
#include "cli_support.h"

namespace {

using namespace silo::test;
using silo::store::Attribute;
using silo::store::AttributeValue;

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  H5Awrite(a, type, &text);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

// Rewrites a run.h5 of today into the layout before issue 14: silo_format silo-run-1, /scene text as
// quoted TOML strings and lists as TOML text, /waves errors as <name>_<unit>_err, fronts' end_*.
void make_old_style(const std::string& path) {
  const std::vector<Attribute> scene = silo::store::StoreReader(path).read_scene_attributes();
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  write_string_attribute(f, "silo_format", "silo-run-1");
  hid_t g = H5Gopen2(f, "/scene", H5P_DEFAULT);
  for (const Attribute& a : scene) {
    if (const auto* s = std::get_if<std::string>(&a.value)) write_string_attribute(g, a.key, silo::app::quote_text(*s));
    if (const auto* l = std::get_if<std::vector<double>>(&a.value))
      write_string_attribute(g, a.key, nlohmann::json(*l).dump());  // "[]" or "[0.3,0.6]": TOML text
  }
  H5Gclose(g);
  for (const std::string group : {"/waves", "/waves_static"}) {
    const auto waves = silo::store::StoreReader(path).read_waves(group);
    ASSERT_TRUE(waves.has_value()) << group;
    hid_t w = H5Gopen2(f, group.c_str(), H5P_DEFAULT);
    for (const Attribute& a : waves->summary.extra) {
      const std::size_t at = a.key.find("_err_");
      if (at == std::string::npos) continue;
      const std::string old = a.key.substr(0, at) + "_" + a.key.substr(at + 5) + "_err";
      ASSERT_GE(H5Arename(w, a.key.c_str(), old.c_str()), 0) << a.key;
    }
    H5Gclose(w);
    for (const char* what : {"time_s", "height_m"}) {
      const std::string from = group + "/fronts/death_" + what, to = group + "/fronts/end_" + what;
      ASSERT_GE(H5Lmove(f, from.c_str(), f, to.c_str(), H5P_DEFAULT, H5P_DEFAULT), 0) << from;
    }
  }
  H5Fclose(f);
}

// Every scene value of summary.json is in /scene with the same value: text as text ("tiny", not
// "\"tiny\""), lists as float64 arrays, booleans as 0/1.
TEST(CliStoreFormat, SceneValuesAreThoseOfSummaryJson) {
  const std::string out = fresh_dir("cli-store-scene");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + out + " --set output.frame_times_s=[0.3,0.6]").code, 0);
  const nlohmann::json scene = read_json(out + "/summary.json")["scene"];
  silo::store::StoreReader r(out + "/run.h5");
  EXPECT_EQ(r.format(), "silo-run-2");
  const std::vector<Attribute> attributes = r.read_scene_attributes();
  int compared = 0;
  for (const Attribute& a : attributes) {
    ASSERT_TRUE(scene.contains(a.key)) << a.key;
    const nlohmann::json& j = scene[a.key];
    if (const auto* s = std::get_if<std::string>(&a.value)) EXPECT_EQ(j, *s) << a.key;
    else if (const auto* l = std::get_if<std::vector<double>>(&a.value)) EXPECT_EQ(j, nlohmann::json(*l)) << a.key;
    else if (const auto* d = std::get_if<double>(&a.value)) EXPECT_EQ(j.get<double>(), *d) << a.key;
    else EXPECT_EQ(j.is_boolean() ? std::int64_t{j.get<bool>()} : j.get<std::int64_t>(), std::get<std::int64_t>(a.value)) << a.key;
    ++compared;
  }
  // All but "source" and "base": where the values came from (the file, the base scene it inherits),
  // not values; /scene holds the resolved values only.
  EXPECT_EQ(compared + 2, static_cast<int>(scene.size()));
  EXPECT_TRUE(scene.contains("source") && scene.contains("base"));
  EXPECT_EQ(*silo::store::find_attribute(attributes, "name"), AttributeValue(std::string("tiny")));
  EXPECT_EQ(*silo::store::find_attribute(attributes, "output.frame_times_s"), AttributeValue(std::vector<double>{0.3, 0.6}));
  EXPECT_EQ(*silo::store::find_attribute(attributes, "render.zoom_m"), AttributeValue(std::vector<double>{}));
  // /waves under summary.json's names: every number there with a JSON twin has its value.
  const nlohmann::json waves = read_json(out + "/summary.json")["waves"];
  const auto stored = r.read_waves();
  ASSERT_TRUE(stored.has_value());
  int twins = 0;
  for (const Attribute& a : stored->summary.extra) {
    ASSERT_TRUE(waves.contains(a.key)) << a.key << " is not a summary.json name";
    if (const auto* d = std::get_if<double>(&a.value); d && waves[a.key].is_number()) {
      EXPECT_DOUBLE_EQ(waves[a.key].get<double>(), *d) << a.key;
      ++twins;
    }
  }
  EXPECT_GE(twins, 3);
}

// A silo-run-1 file: silo analyze gives the run's waves, silo render draws its frames, and --resume
// continues it to the state of the uninterrupted run with the scene decoded (name "tiny").
TEST(CliStoreFormat, OldStyleFilesStillAnalyzeRenderAndResume) {
  const std::string full = fresh_dir("cli-old-full"), half = fresh_dir("cli-old-half");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + full).code, 0);
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + half + " --set drain=0.4").code, 0);
  const std::string file = half + "/run.h5";
  ASSERT_NO_FATAL_FAILURE(make_old_style(file));
  ASSERT_TRUE(silo::store::StoreReader(file).scene_text_is_quoted());
  ASSERT_EQ(std::get<std::string>(*silo::store::find_attribute(silo::store::StoreReader(file).read_scene_attributes(), "name")),
            "\"tiny\"");

  const Result a = run_silo("analyze " + file + " --json");
  ASSERT_EQ(a.code, 0) << a.output;
  const auto j = nlohmann::json::parse(a.output.substr(a.output.find('{')));
  const auto s = read_json(half + "/summary.json");
  EXPECT_EQ(j["waves"], s["waves"]);
  EXPECT_EQ(j["scene_values"]["from"], "the file's /scene");

  const Result r = run_silo("--quiet render " + file + " --out " + half + "/again");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(half + "/again/frames/frame_000000.png"));

  const Result resumed = run_silo("run --resume " + file + " --quiet --no-render --set drain=0.8");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const auto b = read_json(half + "/summary.json"), c = read_json(full + "/summary.json");
  EXPECT_EQ(b["state_hash"], c["state_hash"]);
  EXPECT_EQ(b["scene"]["name"], "tiny");
  for (const char* key : {"name", "description", "model.dimension", "protocol.init", "render.zoom_m", "output.frame_times_s"})
    EXPECT_EQ(b["scene"][key], c["scene"][key]) << key;
  // The resumed run rewrote /waves under the new names, beside the old-style /scene it kept.
  const auto w = silo::store::StoreReader(file).read_waves();
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(silo::store::find_attribute(w->summary.extra, "front_speed_err_m_per_s"), nullptr);
}

}  // namespace
