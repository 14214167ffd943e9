#!/usr/bin/env bash
# Installs what is missing, then configures and builds Graspwright (Release, ccache) in ./build.
# Extra arguments go to CMake's configure step, e.g. -DGRASPWRIGHT_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${GRASPWRIGHT_BUILD_DIR:-build}
# ccache keys paths relative to the checkout, so that a fresh clone elsewhere reuses what was compiled.
export CCACHE_BASEDIR="$PWD"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build_dir"
