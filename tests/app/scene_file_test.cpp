// Scene files and --set: every parameter reachable, every problem named with file, key, value
// and what was expected.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "app/scene_file.h"
#include "sim/time_step.h"
#include "app/scene_keys.h"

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
