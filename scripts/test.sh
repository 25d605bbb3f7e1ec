#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs ctest.
# Extra arguments go to ctest, e.g. scripts/test.sh -LE slow (skip slow tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh --tools
scripts/build.sh
ctest --test-dir build --output-on-failure -j2 "$@"
