#!/usr/bin/env bash
# Installs what is missing, configures once (CMake, Release) and builds incrementally.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${POLEGUARD_BUILD_DIR:-$root/build}
"$root/scripts/install_deps.sh"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build_dir" -j"$(nproc)" -- --no-print-directory
