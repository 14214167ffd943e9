#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test with ctest. The
# whole suite runs inside one Xvfb server so that the on-screen GUI tests have a display; the
# offscreen tests unset DISPLAY themselves and prove they need none.
set -euo pipefail
cd "$(dirname "$0")/.."
started=$(date +%s)
bash scripts/build.sh "$@"
built=$(date +%s)
build_dir=${GRASPWRIGHT_BUILD_DIR:-build}
# For a sanitizer build: leaks inside third-party libraries that LeakSanitizer would report.
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
echo "test.sh: build finished in $((built - started)) s" >&2
xvfb-run -a -s "-screen 0 1280x1024x24" \
    ctest --test-dir "$build_dir" --output-on-failure --timeout 300 -j2
