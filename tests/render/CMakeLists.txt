# Render tests: pure CPU (colour map, layout, raster, text), GL through OSMesa with DISPLAY unset
# (shim, pixel checks, f3d-style baselines), and the sinks (PNG round trip, MP4 checked by ffprobe).
add_executable(silo_render_tests
  test_main.cpp
  image_compare.cpp
  test_colormap.cpp
  test_text_format.cpp
  test_layout.cpp
  test_raster.cpp
  test_gl_shim.cpp
  test_pixels.cpp
  test_overlay_raster.cpp
  test_png_encode.cpp
  test_baselines.cpp
  test_sinks.cpp
  test_from_analysis.cpp
  test_chart_png.cpp)
target_link_libraries(silo_render_tests PRIVATE silo_render GTest::gtest)
target_compile_definitions(silo_render_tests PRIVATE
  SILO_RENDER_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  SILO_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
gtest_discover_tests(silo_render_tests
  PROPERTIES LABELS render ENVIRONMENT "DISPLAY="
  DISCOVERY_TIMEOUT 60)
