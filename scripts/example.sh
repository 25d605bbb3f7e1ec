#!/usr/bin/env bash
# The main job on a shipped example: installs what is missing, builds, and
# runs it. No meshing stage is wired into `mesher` yet, so this runs the
# rule compiler's proofs on the shipped rule sets and says so; README
# follows each stage as it lands.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
echo
echo "No meshing stage is wired into build/bin/mesher yet; checking the shipped rules instead:"
build/bin/rulec --check rules/*.rules
total=$(build/bin/rulec --check rules/*.rules | awk '{n += $2} END {print n}')
echo
echo "Summary: rulec proved $total rules (triangles and tetrahedra) in reference position:" \
     "positively oriented elements of at least the stated quality, elements exactly filling" \
     "the region between the deleted and the new front, elements and new points inside convex" \
     "free zones that contain the base element, no duplicates. The build compiled them into" \
     "build/generated/rules/*_rules.{h,cpp} (tables and inlined matchers)."
