#!/usr/bin/env bash
# Set-up (scripts/setup.sh), then the whole test suite with ctest, then the
# sanitizer build's unit tests and fuzz targets (scripts/sanitize.sh, its own
# build folder build-sanitize/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
ctest --test-dir "${BUILD_DIR:-$root/build}" -j "$(nproc)" --output-on-failure
"$root/scripts/sanitize.sh"
