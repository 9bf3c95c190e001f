#!/usr/bin/env bash
# run-asan-gui.sh BUILD_DIR: the GUI tests of an ASan + UBSan build (make test-asan) under a virtual X
# server: the window tests (test_app_gui, test_app_gui_render) and `silo gui` itself with a scripted run,
# bad scripts and SIGINT (tests/app/gui_*_test.sh). As in run-asan-suites.sh, the first report fails the
# test and leaks are suppressed by library (scripts/lsan.supp).
#
# The GL driver is preloaded. GLFW dlopens libGL and dlcloses it at glfwTerminate, and Mesa's GLX driver
# with it, so the driver's lifetime allocations (its option strings, its screen) are reported at exit as
# leaks from an "<unknown module>" that no suppression can name. Kept loaded, they stay reachable from the
# driver's globals and are not leaks. (ASan must then allow a library before its own: verify_asan_link_order=0.)
set -uo pipefail
build="$(cd "$1" && pwd)"
root="$(cd "$(dirname "$0")/.." && pwd)"
if ! command -v xvfb-run > /dev/null; then echo "asan-gui: xvfb-run not found (apt-get install xvfb)" >&2; exit 1; fi
lib=/usr/lib/x86_64-linux-gnu
asan_rt="$(gcc -print-file-name=libasan.so)"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_string_checks=1:verify_asan_link_order=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export OMP_WAIT_POLICY=passive SILO_CACHE_DIR="$build/asan-gui-cache"
preload="$(readlink -f "$asan_rt") $lib/libGLX_mesa.so.0 $lib/dri/swrast_dri.so"
# `silo` with the driver preloaded, for the scripts (which start it under their own xvfb-run).
wrapper="$build/silo-asan-gui"
printf '#!/bin/sh\nLD_PRELOAD="%s" exec "%s" "$@"\n' "$preload" "$build/app/silo" > "$wrapper"
chmod +x "$wrapper"
xvfb=(xvfb-run -a -s "-noreset -screen 0 1280x1024x24")
scene="$root/tests/app/scenes/tiny.toml"
failed=0
check() {  # name, command...
  local name="$1"; shift
  local log="$build/asan-gui-$name.log" start; start=$(date +%s)
  if "$@" > "$log" 2>&1; then
    echo "asan: $name passed ($(( $(date +%s) - start )) s)"
  else
    echo "asan: $name FAILED; $log:" >&2
    grep -E "ERROR: |runtime error|SUMMARY|FAILED|Failure|FAIL:" "$log" | head -30 >&2
    failed=1
  fi
}
check test_app_gui "${xvfb[@]}" env SILO_GUI_REQUIRE_DISPLAY=1 LD_PRELOAD="$preload" "$build/tests/app/test_app_gui" --gtest_brief=1
check test_app_gui_render "${xvfb[@]}" env SILO_GUI_REQUIRE_DISPLAY=1 LD_PRELOAD="$preload" \
  "$build/tests/app/test_app_gui_render" --gtest_brief=1
check gui_scripted_run "$root/tests/app/gui_script_test.sh" "$wrapper" "$scene" "$build/asan-gui-export.png"
check gui_script_errors "$root/tests/app/gui_script_errors_test.sh" "$wrapper" "$scene"
check gui_sigint "$root/tests/app/gui_sigint_test.sh" "$wrapper" "$scene"
exit $failed
