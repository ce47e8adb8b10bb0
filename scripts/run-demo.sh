#!/usr/bin/env bash
# Set-up (scripts/setup.sh, building the executable only: no tests), then
# the default scene, scenes/demo.prm: a heartbeat of the coupled 3D-0D
# model on a coarse biventricle after the paper's limit-cycle procedure (two
# beats, the 0D emulators, the reported beat), on every core (about 31
# minutes on 2; --oversubscribe: nproc may count hardware threads).
# The last line printed is the output folder, with
# report.md, plots/, images/ and electromechanics.pvd (ParaView).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" heartloop
cd "$root"
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
mpirun --oversubscribe -np "$(nproc)" "${BUILD_DIR:-$root/build}/heartloop" run scenes/demo.prm
