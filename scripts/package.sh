#!/usr/bin/env bash
# Builds the Debian package: installs what the build needs (scripts/setup.sh), configures a
# Release build without the tests in build-deb/ with Debian's hardening flags, builds it, packs
# it with cpack -G DEB and prints the .deb's path. --lintian also runs lintian on it.
# Install the result with: sudo apt install ./build-deb/diaphane_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
run_lintian=0
[ "${1:-}" = "--lintian" ] && run_lintian=1
bash scripts/setup.sh >&2
jobs="${DIAPHANE_JOBS:-2}"
build="${DIAPHANE_PACKAGE_DIR:-build-deb}"

# dpkg-buildflags with every hardening feature (fortify, stack protector, relro, bindnow); no -g,
# since the package ships stripped binaries and has no -dbgsym companion.
export DEB_BUILD_MAINT_OPTIONS="hardening=+all"
nodebug() { dpkg-buildflags --get "$1" | sed -E 's/(^| )-g( |$)/ /'; }
cppflags=$(dpkg-buildflags --get CPPFLAGS)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDIAPHANE_BUILD_TESTS=OFF \
    -DCMAKE_C_FLAGS="$cppflags $(nodebug CFLAGS)" \
    -DCMAKE_CXX_FLAGS="$cppflags $(nodebug CXXFLAGS)" \
    -DCMAKE_EXE_LINKER_FLAGS="$(dpkg-buildflags --get LDFLAGS)" >&2
cmake --build "$build" -j"$jobs" >&2

rm -f "$build"/diaphane_*.deb
(cd "$build" && cpack -G DEB) >&2
deb=$(ls "$build"/diaphane_*.deb)
if [ "$run_lintian" = 1 ]; then
    lintian --display-info --pedantic "$deb" >&2 || true
fi
echo "$(pwd)/$deb"
