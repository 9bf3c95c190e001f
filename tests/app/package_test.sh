#!/usr/bin/env bash
# `cpack -G DEB` gives silo_<version>_amd64.deb (docs/packaging.md), checked with dpkg-deb: Package silo,
# Version = silo --version's, Section science, Depends with the HDF5, VTK, OSMesa and libgomp libraries
# (dpkg-shlibdeps) and ffmpeg and fonts-dejavu-core (added by hand); the files under /usr; and the
# packaged binary itself reports the build's version and commit.
#   package_test.sh CPACK BUILD_DIR BUILT_SILO
set -uo pipefail
cpack="$1"; build="$2"; built_silo="$3"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$cpack" -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" > "$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log"; fail "cpack"; }
# Asked after cpack: its preinstall step brings the build up to date first (a new commit relinks silo).
line=$("$built_silo" --version) || fail "silo --version"
version=$(echo "$line" | awk '{print $2}')
deb="$tmp/silo_${version}_amd64.deb"
[[ -f "$deb" ]] || { ls "$tmp"; fail "no silo_${version}_amd64.deb"; }

field() { dpkg-deb -f "$deb" "$1"; }
[[ "$(field Package)" == silo ]] || fail "Package: $(field Package)"
[[ "$(field Version)" == "$version" ]] || fail "Version: $(field Version), silo --version says $version"
[[ "$(field Architecture)" == amd64 ]] || fail "Architecture: $(field Architecture)"
[[ "$(field Section)" == science ]] || fail "Section: $(field Section)"
[[ -n "$(field Maintainer)" ]] || fail "no Maintainer"
depends=$(field Depends)
# Each name as a whole package name in the comma-separated list (libhdf5-103-1, libvtk9.1, ...).
for want in 'libhdf5-[0-9a-z.-]+' 'libvtk9[0-9.]*' 'libosmesa6' 'libgomp1' 'ffmpeg' 'fonts-dejavu-core'; do
  echo "$depends" | tr ',' '\n' | sed 's/^ *//; s/ .*//' | grep -Eqx "$want" || fail "Depends lacks $want: $depends"
done

dpkg-deb -c "$deb" > "$tmp/files.txt" || fail "dpkg-deb -c"
for f in ./usr/bin/silo ./usr/share/silo/scenes/default.toml ./usr/share/silo/scenes/paper.toml \
         ./usr/share/silo/sweeps/quick.toml ./usr/share/silo/examples/tiny.toml ./usr/share/doc/silo/README.md; do
  grep -q " $f\$" "$tmp/files.txt" || fail "the package lacks $f"
done

# The packaged binary, unpacked: same version and commit as the build's.
dpkg-deb -x "$deb" "$tmp/root" || fail "dpkg-deb -x"
[[ "$("$tmp/root/usr/bin/silo" --version)" == "$line" ]] || fail "packaged silo says '$("$tmp/root/usr/bin/silo" --version)', the build '$line'"
echo "ok: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB; Depends: $depends"
