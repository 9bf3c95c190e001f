// The OSMesa GL-loader shim (see gl_shim.cpp for why it exists). Link-time only: nothing to call
// except gl_shim_linked(), which OffscreenContext calls so the shim's object file is always linked.
#pragma once

namespace silo::render {

// Returns true; referencing it pulls gl_shim.cpp (and its exported symbols) into the executable.
bool gl_shim_linked();
// Number of glewInit calls whose X-only errors the shim accepted (for the shim test).
int gl_shim_accepted_glew_errors();

}  // namespace silo::render
