#!/usr/bin/env bash
# Installs what Diaphane needs, builds it with its tests and runs the whole suite (GL and GUI
# tests under xvfb-run), then the core tests again under AddressSanitizer + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs="${DIAPHANE_JOBS:-2}"

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build --output-on-failure -j"$jobs"

if [ "${DIAPHANE_SKIP_SANITIZERS:-0}" != "1" ]; then
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDIAPHANE_SANITIZE=ON
    cmake --build build-asan -j"$jobs" --target core_tests
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        ctest --test-dir build-asan --output-on-failure -j"$jobs" -L core
fi

# The file readers under libFuzzer, a fixed seed and number of inputs (scripts/fuzz.sh).
if [ "${DIAPHANE_SKIP_FUZZ:-0}" != "1" ]; then
    bash scripts/fuzz.sh
fi
