// Scene files and --set: every parameter reachable, every problem named with file, key, value
// and what was expected.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "app/scene_file.h"
#include "sim/time_step.h"
#include "app/scene_keys.h"

#include <toml++/toml.h>

namespace silo::app {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFile, BuiltInDefaultIsTheAssetFile) {
  // The compiled-in default is assets/scenes/default.toml, read at build time.
  std::ifstream f(std::string(SILO_SOURCE_DIR) + "/assets/scenes/default.toml");
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_EQ(text.str(), builtin_default_scene_toml());
  const Scene s = load_scene("");
  EXPECT_EQ(s.name, "default");
  EXPECT_EQ(s.sim.count, 4000);
}

TEST(SceneFile, EveryShippedSceneLoads) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SILO_SOURCE_DIR) + "/assets/scenes")) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(load_scene(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(SceneFile, PaperSceneHasThePapersParameters) {
  const Scene s = load_scene(std::string(SILO_SOURCE_DIR) + "/assets/scenes/paper.toml");
  EXPECT_EQ(s.sim.count, 30000);
  EXPECT_DOUBLE_EQ(s.sim.width_m, 63.1);
  EXPECT_DOUBLE_EQ(s.sim.height_m, 700.0);
  EXPECT_DOUBLE_EQ(s.sim.depth_m, 1.1);
  EXPECT_DOUBLE_EQ(s.sim.dt_s, 1e-4);
  EXPECT_DOUBLE_EQ(s.sim.restitution, 0.66);
  EXPECT_DOUBLE_EQ(s.sim.poisson_ratio, 2.0 / 7.0);
}

TEST(SceneFile, EveryKeyCanBeSetAndReadBack) {
  // Round trip: each key's current text, set again, gives the same text.
  Scene s = load_scene("");
  for (const auto& k : scene_keys()) {
    const std::string before = k.get(s);
    ASSERT_NO_THROW(apply_override(s, k.name + "=" + before)) << k.name;
    EXPECT_EQ(k.get(s), before) << k.name;
  }
}

TEST(SceneFile, TextWithQuotesBackslashesAndControlCharactersRoundTrips) {
  // A text key's value, written as quote_text does (summary.json, run.h5's /scene), is valid JSON and
  // decodes to the same bytes: quotes, backslashes, a newline, a tab, NUL and DEL (which TOML forbids
  // raw and JSON allows: escaped as \u007f).
  const std::string nasty = std::string("C:\\runs\\a \"quoted\"\n\tend") + '\0' + "\x7f" + "é";
  const std::string q = quote_text(nasty);
  EXPECT_EQ(q.find('\n'), std::string::npos) << q;
  EXPECT_EQ(q.find('\x7f'), std::string::npos) << q;
  EXPECT_EQ(q.find('\0'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(q).get<std::string>(), nasty);
  EXPECT_EQ(unquote_text(q), nasty);
  // An older file's unescaped value that does not decode loses its outer quotes only (one that happens
  // to decode, like "C:\runs" with its \r, cannot be told apart); an unquoted text is kept as it is.
  EXPECT_EQ(unquote_text("\"a\"b\""), "a\"b");
  EXPECT_EQ(unquote_text("plain"), "plain");
  // Through a scene key: set, get, and the value read back from get() is the value.
  Scene s = load_scene("");
  const SceneKey* name = find_key("name");
  ASSERT_NE(name, nullptr);
  name->set(s, "a\"b\\c");
  EXPECT_EQ(s.name, "a\"b\\c");
  EXPECT_EQ(unquote_text(name->get(s)), "a\"b\\c");
}

TEST(SceneFile, OverridesAndAliases) {
  const Scene s = load_scene("", {"E=1e6", "G=2.5", "D=10", "particles.count=1000", "protocol.init=random"});
  EXPECT_DOUBLE_EQ(s.sim.youngs_modulus_pa, 1e6);
  EXPECT_DOUBLE_EQ(s.sim.gravity_g, 2.5);
  EXPECT_DOUBLE_EQ(s.sim.outlet_width_m, 10.0);
  EXPECT_EQ(s.sim.count, 1000);
  EXPECT_EQ(s.sim.init, sim::InitMethod::Random);
}

TEST(SceneFile, UnknownKeySuggestsTheClosest) {
  const std::string m = error_of([] { parse_scene_text("[particles]\nyoungs_modulus = 1e5\n", "x.toml"); });
  EXPECT_NE(m.find("x.toml: unknown key 'particles.youngs_modulus' (did you mean 'particles.youngs_modulus_pa'?)"),
            std::string::npos) << m;
}

TEST(SceneFile, MalformedTomlGivesLineAndColumn) {
  const std::string m = error_of([] { parse_scene_text("[silo]\nwidth_m = = 3\n", "bad.toml"); });
  EXPECT_NE(m.find("bad.toml:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("malformed TOML"), std::string::npos) << m;
}

TEST(SceneFile, WrongTypeNamesWhatWasExpected) {
  const std::string m = error_of([] { load_scene("", {"particles.count=lots"}); });
  EXPECT_NE(m.find("particles.count = lots: expected a number"), std::string::npos) << m;
  const std::string c = error_of([] { load_scene("", {"protocol.init=spiral"}); });
  EXPECT_NE(c.find("expected one of \"random\", \"lattice\""), std::string::npos) << c;
}

TEST(SceneFile, OutOfRangeValuesNameTheRange) {
  const std::string m = error_of([] { load_scene("", {"E=0", "D=31"}); });
  EXPECT_NE(m.find("particles.youngs_modulus_pa = 0: must be > 0 Pa"), std::string::npos) << m;
  EXPECT_NE(m.find("silo.outlet_width_m = 31: must be > 0 and narrower than the silo (silo.width_m = 30 m)"), std::string::npos)
      << m;
  const std::string f = error_of([] { load_scene("", {"output.frame_width_px=333"}); });
  EXPECT_NE(f.find("output.frame_width_px = 333: must be an even number"), std::string::npos) << f;
}

TEST(SceneFile, MissingFileIsNamed) {
  const std::string m = error_of([] { load_scene("/nonexistent/scene.toml"); });
  EXPECT_NE(m.find("/nonexistent/scene.toml: cannot open the scene file"), std::string::npos) << m;
}

TEST(SceneFile, SetWithoutEqualsSignExplainsTheForm) {
  const std::string m = error_of([] { load_scene("", {"E"}); });
  EXPECT_NE(m.find("expected key=value"), std::string::npos) << m;
}

std::string write_scene(const std::string& name, const std::string& text) {
  const std::string dir = ::testing::TempDir() + "/scene-bases";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(SceneBase, APartialFileInheritsTheBuiltInDefaultScene) {
  // A file with one key (it used to get the paper's 30,000 spheres in 63.1 x 700 m, the engine's
  // defaults, while `silo run` without a file ran the 4000-sphere default scene).
  const Scene s = parse_scene_text("[gravity]\ng = 2\n", "partial.toml");
  const Scene d = load_scene("");
  EXPECT_EQ(s.sim.count, 4000);
  EXPECT_DOUBLE_EQ(s.sim.width_m, 30.0);
  EXPECT_EQ(s.sim.dt_rule, d.sim.dt_rule);
  EXPECT_DOUBLE_EQ(s.sim.gravity_g, 2.0);
  EXPECT_EQ(s.base, "default");
  EXPECT_FALSE(s.base_named);
  EXPECT_EQ(s.origin.at("gravity.g"), "partial.toml");
  EXPECT_EQ(s.origin.at("particles.count"), "built-in default");
  EXPECT_NE(scene_base_text(s).find("the file names no base"), std::string::npos) << scene_base_text(s);
}

TEST(SceneBase, BasePaperIsThePapersScene) {
  const Scene s = parse_scene_text("base = \"paper\"\n[gravity]\ng = 2\n", "partial.toml");
  const Scene p = load_scene(std::string(SILO_SOURCE_DIR) + "/assets/scenes/paper.toml");
  EXPECT_EQ(s.sim.count, 30000);
  EXPECT_DOUBLE_EQ(s.sim.width_m, 63.1);
  EXPECT_EQ(s.sim.dt_rule, sim::TimeStepRule::Fixed);
  EXPECT_EQ(s.sim.precision, sim::Precision::Double);
  EXPECT_DOUBLE_EQ(s.sim.gravity_g, 2.0);
  EXPECT_TRUE(s.base_named);
  EXPECT_EQ(s.origin.at("particles.count"), "base paper");
  // Every key but the one the file sets is paper.toml's.
  for (const auto& k : scene_keys())
    if (k.name != "gravity.g") EXPECT_EQ(k.get(s), k.get(p)) << k.name;
}

TEST(SceneBase, ThePaperSceneDoesNotFollowTheDefaultScene) {
  // assets/scenes/paper.toml inherits the default scene like any file; it sets every key that
  // default.toml sets, so an edit of the default scene cannot change the paper's.
  const toml::table d = toml::parse(builtin_default_scene_toml());
  const toml::table p = toml::parse(builtin_paper_scene_toml());
  for (const auto& [section, node] : d) {
    if (const auto* t = node.as_table()) {
      for (const auto& [key, value] : *t)
        EXPECT_TRUE(p.at_path(std::string(section.str()) + "." + std::string(key.str()))) << section << "." << key;
    } else {
      EXPECT_TRUE(p.contains(section.str())) << section;
    }
  }
}

TEST(SceneBase, ABaseFileIsReadRelativeToTheFileThatNamesIt) {
  write_scene("b.toml", "base = \"paper\"\n[particles]\ncount = 500\n");
  const std::string a = write_scene("a.toml", "base = \"b.toml\"\n[gravity]\ng = 3\n");
  const Scene s = load_scene(a);
  EXPECT_EQ(s.sim.count, 500);
  EXPECT_DOUBLE_EQ(s.sim.gravity_g, 3.0);
  EXPECT_DOUBLE_EQ(s.sim.width_m, 63.1);  // b's base, the paper's
  EXPECT_EQ(s.base, "b.toml");
  EXPECT_NE(s.origin.at("particles.count").find("b.toml"), std::string::npos);
  EXPECT_EQ(s.origin.at("silo.width_m"), "base paper");
}

TEST(SceneBase, ACycleOfBasesAndAnUnknownBaseAreRefused) {
  write_scene("c1.toml", "base = \"c2.toml\"\n");
  const std::string c2 = write_scene("c2.toml", "base = \"c1.toml\"\n");
  EXPECT_NE(error_of([&] { load_scene(c2); }).find("a cycle of bases"), std::string::npos);
  const std::string m = error_of([] { parse_scene_text("base = \"papper\"\n", "x.toml"); });
  EXPECT_NE(m.find("x.toml: base = \"papper\": expected \"default\""), std::string::npos) << m;
  const std::string n = error_of([] { parse_scene_text("base = 3\n", "x.toml"); });
  EXPECT_NE(n.find("expected a string"), std::string::npos) << n;
}

TEST(SceneShow, TheShownSceneReadsBackAsTheSameScene) {
  const std::string tiny = std::string(SILO_SOURCE_DIR) + "/tests/app/scenes/tiny.toml";
  const Scene s = load_scene(tiny, {"G=2", "E=1e6", "output.frame_times_s=[0.1, 0.25]", "name=a\"b\\c", "render.zoom_m=[0,0,10,20]"});
  const std::string shown = scene_to_toml_with_origins(s);
  EXPECT_NO_THROW((void)toml::parse(shown)) << shown;
  const Scene back = load_scene(write_scene("shown.toml", shown));
  EXPECT_EQ(scene_to_toml(back), scene_to_toml(s));
  // Each value says where it came from.
  EXPECT_NE(shown.find("g = 2.0  # --set G=2\n"), std::string::npos) << shown;
  EXPECT_NE(shown.find("count = 300  # " + tiny + "\n"), std::string::npos) << shown;
  EXPECT_NE(shown.find("friction = 0.5  # base paper\n"), std::string::npos) << shown;
  EXPECT_EQ(shown.rfind("base = \"paper\"\n", 0), 0u) << shown;
  const std::string d = scene_to_toml_with_origins(load_scene(""));
  EXPECT_NE(d.find("count = 4000  # built-in default\n"), std::string::npos) << d;
  EXPECT_NE(d.find("dt_s = "), std::string::npos);
  EXPECT_NE(d.find("# time.dt_rule = \"contact\" (built-in default)\n"), std::string::npos) << d;
}

TEST(SceneOrigin, AnErrorNamesTheSetTheFileOrTheBaseItCameFrom) {
  std::string m = error_of([] { load_scene("", {"particles.youngs_modulus_pa=-1e5"}); });
  EXPECT_EQ(m.rfind("--set particles.youngs_modulus_pa=-1e5: particles.youngs_modulus_pa = -100000: must be > 0 Pa", 0), 0u) << m;
  const std::string f = write_scene("bad_e.toml", "[particles]\nyoungs_modulus_pa = -1e5\n");
  m = error_of([&] { load_scene(f); });
  EXPECT_EQ(m.rfind(f + ": particles.youngs_modulus_pa = -100000", 0), 0u) << m;
  // An outlet wider than the silo: the outlet's own origin (here the default's) is named.
  m = error_of([] { load_scene("", {"W=6"}); });
  EXPECT_EQ(m.rfind("(built-in default): silo.outlet_width_m = 8", 0), 0u) << m;
  m = error_of([] { load_scene("", {"output.movie_preset=quick"}); });
  EXPECT_NE(m.find("--set output.movie_preset=quick: output.movie_preset = quick: expected one of \"ultrafast\""), std::string::npos) << m;
}

}  // namespace
}  // namespace silo::app

// The built-in default scene takes its step from the contact rule; a time step given with --set
// is used as given (the rule switches to "fixed"), unless the rule is named too.
TEST(SceneFile, TimeStepRuleAndAnExplicitStep) {
  const silo::app::Scene d = silo::app::load_scene("");
  EXPECT_EQ(d.sim.dt_rule, silo::sim::TimeStepRule::Contact);
  EXPECT_NEAR(d.sim.dt_s, silo::sim::contact_rule_dt_s(d.sim), 1e-15);
  EXPECT_GT(d.sim.dt_s, 1e-4);
  const silo::app::Scene f = silo::app::load_scene("", {"dt=2e-4"});
  EXPECT_EQ(f.sim.dt_rule, silo::sim::TimeStepRule::Fixed);
  EXPECT_EQ(f.sim.dt_s, 2e-4);
  const silo::app::Scene c = silo::app::load_scene("", {"dt=2e-4", "time.dt_rule=contact"});
  EXPECT_EQ(c.sim.dt_s, d.sim.dt_s);
}
