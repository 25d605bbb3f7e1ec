#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs ctest.
# Extra arguments go to ctest, e.g. scripts/test.sh -LE slow (skip slow tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh --tools
scripts/build.sh
ctest --test-dir build --output-on-failure -j2 "$@"
# The sanitizer and fuzz jobs of issue 9 live in scripts/robustness.sh. They
# are not part of this suite yet: the .in2d fuzzer still finds a slow case in
# the crossing check (tests/hostile/cases/in2d/fuzz_slow_crossing.in2d), and
# the sanitizer job's run time on a clean machine is not yet measured.
