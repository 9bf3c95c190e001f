// libFuzzer target: the scene reader behind `silo run SCENE --set ...` (app/scene_file.h).
// Input: a scene file's text, then, after a NUL byte, --set assignments, one per line. Every bad input
// must end in a SceneError naming what is wrong; any other exception, a crash or a sanitizer report is
// a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "app/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  try {
    silo::app::Scene scene = silo::app::parse_scene_text(input.substr(0, nul), "fuzz.toml");
    if (nul != std::string::npos) {
      std::istringstream sets(input.substr(nul + 1));
      for (std::string line; std::getline(sets, line);) silo::app::apply_override(scene, line);
    }
    silo::app::validate_scene(scene);
    (void)silo::app::scene_to_toml_with_origins(scene);
  } catch (const silo::app::SceneError&) {
  }
  return 0;
}
