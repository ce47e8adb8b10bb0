#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages), configures and builds
# heartloop (Release) in build/: every target, or only the targets named as
# arguments (run-demo.sh: `setup.sh heartloop`, the executable alone).
# Idempotent: installed packages, an existing configuration and up-to-date
# targets are skipped.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}

packages=(
  cmake g++ make pkg-config git
  libdeal.ii-dev openmpi-bin          # FE core: p4est, Trilinos, MPI, ParameterHandler
  libopenblas0-serial                 # BLAS for MUMPS (the reference BLAS is ~3x slower)
  libvtk9-dev                         # data: VTU/PVD, surfaces (3D modules)
  libosmesa6-dev libimgui-dev libstb-dev libpng-dev fonts-dejavu-core
  libeigen3-dev libgmsh-dev gmsh      # geometry (3D modules)
  libcli11-dev nlohmann-json3-dev
  ffmpeg                              # heartloop movie (MP4 of the frames)
  chromium python3                     # the replay's browser and server tests
  libgtest-dev libbenchmark-dev clang-format
  clang libclang-rt-14-dev llvm       # ASan/UBSan/libFuzzer, llvm-symbolizer: scripts/sanitize.sh, fuzz.sh
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DHEARTLOOP_WERROR=ON >&2
fi
if [ $# -gt 0 ]; then
  cmake --build "$build" -j "$(nproc)" --target "$@" >&2
else
  cmake --build "$build" -j "$(nproc)" >&2
fi
