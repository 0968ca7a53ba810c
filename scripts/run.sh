#!/bin/bash
# Builds libwrc and runs the main job: a contact solved by the CLI, then a short bench.
set -eu
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build >/dev/null
cmake --build build -j"$(nproc)" >/dev/null
echo "== wrc solve: 82 kN on CONTACT's check case, 1e-3 longitudinal creepage"
./build/wrc solve --load 82000 --young 2.0992e11 --poisson 0.28 --friction 0.3 \
    --curvatures 0.8464,2.406 --creepage 1e-3,0,0
echo "== bench --quick"
./build/bench --quick
