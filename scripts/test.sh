#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs ctest.
# Extra arguments go to ctest, e.g. scripts/test.sh -LE slow (skip slow tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh --tools
scripts/build.sh
ctest --test-dir build --output-on-failure -j2 "$@"
# The sanitizer, sanitized-meshing and fuzz jobs of issue 9 live in
# scripts/robustness.sh; .ci/run runs it after this suite.
