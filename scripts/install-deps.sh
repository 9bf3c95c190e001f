#!/usr/bin/env bash
# Installs the Debian 12 packages silo needs; does nothing when they are all present.
# Run as root (or with sudo). Only Debian's package registry is needed.
set -euo pipefail
# Not listed: libfftw3-dev (analysis/ takes its FFT from Eigen, unsupported/Eigen/FFT with its built-in
# kissfft) and libfmt-dev (no silo source includes fmt; VTK's headers use it, and libvtk9-dev depends on it).
packages=(
  build-essential cmake pkgconf                          # toolchain
  libgtest-dev libgmock-dev libbenchmark-dev             # tests
  libeigen3-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev  # engine, scene files, CLI
  libhdf5-dev hdf5-tools                                 # the run store
  libosmesa6-dev libvtk9-dev libpng-dev libfreetype-dev fonts-dejavu-core ffmpeg   # headless rendering and movies
  libimgui-dev libglfw3-dev xvfb xauth                   # the GUI and its test under a virtual display
  lammps openmpi-bin jq python3                          # the reference peer and the scripts of bench/
  python3-numpy python3-h5py                             # bench/lammps/record_spacetime.sh: LAMMPS spacetimes as HDF5
  python3-xarray python3-h5netcdf python3-matplotlib     # docs/python.md's example (ctest python_read_run_example)
  dpkg-dev file                                          # the .deb: dpkg-shlibdeps finds its Depends (cmake/package_deb.cmake)
  clang-14 libclang-rt-14-dev libomp-14-dev              # make fuzz: libFuzzer targets (fuzz/), clang's OpenMP
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq "${missing[@]}"
