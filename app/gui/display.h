// Is there a display to open a window on? `silo gui` asks this first and, if not, prints one line and
// exits non-zero instead of failing deep inside GLFW.
#pragma once
#include <string>

namespace silo::gui {

/// True if GLFW can initialise (an X display is reachable). Otherwise false and *why (if given) is one
/// line for the user, e.g. "no display: DISPLAY is not set (use `silo run` for headless output, or xvfb-run -a)".
bool display_available(std::string* why = nullptr);

}  // namespace silo::gui
