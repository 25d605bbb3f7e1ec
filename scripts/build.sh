#!/usr/bin/env bash
# Configures and builds into build/ (Release). Used by the two README commands.
set -euo pipefail
cd "$(dirname "$0")/.."
gen=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null; then gen=(-G Ninja); fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${gen[@]}" "$@" >/dev/null
cmake --build build -j2
