# Tests of app/: the pipeline (channel, stop flag) and the HDF5 store.
# The pipeline test is the one to run under ThreadSanitizer: configure with -DSILO_TSAN=ON (docs/store.md).

add_executable(test_app_pipeline channel_test.cpp signals_test.cpp)
target_link_libraries(test_app_pipeline PRIVATE silo_pipeline GTest::gtest_main)
gtest_discover_tests(test_app_pipeline PROPERTIES LABELS app DISCOVERY_TIMEOUT 30)

# The store tests create foreign files with the raw HDF5 C API, so they link HDF5 themselves.
# HL: H5DSis_attached and friends, to check the dimension scales (store_self_describing_test.cpp).
find_package(HDF5 REQUIRED COMPONENTS C HL)
add_executable(test_app_store store_roundtrip_test.cpp store_errors_test.cpp store_crash_test.cpp store_self_describing_test.cpp store_cut_back_test.cpp
               store_test_util.cpp)
target_link_libraries(test_app_store PRIVATE silo_store hdf5::hdf5_hl HDF5::HDF5 GTest::gtest_main)
gtest_discover_tests(test_app_store PROPERTIES LABELS app DISCOVERY_TIMEOUT 30)
# RSS of a long store, by part (docs/hardening.md): a benchmark, not a test.
add_executable(silo_store_rss_bench bench_store_rss.cpp store_test_util.cpp)
target_link_libraries(silo_store_rss_bench PRIVATE silo_store hdf5::hdf5_hl HDF5::HDF5 GTest::gtest)

# The GUI test needs a display: CTest runs it under a virtual X server (xvfb-run -a), where a missing
# display is a failure (SILO_GUI_REQUIRE_DISPLAY=1), and once without DISPLAY for the one-line refusal.
# -noreset: by default Xvfb resets whenever its last client disconnects, and a window opened during
# the reset fails ("X11: Failed to open display"), about one in every few windows.
if(TARGET silo_gui)
  add_executable(test_app_gui gui_test.cpp)
  target_link_libraries(test_app_gui PRIVATE silo_gui GTest::gtest_main)
  find_program(SILO_XVFB_RUN xvfb-run)
  if(SILO_XVFB_RUN)
    add_test(NAME app_gui_under_xvfb
             COMMAND ${SILO_XVFB_RUN} -a -s "-noreset -screen 0 1280x1024x24" env SILO_GUI_REQUIRE_DISPLAY=1
                     $<TARGET_FILE:test_app_gui>)
    set_tests_properties(app_gui_under_xvfb PROPERTIES LABELS app TIMEOUT 60)
  endif()
  add_test(NAME app_gui_without_display
           COMMAND env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:test_app_gui> --gtest_filter=GuiDisplay.*)
  set_tests_properties(app_gui_without_display PROPERTIES LABELS app TIMEOUT 30)
endif()

# The window and render/'s OSMesa renderer in one executable, libOSMesa first as in `silo`.
if(TARGET silo_gui AND TARGET silo_render AND SILO_XVFB_RUN)
  add_executable(test_app_gui_render gui_with_renderer_test.cpp)
  target_link_libraries(test_app_gui_render PRIVATE silo_render silo_gui GTest::gtest_main)
  add_test(NAME app_gui_with_renderer_under_xvfb
           COMMAND ${SILO_XVFB_RUN} -a -s "-noreset -screen 0 1280x1024x24" env SILO_GUI_REQUIRE_DISPLAY=1
                   $<TARGET_FILE:test_app_gui_render>)
  set_tests_properties(app_gui_with_renderer_under_xvfb PROPERTIES LABELS app TIMEOUT 60)
endif()

# Scene files and the command line (lead's): unit tests of the scene reader, and end-to-end runs of
# the silo binary on a tiny scene (tests/app/scenes/tiny.toml, a few seconds each).
if(TARGET silo)
  add_executable(test_app_cli scene_file_test.cpp cli_test.cpp cli_files_test.cpp accuracy_cli_test.cpp settle_cache_test.cpp sweep_test.cpp
                 golden_hash_test.cpp golden_run_test.cpp replicas_cli_test.cpp store_checksum_test.cpp full_disk_test.cpp
                 cli_traps_test.cpp limits_test.cpp cli_store_format_test.cpp resume_kill_test.cpp
                 ${PROJECT_SOURCE_DIR}/tests/render/image_compare.cpp)
  target_include_directories(test_app_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
  target_link_libraries(test_app_cli PRIVATE silo_app HDF5::HDF5 GTest::gtest_main)
  target_compile_definitions(test_app_cli PRIVATE SILO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SILO_BINARY="$<TARGET_FILE:silo>"
    SILO_RENDER_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines" SILO_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(test_app_cli silo)
  # mpirun (Open MPI, openmpi-bin) for the sweep's MPI launch test.
  find_program(SILO_MPIRUN_PROGRAM mpirun)
  if(SILO_MPIRUN_PROGRAM)
    target_compile_definitions(test_app_cli PRIVATE SILO_MPIRUN="${SILO_MPIRUN_PROGRAM}")
  endif()
  gtest_discover_tests(test_app_cli PROPERTIES LABELS app ENVIRONMENT "OMP_WAIT_POLICY=passive;DISPLAY=" DISCOVERY_TIMEOUT 30)
endif()

# docs/python.md's example, run on a tiny run (h5py, xarray's h5netcdf engine, matplotlib; Debian's
# /usr/bin/python3, whose packages scripts/install-deps.sh installs).
if(TARGET silo AND EXISTS /usr/bin/python3)
  add_test(NAME python_read_run_example
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_example_test.sh $<TARGET_FILE:silo>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.toml ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_read_run_example PROPERTIES LABELS app TIMEOUT 120
                       ENVIRONMENT "OMP_WAIT_POLICY=passive;SILO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/python-cache;MPLBACKEND=Agg")
endif()

# The files ParaView, VisIt and OVITO open (vtk/, frames.pvd, spacetime.vti, frames.dump), read back with
# VTK's own readers and checked against run.h5 (one tiny run shared by the suite, plus a resume; ~20 s).
# One ctest for the whole executable: the suite shares its run, which separate processes would redo (and race on).
if(TARGET silo)
  add_executable(test_app_viewer_files viewer_files_test.cpp)
  target_link_libraries(test_app_viewer_files PRIVATE silo_app GTest::gtest_main)
  target_compile_definitions(test_app_viewer_files PRIVATE SILO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SILO_BINARY="$<TARGET_FILE:silo>")
  add_dependencies(test_app_viewer_files silo)
  add_test(NAME app_viewer_files COMMAND test_app_viewer_files)
  set_tests_properties(app_viewer_files PROPERTIES LABELS app TIMEOUT 180 ENVIRONMENT "OMP_WAIT_POLICY=passive;DISPLAY=")
endif()

# The real ParaView check, only where pvpython is found (Debian's paraview cannot be installed beside
# libvtk9-dev, which the build needs: docs/outputs.md says how to run it by hand). SILO_PARAVIEW_PYTHONPATH:
# an unpacked python3-paraview to put first on pvpython's path (tests/app/paraview_open.py).
find_program(SILO_PVPYTHON pvpython)
set(SILO_PARAVIEW_PYTHONPATH "" CACHE PATH "python3-paraview's dist-packages, if not installed where pvpython looks")
if(TARGET silo AND SILO_PVPYTHON)
  add_test(NAME app_paraview_open
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview_open_test.sh $<TARGET_FILE:silo> ${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.toml
                   ${SILO_PVPYTHON} ${CMAKE_CURRENT_BINARY_DIR}/paraview-open-run)
  set_tests_properties(app_paraview_open PROPERTIES LABELS app TIMEOUT 180
                       ENVIRONMENT "OMP_WAIT_POLICY=passive;DISPLAY=;SILO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/paraview-cache;SILO_PARAVIEW_PYTHONPATH=${SILO_PARAVIEW_PYTHONPATH}")
endif()

# silo gui itself under Xvfb, with a scripted interaction (open the outlet, run 1 s, export a frame).
if(TARGET silo AND SILO_XVFB_RUN)
  add_test(NAME app_gui_scripted_run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_script_test.sh $<TARGET_FILE:silo>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.toml ${CMAKE_CURRENT_BINARY_DIR}/gui_export.png)
  set_tests_properties(app_gui_scripted_run PROPERTIES LABELS app TIMEOUT 120
                       ENVIRONMENT "OMP_WAIT_POLICY=passive;SILO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/gui-cache")
  add_test(NAME app_gui_script_errors
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_script_errors_test.sh $<TARGET_FILE:silo>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.toml)
  set_tests_properties(app_gui_script_errors PROPERTIES LABELS app TIMEOUT 300
                       ENVIRONMENT "OMP_WAIT_POLICY=passive;SILO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/gui-cache")
  add_test(NAME app_gui_sigint
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_sigint_test.sh $<TARGET_FILE:silo> ${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny.toml)
  set_tests_properties(app_gui_sigint PROPERTIES LABELS app TIMEOUT 60
                       ENVIRONMENT "OMP_WAIT_POLICY=passive;SILO_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/gui-cache")
endif()

# silo accuracy's metrics, rung table and plot geometry (no engine run; milliseconds).
if(TARGET silo_app)
  add_executable(test_app_accuracy accuracy_test.cpp)
  target_link_libraries(test_app_accuracy PRIVATE silo_app GTest::gtest_main)
  gtest_discover_tests(test_app_accuracy PROPERTIES LABELS app DISCOVERY_TIMEOUT 30)
  # The sweep's fits, claims and figures on synthetic tables (app/sweep/sweep_fits.h).
  add_executable(test_app_sweep_fits sweep_fits_test.cpp)
  target_link_libraries(test_app_sweep_fits PRIVATE silo_app GTest::gtest_main)
  gtest_discover_tests(test_app_sweep_fits PROPERTIES LABELS app ENVIRONMENT "DISPLAY=" DISCOVERY_TIMEOUT 30)
  # The bounded record spacetime.vti is written from (app/thinned_record.h).
  add_executable(test_app_thinned_record thinned_record_test.cpp)
  target_link_libraries(test_app_thinned_record PRIVATE silo_app GTest::gtest_main)
  gtest_discover_tests(test_app_thinned_record PROPERTIES LABELS app DISCOVERY_TIMEOUT 30)
  # The simulation's thread count chosen by measurement (app/run/thread_tuner.h), on synthetic timings.
  add_executable(test_app_thread_tuner thread_tuner_test.cpp)
  target_link_libraries(test_app_thread_tuner PRIVATE silo_app GTest::gtest_main)
  gtest_discover_tests(test_app_thread_tuner PROPERTIES LABELS app DISCOVERY_TIMEOUT 30)
  # The settle's ETA from the KE's decay (app/settle_eta.h) on synthetic KE records.
  add_executable(test_app_settle_eta settle_eta_test.cpp)
  target_link_libraries(test_app_settle_eta PRIVATE silo_app GTest::gtest_main)
  gtest_discover_tests(test_app_settle_eta PROPERTIES LABELS app DISCOVERY_TIMEOUT 30)
  # The replica statistics (app/replicas.h) on hand-computed numbers.
  add_executable(test_app_replicas replicas_stats_test.cpp)
  target_link_libraries(test_app_replicas PRIVATE silo_app GTest::gtest_main)
  gtest_discover_tests(test_app_replicas PROPERTIES LABELS app DISCOVERY_TIMEOUT 30)
endif()

# Issue 3 end to end (analysis lead's): a small real run whose fronts and two speed estimators are checked
# (tests/app/waves_e2e_test.cpp; ~15 s with settling, ~6 s from the cached packing).
if(TARGET silo)
  add_executable(test_app_waves_e2e waves_e2e_test.cpp)
  target_link_libraries(test_app_waves_e2e PRIVATE silo_analysis GTest::gtest_main)  # for nlohmann-json
  target_compile_definitions(test_app_waves_e2e PRIVATE SILO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SILO_BINARY="$<TARGET_FILE:silo>")
  add_dependencies(test_app_waves_e2e silo)
  gtest_discover_tests(test_app_waves_e2e PROPERTIES LABELS "app;e2e" ENVIRONMENT "OMP_WAIT_POLICY=passive;DISPLAY=" DISCOVERY_TIMEOUT 30)
endif()

# silo analyze on a LAMMPS-recorded spacetime (tests/data/lammps/, no /scene): the scene options and
# the derived numbers (a few seconds; skipped when the recording is not in the tree).
if(TARGET silo)
  add_executable(test_app_lammps_spacetime lammps_spacetime_test.cpp)
  target_link_libraries(test_app_lammps_spacetime PRIVATE silo_analysis GTest::gtest_main)  # for nlohmann-json
  target_compile_definitions(test_app_lammps_spacetime PRIVATE SILO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SILO_BINARY="$<TARGET_FILE:silo>")
  add_dependencies(test_app_lammps_spacetime silo)
  gtest_discover_tests(test_app_lammps_spacetime PROPERTIES LABELS app ENVIRONMENT "OMP_WAIT_POLICY=passive;DISPLAY=" DISCOVERY_TIMEOUT 30)
endif()

# Install and package (ctest -L install; docs/packaging.md): cmake --install into a temporary prefix and
# the installed silo run from another folder; cpack's .deb checked with dpkg-deb. One at a time
# (RESOURCE_LOCK): both install the build tree.
if(TARGET silo)
  add_test(NAME install_prefix
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:silo>)
  add_test(NAME install_deb_package
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR} $<TARGET_FILE:silo>)
  set_tests_properties(install_prefix install_deb_package PROPERTIES LABELS install TIMEOUT 120 RESOURCE_LOCK silo_install
                       ENVIRONMENT "OMP_WAIT_POLICY=passive;DISPLAY=")
endif()

# docs/guide.md's list of every scene key is generated from the key table (scripts/update-guide-keys.sh):
# this fails when a key, its default or its help changes without the guide.
if(TARGET silo)
  add_test(NAME guide_keys_current
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/update-guide-keys.sh $<TARGET_FILE:silo> ${PROJECT_SOURCE_DIR}/docs/guide.md --check)
  set_tests_properties(guide_keys_current PROPERTIES LABELS app TIMEOUT 30)
endif()
