// Where an installed silo finds the scenes and sweeps it ships: PREFIX/share/silo, found from the
// executable's own path (/proc/self/exe = PREFIX/bin/silo), so every prefix works without a compiled-in
// one (cmake --install --prefix P, the .deb's /usr). In the build tree (build/app/silo) there is none.
#pragma once
#include <string>

namespace silo::app {

// PREFIX/share/silo when the running executable is PREFIX/bin/silo and that folder exists; else "".
std::string installed_data_dir();

// A scene or sweep argument as given when it names an existing file (or is empty: the built-in
// default); otherwise, for a bare name (no '/'), the installed DATA/kind/NAME or DATA/kind/NAME.toml
// when there is one (kind = "scenes" or "sweeps"); otherwise the argument unchanged (its error follows).
std::string find_data_file(const std::string& arg, const std::string& kind);

}  // namespace silo::app
