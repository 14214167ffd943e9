#!/usr/bin/env bash
# The README's start command: installs what is missing, builds, and opens the GUI on the bundled
# samples (the trident hand over a pen on a table, and the sample grasp database of that hand). Any
# arguments replace them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${GRASPWRIGHT_BUILD_DIR:-build}
if [[ $# -eq 0 ]]; then
    set -- resources/samples/pen_grasp.gwworld.xml resources/databases/sample
fi
exec "$build_dir/app/graspwright" "$@"
