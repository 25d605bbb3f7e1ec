#!/usr/bin/env bash
# The main job on a shipped example: installs what is missing, builds, and
# meshes examples/in2d/lshape_two_materials.in2d (an L-shape of two
# materials with different maxh) into out/, printing the summary. The CSG
# (3D) stages are not behind `mesher` yet; README, Status, says what is.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
mkdir -p out
echo
build/bin/rulec --check rules/*.rules
build/bin/mesher examples/in2d/lshape_two_materials.in2d \
  -o out/lshape.vol -o out/lshape.vtu -o out/lshape.msh --report out/lshape.json
