#!/usr/bin/env bash
# `cmake --install` into a temporary prefix gives a silo that works from any folder (docs/packaging.md):
# PREFIX/bin/silo reports the build's version and commit; the scenes, sweeps, example and docs are in
# place; a bare scene name is found in PREFIX/share/silo/scenes (and not by the build tree's binary);
# the installed tiny scene runs end to end from another folder: frames, movie.mp4, run.h5, summary.json.
#   install_test.sh CMAKE BUILD_DIR BUILT_SILO
set -uo pipefail
cmake="$1"; build="$2"; built_silo="$3"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
fail() { echo "FAIL: $*"; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install"; }
for f in bin/silo share/silo/scenes/default.toml share/silo/scenes/paper.toml share/silo/sweeps/quick.toml \
         share/silo/examples/tiny.toml share/doc/silo/README.md share/doc/silo/docs/store.md \
         share/doc/silo/docs/images/default_frame_t10s.png share/doc/silo/docs/examples/read_run.py; do
  [[ -f "$prefix/$f" ]] || fail "cmake --install did not put $f into the prefix"
done
[[ -x "$prefix/bin/silo" ]] || fail "bin/silo is not executable"

mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere" || fail "cd"
version=$("$prefix/bin/silo" --version) || fail "installed silo --version"
[[ "$version" == "$("$built_silo" --version)" ]] || fail "installed '$version' is not the build's '$("$built_silo" --version)'"

# A bare scene name: the installed paper scene (30,000 spheres), found from a folder without it.
"$prefix/bin/silo" run paper.toml --list-keys > keys.txt 2>&1 || { cat keys.txt; fail "installed silo run paper.toml --list-keys"; }
grep -qF "$prefix/share/silo/scenes/paper.toml" keys.txt || { head -3 keys.txt; fail "not the installed paper.toml"; }
grep -Eq "^count = 30000" keys.txt || fail "paper.toml's 30000 spheres not listed"
"$prefix/bin/silo" scene show hard_soft_20g > show.txt 2>&1 || { cat show.txt; fail "installed silo scene show hard_soft_20g (no .toml)"; }
grep -qF "$prefix/share/silo/scenes/hard_soft_20g.toml" show.txt || { head -3 show.txt; fail "not the installed hard_soft_20g.toml"; }
# The build tree's binary has no installed data: the same name is an unreadable file there (exit 2).
"$built_silo" run paper.toml --list-keys > built.txt 2>&1
[[ $? -eq 2 ]] || fail "the build tree's silo found paper.toml in $PWD"

# The installed tiny scene end to end, from this folder, with a cache of its own.
SILO_CACHE_DIR="$tmp/cache" "$prefix/bin/silo" -q run "$prefix/share/silo/examples/tiny.toml" --out run > run.log 2>&1 \
  || { cat run.log; fail "installed silo run tiny.toml"; }
for f in summary.json run.h5 movie.mp4; do [[ -s "run/$f" ]] || fail "run/$f missing or empty"; done
frames=$(ls run/frames/frame_*.png 2>/dev/null | wc -l)
[[ $frames -ge 2 ]] || fail "$frames frames"
commit=$(jq -r .silo_commit run/summary.json)
[[ "$version" == *"(commit $commit)" ]] || fail "summary.json's commit $commit is not in '$version'"
echo "ok: installed into $prefix; $version; paper.toml found by name; tiny run: $frames frames, movie, summary"
