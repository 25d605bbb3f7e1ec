#!/usr/bin/env bash
# Robustness steps of the test suite (issue 9), run by scripts/test.sh after
# ctest, so CI (.ci/run) runs them too:
#   1. sanitizer job: build-asan (Debug, -DMESHER_SANITIZE=ON: ASan + UBSan),
#      ctest there on the fast tests (label "fast"; the "slow" ones are left
#      out to keep this step near 10 minutes on 2 cores); must be clean.
#   2. fuzz job: build-fuzz (clang++, -DMESHER_FUZZ=ON), each libFuzzer
#      target in fuzz/ for MESHER_FUZZ_SECONDS (default 60) from a temporary
#      copy of its seed corpus; any crash, leak, timeout or sanitizer report
#      fails the step (its reproducer is kept under $MESHER_FUZZ_ARTIFACTS,
#      default build-fuzz/artifacts, and becomes a case in tests/hostile/).
# Prints one summary line per step and exits non-zero if any failed.
#
# Environment:
#   MESHER_SKIP_ROBUSTNESS=1   skip everything (local runs; CI sets CI=true
#                              and this is ignored there)
#   MESHER_SKIP_ASAN=1, MESHER_SKIP_FUZZ=1   skip one step (not in CI)
#   MESHER_FUZZ_SECONDS=N      time per fuzz target (default 60)
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

in_ci=false
[ "${CI:-}" = "true" ] && in_ci=true
if ! $in_ci && [ "${MESHER_SKIP_ROBUSTNESS:-0}" = "1" ]; then
  echo "robustness: skipped (MESHER_SKIP_ROBUSTNESS=1)"
  exit 0
fi
skip_asan=false skip_fuzz=false
if ! $in_ci; then
  [ "${MESHER_SKIP_ASAN:-0}" = "1" ] && skip_asan=true
  [ "${MESHER_SKIP_FUZZ:-0}" = "1" ] && skip_fuzz=true
fi
seconds=${MESHER_FUZZ_SECONDS:-60}
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
summary=()
failed=0
step_start=0
begin() { step_start=$(date +%s); echo "robustness: == $1 =="; }
finish() {  # finish NAME STATUS DETAIL
  local t=$(( $(date +%s) - step_start ))
  summary+=("robustness: $1: $2 (${t}s) $3")
  [ "$2" = "ok" ] || failed=1
}

# --- 1. sanitizer job ---------------------------------------------------------
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
if $skip_asan; then
  summary+=("robustness: asan+ubsan: skipped (MESHER_SKIP_ASAN=1)")
else
  begin "asan+ubsan: build-asan, ctest -L fast"
  if cmake -S . -B build-asan "${gen[@]}" -DCMAKE_BUILD_TYPE=Debug -DMESHER_SANITIZE=ON \
       -DMESHER_BUILD_BENCH=OFF >/dev/null &&
     cmake --build build-asan -j2 &&
     ctest --test-dir build-asan --output-on-failure -j2 -L fast; then
    finish "asan+ubsan" ok "(subset: all tests labelled fast, i.e. without Slow in the name)"
  else
    finish "asan+ubsan" FAILED "(see the ctest output above)"
  fi
fi

# --- 2. fuzz job ----------------------------------------------------------------
# target:seed globs (relative to the repo; fuzz_mesh_readers' seeds are
# written by make_mesh_seeds).
fuzzers=(
  "fuzz_rules:rules/*.rules tests/rules/broken/*.rules"
  "fuzz_csg:examples/csg/*.geo"
  "fuzz_in2d:examples/in2d/*.in2d"
  "fuzz_mesh_readers:"
)
need_clang() {
  command -v clang++ >/dev/null && ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a \
    >/dev/null 2>&1 && return 0
  local SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "robustness: installing clang and libclang-rt-14-dev" >&2
  $SUDO apt-get update -qq >/dev/null
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    clang libclang-rt-14-dev >/dev/null
}
if $skip_fuzz; then
  summary+=("robustness: fuzz: skipped (MESHER_SKIP_FUZZ=1)")
else
  begin "fuzz: build-fuzz, ${seconds}s per target"
  artifacts=${MESHER_FUZZ_ARTIFACTS:-$root/build-fuzz/artifacts}
  work=$(mktemp -d "${TMPDIR:-/tmp}/mesher_fuzz.XXXXXX")
  trap 'rm -rf "$work"' EXIT
  names=()
  for f in "${fuzzers[@]}"; do names+=("${f%%:*}"); done
  if need_clang &&
     cmake -S . -B build-fuzz "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
       -DMESHER_FUZZ=ON -DMESHER_BUILD_TESTS=OFF -DMESHER_BUILD_BENCH=OFF >/dev/null &&
     cmake --build build-fuzz -j2 --target "${names[@]}" make_mesh_seeds; then
    mkdir -p "$artifacts"
    bad=()
    # Two targets at a time (2 cores); each writes its own log.
    run_one() {  # run_one NAME SEEDS...
      local name=$1; shift
      local corpus="$work/$name"
      mkdir -p "$corpus"
      if [ "$name" = fuzz_mesh_readers ]; then
        build-fuzz/bin/make_mesh_seeds "$corpus" || return 1
      else
        cp $* "$corpus"/ || return 1
      fi
      # -timeout: one input taking over 10 s is a hang; -rss_limit_mb: a
      # blow-up of memory is a finding too. ASan reports leaks at exit.
      build-fuzz/bin/"$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$artifacts/$name-" "$corpus" \
        >"$work/$name.log" 2>&1
    }
    pids=()
    i=0
    for f in "${fuzzers[@]}"; do
      name=${f%%:*}
      seeds=${f#*:}
      run_one "$name" $seeds &
      pids+=("$!")
      i=$((i + 1))
      if [ $((i % 2)) -eq 0 ] || [ "$i" -eq "${#fuzzers[@]}" ]; then
        for k in "${!pids[@]}"; do
          n=${names[$((i - ${#pids[@]} + k))]}
          if ! wait "${pids[$k]}"; then
            bad+=("$n")
            echo "robustness: $n failed; the end of its log:"
            tail -n 60 "$work/$n.log"
          else
            echo "robustness: $n: $(grep -E '^Done [0-9]+ runs' "$work/$n.log" | tail -1)"
          fi
        done
        pids=()
      fi
    done
    if [ ${#bad[@]} -eq 0 ]; then
      finish fuzz ok "(${names[*]}: no crash, leak or timeout)"
    else
      finish fuzz FAILED "(${bad[*]}; reproducers in $artifacts)"
    fi
  else
    finish fuzz FAILED "(could not build the fuzz targets)"
  fi
fi

echo
for line in "${summary[@]}"; do echo "$line"; done
exit $failed
