#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs ctest.
# Extra arguments go to ctest, e.g. scripts/test.sh -LE slow (skip slow tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh --tools
scripts/build.sh
ctest --test-dir build --output-on-failure -j2 "$@"
scripts/robustness.sh  # sanitizer and fuzz jobs (issue 9); MESHER_SKIP_ROBUSTNESS=1 skips locally
