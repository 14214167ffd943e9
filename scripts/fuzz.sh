#!/usr/bin/env bash
# The fuzzers (docs/testing.md, "Fuzzing"): builds model/ and tests/fuzz with clang, AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer in a build folder of their own, then runs each target for a
# bounded number of inputs from its seed corpus (tests/fuzz/corpus/TARGET, copied, so the tree stays
# as it is). A crash, a sanitizer report, an input slower than 10 s or using more than 2 GiB fails
# the run and leaves the input in the build folder (fuzz/TARGET/crash-*), to become a test.
#   scripts/fuzz.sh [RUNS] [SECONDS]    (default 20000 inputs per target, at most 90 s each)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-20000}
seconds=${2:-90}
build_dir=${GRASPWRIGHT_FUZZ_DIR:-build-fuzz}
# ccache keys paths relative to the checkout, so that a fresh clone elsewhere reuses what was compiled.
export CCACHE_BASEDIR="$PWD"
bash scripts/install-deps.sh
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRASPWRIGHT_FUZZ=ON >/dev/null
cmake --build "$build_dir" --target fuzz_xml_documents fuzz_database fuzz_urdf fuzz_mesh fuzz_exchange fuzz_library fuzz_devices fuzz_json_inputs
suppressions="$PWD/tests/sanitizers/lsan.supp" # leaks inside libraries, not ours
status=0
for target in fuzz_xml_documents fuzz_database fuzz_urdf fuzz_mesh fuzz_exchange fuzz_library fuzz_devices fuzz_json_inputs; do
    work="$build_dir/fuzz/$target"
    rm -rf "$work"
    mkdir -p "$work/corpus"
    cp tests/fuzz/corpus/$target/* "$work/corpus/"
    started=$(date +%s)
    if (cd "$work" && LSAN_OPTIONS="suppressions=$suppressions" "../../tests/fuzz/$target" -runs="$runs" -max_total_time="$seconds" -timeout=10 \
            -rss_limit_mb=2048 -max_len=65536 -seed=1 corpus > log.txt 2>&1); then
        done_line=$(grep -o "Done [0-9]* runs in [0-9]* second" "$work/log.txt" || true)
        echo "fuzz.sh: $target: ${done_line:-no summary} ($(( $(date +%s) - started )) s), no crash" >&2
    else
        echo "fuzz.sh: $target FAILED; its log and input are in $work:" >&2
        tail -40 "$work/log.txt" >&2
        status=1
    fi
done
exit $status
