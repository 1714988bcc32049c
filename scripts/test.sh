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

# The file readers under libFuzzer (clang, AddressSanitizer + UBSan): DICOM, NRRD and slice
# stacks, each for a bounded time from a generated seed corpus (plus Debian's pydicom files for
# DICOM). A crash, leak, sanitizer report or non-diaphane::Error exception fails the run and
# leaves the input in build-fuzz/artifacts/. A single allocation may exceed the 2 GB RSS limit:
# DCMTK reserves an element's declared length before it finds the file too short (untouched
# memory; tests/io/data/fuzz-dicom-huge-element.dcm), so only real memory use fails the run.
if [ "${DIAPHANE_SKIP_FUZZ:-0}" != "1" ]; then
    fuzz_flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
    cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDIAPHANE_FUZZ=ON \
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
        -DCMAKE_C_FLAGS="$fuzz_flags" -DCMAKE_CXX_FLAGS="$fuzz_flags"
    cmake --build build-fuzz -j"$jobs" --target fuzz_dicom fuzz_nrrd fuzz_slices diaphane_fuzz_seeds
    rm -rf build-fuzz/seeds
    build-fuzz/tests/fuzz/diaphane_fuzz_seeds build-fuzz/seeds
    mkdir -p build-fuzz/artifacts
    pydicom=/usr/lib/python3/dist-packages/pydicom/data/test_files
    for target in dicom nrrd slices; do
        corpus=build-fuzz/corpus/$target
        mkdir -p "$corpus"
        extra=()
        if [ "$target" = dicom ] && [ -d "$pydicom" ]; then extra+=("$pydicom"); fi
        LSAN_OPTIONS=suppressions=tests/fuzz/lsan.supp \
        ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
            "build-fuzz/tests/fuzz/fuzz_$target" -max_total_time="${DIAPHANE_FUZZ_SECONDS:-60}" \
            -rss_limit_mb=2048 -malloc_limit_mb=8192 -max_len=262144 -timeout=20 \
            -print_final_stats=1 \
            -artifact_prefix="build-fuzz/artifacts/$target-" \
            "$corpus" "build-fuzz/seeds/$target" "${extra[@]}" 2>&1 | tail -n 25
    done
fi
