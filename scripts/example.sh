#!/usr/bin/env bash
# The main job on shipped examples: installs what is missing, builds, proves
# the rules, meshes examples/in2d/lshape_two_materials.in2d (an L-shape of
# two materials with different maxh) and the paper's first CSG example
# (examples/csg/p1_cylsphere.geo, a cylinder and a sphere, at the paper's
# h = 25) and second (examples/csg/p2_tool.geo, at the paper's h = 20) into
# out/, printing progress and the summaries.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
mkdir -p out
echo
build/bin/rulec --check rules/*.rules
build/bin/mesher examples/in2d/lshape_two_materials.in2d \
  -o out/lshape.vol -o out/lshape.vtu -o out/lshape.msh --report out/lshape.json
echo
build/bin/mesher examples/csg/p1_cylsphere.geo -h 25 \
  -o out/p1.vol -o out/p1.vtu -o out/p1.msh --report out/p1.json
echo
build/bin/mesher examples/csg/p2_tool.geo -h 20 \
  -o out/p2.vol -o out/p2.vtu -o out/p2.msh --report out/p2.json
