#!/usr/bin/env bash
# Installs what Diaphane needs, builds it (Release) and runs the main job on the built-in demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
out="${DIAPHANE_DEMO_OUT:-$PWD/build/demo-head.png}"
./build/app/diaphane-cli render --phantom head --color --method phong --size 512x512 --out "$out" >/dev/null
echo "demo render written to: $out"
