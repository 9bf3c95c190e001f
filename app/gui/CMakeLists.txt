# silo_gui: the `silo gui` window (GLFW + Dear ImGui 1.86 from Debian's static libimgui.a, stock
# glfw/opengl3 backends). Links no libGL: GLFW and ImGui's backend load GL at run time, and the few GL
# calls of our own go through glfwGetProcAddress (gl_functions.h), so the `silo` executable can put
# libOSMesa first for render/ (STACK.md finding 2) without breaking the window.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SILO_IMGUI REQUIRED IMPORTED_TARGET imgui)   # -limgui -lstb

add_library(silo_gui STATIC
  display.cpp
  gl_functions.cpp
  gui_window.cpp
)
target_include_directories(silo_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)  # the project root
target_link_libraries(silo_gui PUBLIC glfw PkgConfig::SILO_IMGUI ${CMAKE_DL_LIBS})
