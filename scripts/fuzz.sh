#!/usr/bin/env bash
# The file readers under libFuzzer (clang, AddressSanitizer + UBSan): DICOM, NRRD, slice
# stacks and the other headers (NIfTI, MetaImage, MGH), from a generated seed corpus (plus Debian's pydicom files for DICOM). A crash, leak,
# sanitizer report or non-diaphane::Error exception fails the run and leaves the input in
# build-fuzz/artifacts/.
#
#   scripts/fuzz.sh            what the test suite runs: a fixed seed and a fixed number of
#                              inputs per target, so a run here repeats exactly what CI ran
#   scripts/fuzz.sh --explore [SECONDS]
#                              a fresh random seed and a time limit per target (default 600 s),
#                              keeping the corpus in build-fuzz/corpus/ between runs: how new
#                              findings are made; each goes into tests/io/data/ with its fix
#
# A single allocation may exceed the 2 GB RSS limit: DCMTK reserves an element's declared
# length before it finds the file too short (untouched memory;
# tests/io/data/fuzz-dicom-huge-element.dcm), so only real memory use fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${DIAPHANE_JOBS:-2}"
mode=fixed
seconds=600
if [ "${1:-}" = "--explore" ]; then
    mode=explore
    seconds="${2:-600}"
fi

fuzz_flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDIAPHANE_FUZZ=ON \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_FLAGS="$fuzz_flags" -DCMAKE_CXX_FLAGS="$fuzz_flags"
cmake --build build-fuzz -j"$jobs" --target fuzz_dicom fuzz_nrrd fuzz_slices fuzz_headers diaphane_fuzz_seeds
rm -rf build-fuzz/seeds
build-fuzz/tests/fuzz/diaphane_fuzz_seeds build-fuzz/seeds
mkdir -p build-fuzz/artifacts
pydicom=/usr/lib/python3/dist-packages/pydicom/data/test_files

# Inputs per target in the fixed run: dicom and nrrd about 45 s each, slices about 10 s on a
# 2-core machine (slices slows sharply past 30000: 100000 took 4 min).
declare -A runs=([dicom]=12000 [nrrd]=250000 [slices]=30000 [headers]=40000)
for target in dicom nrrd slices headers; do
    inputs=()
    if [ "$mode" = explore ]; then
        mkdir -p "build-fuzz/corpus/$target"
        inputs+=("build-fuzz/corpus/$target")
        limit=(-max_total_time="$seconds")
    else
        # A fresh, empty corpus so that the run depends on the seeds alone.
        rm -rf "build-fuzz/fixed/$target"
        mkdir -p "build-fuzz/fixed/$target"
        inputs+=("build-fuzz/fixed/$target")
        limit=(-seed=1 -runs="${runs[$target]}" -max_total_time=300)
    fi
    inputs+=("build-fuzz/seeds/$target")
    if [ "$target" = dicom ] && [ -d "$pydicom" ]; then inputs+=("$pydicom"); fi
    # The whole log stays in build-fuzz/; a failure prints its report from the first line of
    # the sanitizer's or libFuzzer's message, so the top of the stack is not cut off.
    log="build-fuzz/$target.log"
    status=0
    LSAN_OPTIONS=suppressions=tests/fuzz/lsan.supp \
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "build-fuzz/tests/fuzz/fuzz_$target" "${limit[@]}" \
        -rss_limit_mb=2048 -malloc_limit_mb=8192 -max_len=262144 -timeout=20 \
        -print_final_stats=1 \
        -artifact_prefix="build-fuzz/artifacts/$target-" \
        "${inputs[@]}" >"$log" 2>&1 || status=$?
    if [ "$status" -ne 0 ]; then
        echo "fuzz_$target failed (exit $status); report from $log:"
        sed -n '/ERROR\|runtime error\|ALARM/,$p' "$log" | head -n 150
        exit "$status"
    fi
    echo "fuzz_$target: $(grep -E '^Done' "$log" || echo 'done')"
done
