# silo_render: headless drawing (OSMesa + VTK 9.1), PNG and MP4 sinks. See docs/render.md.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle
  ChartsCore RenderingContext2D RenderingContextOpenGL2)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)  # png_encode.cpp: adler32, crc32
find_package(Freetype REQUIRED)  # frame labels drawn on the CPU (text_raster.cpp)
# libOSMesa only: never OpenGL::GL / libGL / libOpenGL (glvnd) ahead of it (STACK.md finding 2).
find_library(SILO_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_path(SILO_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

add_library(silo_render STATIC
  colormap.cpp
  frame_input.cpp
  layout.cpp
  raster.cpp
  line_raster.cpp
  text_raster.cpp
  text_format.cpp
  frame_builder.cpp
  gl_shim.cpp
  offscreen_context.cpp
  scene_drawer.cpp
  frame_renderer.cpp
  png_io.cpp
  png_encode.cpp
  mp4_writer.cpp
  close_on_exec.cpp
  run_sink.cpp
  scatter_plot.cpp
  chart_png.cpp)
target_include_directories(silo_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(silo_render PRIVATE ${SILO_OSMESA_INCLUDE_DIR})
# Order matters: libOSMesa first so the executable's DT_NEEDED lists it before VTK's glvnd libraries,
# and core gl* symbols (glGetString, glFinish, ...) bind to OSMesa.
target_link_libraries(silo_render PUBLIC
  silo_sim
  ${SILO_OSMESA_LIBRARY}
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle VTK::ChartsCore VTK::RenderingContext2D VTK::RenderingContextOpenGL2
  PNG::PNG ZLIB::ZLIB Freetype::Freetype ${CMAKE_DL_LIBS} Threads::Threads)
# The shim's interposed symbols must be visible to libGLEW / VTK from the executable.
target_link_options(silo_render INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glewInit")
vtk_module_autoinit(TARGETS silo_render MODULES
  VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::RenderingContextOpenGL2)

# Timing / preview tool: draws a synthetic 30,000-particle frame at 1080p, reports draw and encode times.
add_executable(silo_render_demo demo/render_demo.cpp)
target_link_libraries(silo_render_demo PRIVATE silo_render)
