#!/usr/bin/env bash
# Regenerates the pictures of docs/guide.md in the offscreen mode, from the project's root after a
# build in build/ (or GRASPWRIGHT_BUILD_DIR): the guide's steps by scripts/make_guide_screenshots.js,
# then Refine All and the paper's study, which the tests of those dialogs picture as they run.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${GRASPWRIGHT_BUILD_DIR:-build}
rm -rf "$build/guide-db"
"$build/app/graspwright" --offscreen --size 1280x800 --script scripts/make_guide_screenshots.js
pictures=$(mktemp -d)
trap 'rm -rf "$pictures"' EXIT
GW_REFINE_ALL_SCREENSHOT="$PWD/docs/images/refine-all.png" ctest --test-dir "$build" -R '^test_refine_all$' --output-on-failure
GW_SCREENSHOT_DIR="$pictures" ctest --test-dir "$build" -R '^test_study_dialog$' --output-on-failure
cp "$pictures/study_paper.png" docs/images/study-paper.png
echo "make_guide_screenshots: docs/images/guide-*.png, refine-all.png and study-paper.png written" >&2
