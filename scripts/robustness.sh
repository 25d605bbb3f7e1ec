#!/usr/bin/env bash
# Robustness steps of CI (issue 9), to run after scripts/test.sh in .ci/run.
# Deterministic: fixed fuzzer seeds and run counts (no time limits), fixed
# inputs with expected outcomes; the result does not depend on machine load.
#   1. asan+ubsan: build-asan (Debug asserts, -O1, -DMESHER_SANITIZE=ON:
#      AddressSanitizer + UndefinedBehaviorSanitizer, halt on the first
#      report), then the robustness subset of the tests there: the test
#      executables of the parsers, predicates and checks (geom, geom2d, csg,
#      edges, io, mesh, check, rules, hostile -- the hostile cases,
#      degeneracies (tests/hostile/degenerate/: about 30 runs of the
#      sanitized mesher to the volume mesh or its error), shared solid
#      subtrees, determinism; the 100 MB file is *Slow*, left out), fast
#      tests only (gtest filter -*Slow*, as ctest's label "fast"). The
#      meshing folders (front2d, front3d, improve, surface, app) are left
#      out for time; their code runs under the sanitizers in 2 and through
#      test_hostile's mesher runs (build-asan/bin/mesher).
#   2. examples under asan+ubsan: build-asan/bin/mesher meshes every shipped
#      .in2d example (plane pipeline to the end) and runs every shipped .geo
#      example to MESHER_CSG_STAGE (default edges); then a subset through
#      the volume stage (surface, tetrahedral front, improvement, checks):
#      examples/csg/cube.geo at its own h, examples/csg/p1_cylsphere.geo at
#      -h 25 and the degenerate cases tests/hostile/degenerate/
#      tangent_spheres.geo and boxes_edge_two_domains.geo at -h 0.5 (each
#      under 1 s of CPU in Release; the whole .geo set through the volume
#      stage would not fit the CI time under ASan). Each run must exit 0
#      with no sanitizer report, within `timeout 600`.
#   3. fuzz: build-fuzz (clang++, -DMESHER_FUZZ=ON), each libFuzzer target in
#      fuzz/ for MESHER_FUZZ_RUNS inputs (default 20000) with -seed=1 from a
#      temporary copy of its seed corpus; any crash, leak, timeout (30 s per
#      input), memory blow-up or sanitizer report fails the step (the
#      reproducer is kept under $MESHER_FUZZ_ARTIFACTS, default
#      build-fuzz/artifacts, and becomes a case in tests/hostile/).
#   4. tsan: build-tsan (-O1 -g -fsanitize=thread, mesher only) meshes three
#      multi-domain inputs and one domain split into cells (--regions 2)
#      with --threads 1 and 2 (the threaded paths of the volume front): no
#      ThreadSanitizer report, and the same .vol.
# Prints one summary line per step (wall and user CPU seconds) and exits
# non-zero if any failed.
#
# Environment:
#   MESHER_SKIP_ROBUSTNESS=1   skip everything (local runs only: when CI=true
#                              it is ignored, .ci/run always runs this)
#   MESHER_SKIP_ASAN=1, MESHER_SKIP_FUZZ=1, MESHER_SKIP_TSAN=1
#                              skip steps 1+2, 3 or 4 (not in CI)
#   MESHER_FUZZ_RUNS=N         inputs per fuzz target (default 20000)
#   MESHER_CSG_STAGE=S         last stage for the .geo examples (default edges)
#   MESHER_ASAN_FOLDERS="a b"  test folders for step 1, MESHER_SKIP_EXAMPLES=1
#                              skips step 2 (both for trying the script
#                              locally; not in CI)
set -uo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

in_ci=false
[ "${CI:-}" = "true" ] && in_ci=true
if ! $in_ci && [ "${MESHER_SKIP_ROBUSTNESS:-0}" = "1" ]; then
  echo "robustness: skipped (MESHER_SKIP_ROBUSTNESS=1)"
  exit 0
fi
skip_asan=false skip_fuzz=false skip_tsan=false
if ! $in_ci; then
  [ "${MESHER_SKIP_ASAN:-0}" = "1" ] && skip_asan=true
  [ "${MESHER_SKIP_FUZZ:-0}" = "1" ] && skip_fuzz=true
  [ "${MESHER_SKIP_TSAN:-0}" = "1" ] && skip_tsan=true
fi
runs=${MESHER_FUZZ_RUNS:-20000}
csg_stage=${MESHER_CSG_STAGE:-edges}
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
summary=()
failed=0
step_start=0
# user CPU seconds of this shell's finished children so far (the builtin
# times, run in this shell: a $(...) subshell would count its own children)
times_file=$(mktemp)
cpu_now() {
  times >"$times_file"
  awk 'NR == 2 { split($1, m, "m"); sub("s", "", m[2]); print m[1] * 60 + m[2] }' "$times_file"
}
begin() { step_start=$(date +%s); cpu_now >"$times_file.start"; echo "robustness: == $1 =="; }
finish() {  # finish NAME STATUS DETAIL
  local t=$(( $(date +%s) - step_start ))
  local u
  cpu_now >"$times_file.end"
  u=$(awk 'NR == FNR { b = $1; next } { printf "%.0f", $1 - b }' "$times_file.start" "$times_file.end")
  summary+=("robustness: $1: $2 (${t} s wall, ${u} s user CPU) $3")
  [ "$2" = "ok" ] || failed=1
}

# --- 1. sanitizer job ---------------------------------------------------------
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
asan_folders="geom geom2d csg edges io mesh check rules hostile"
skip_examples=false
if ! $in_ci; then  # local only: a smaller subset for trying this script
  asan_folders=${MESHER_ASAN_FOLDERS:-$asan_folders}
  [ "${MESHER_SKIP_EXAMPLES:-0}" = "1" ] && skip_examples=true
fi
if $skip_asan; then
  summary+=("robustness: asan+ubsan: skipped (MESHER_SKIP_ASAN=1)")
else
  begin "asan+ubsan: build-asan, fast tests of test_{${asan_folders// /,}}"
  targets=()
  $skip_examples || targets+=(mesher)
  for f in $asan_folders; do targets+=("test_$f"); done
  logs=$(mktemp -d "${TMPDIR:-/tmp}/mesher_asan.XXXXXX")
  if cmake -S . -B build-asan "${gen[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Debug \
       -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DMESHER_SANITIZE=ON -DMESHER_BUILD_BENCH=OFF >/dev/null &&
     cmake --build build-asan -j2 --target "${targets[@]}"; then
    # Each test executable with its fast tests (the ctest label "fast" is
    # gtest's -*Slow*), two at a time (2 cores), each bounded by 20 minutes.
    printf '%s\n' $asan_folders | xargs -P 2 -I{} sh -c \
      'timeout 1200 build-asan/bin/test_{} --gtest_filter=-*Slow* >"$0/{}.log" 2>&1; echo $? >"$0/{}.rc"' "$logs"
    bad=()
    for f in $asan_folders; do
      rc=$(cat "$logs/$f.rc" 2>/dev/null || echo missing)
      if [ "$rc" != 0 ]; then
        bad+=("test_$f")
        echo "robustness: build-asan/bin/test_$f exited with $rc; the end of its log:"
        tail -n 80 "$logs/$f.log"
      else
        echo "robustness: test_$f: $(grep -E '^\[  PASSED  \]' "$logs/$f.log")"
      fi
    done
    if [ ${#bad[@]} -eq 0 ]; then
      finish "asan+ubsan" ok "(fast tests of test_{${asan_folders// /,}})"
    else
      finish "asan+ubsan" FAILED "(${bad[*]})"
    fi
  else
    finish "asan+ubsan" FAILED "(could not build build-asan)"
  fi
  rm -rf "$logs"

  # --- 2. shipped examples under the sanitizers -------------------------------
  if $skip_examples; then
    summary+=("robustness: examples: skipped (MESHER_SKIP_EXAMPLES=1)")
  else
  begin "examples under asan+ubsan: build-asan/bin/mesher"
  out=$(mktemp -d "${TMPDIR:-/tmp}/mesher_examples.XXXXXX")
  bad=()
  n=0
  volume_runs=()
  if [ -x build-asan/bin/mesher ]; then
    for f in examples/in2d/*.in2d examples/csg/*.geo; do
      n=$((n + 1))
      base=$(basename "$f")
      if [ "${f##*.}" = geo ]; then
        args=(--stage "$csg_stage" -o "$out/$base.vtu")
      else
        args=(-o "$out/$base.vol")
      fi
      if ! build-asan/bin/mesher "$f" "${args[@]}" -q >"$out/$base.log" 2>&1; then
        bad+=("$base")
        echo "robustness: mesher $f ${args[*]} failed:"
        tail -n 40 "$out/$base.log"
      fi
    done
    # the volume subset (see the header)
    volume_runs=(
      "examples/csg/cube.geo"
      "examples/csg/p1_cylsphere.geo -h 25"
      "tests/hostile/degenerate/tangent_spheres.geo -h 0.5"
      "tests/hostile/degenerate/boxes_edge_two_domains.geo -h 0.5"
    )
    for run in "${volume_runs[@]}"; do
      n=$((n + 1))
      read -r -a argv <<<"$run"
      base=$(basename "${argv[0]}")
      if ! timeout 600 build-asan/bin/mesher "${argv[@]}" -o "$out/$base.vol" -q >"$out/$base.volume.log" 2>&1; then
        bad+=("$base (volume)")
        echo "robustness: mesher $run -o OUT.vol failed:"
        tail -n 40 "$out/$base.volume.log"
      fi
    done
  else
    bad+=("(no build-asan/bin/mesher)")
  fi
  rm -rf "$out"
  if [ ${#bad[@]} -eq 0 ]; then
    finish "examples" ok "($n runs: .in2d to the end, .geo to --stage $csg_stage, ${#volume_runs[@]} .geo to the volume mesh)"
  else
    finish "examples" FAILED "(${bad[*]})"
  fi
  fi
fi

# --- 3. fuzz job ----------------------------------------------------------------
# target:seed globs (relative to the repo; fuzz_mesh_readers' seeds are
# written by make_mesh_seeds).
fuzzers=(
  "fuzz_rules:rules/*.rules tests/rules/broken/*.rules"
  "fuzz_csg:examples/csg/*.geo examples/csg/language/*.geo tests/csg/diagnostics/*.geo tests/hostile/cases/csg/*.geo"
  "fuzz_in2d:examples/in2d/*.in2d tests/hostile/cases/in2d/*.in2d"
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
  begin "fuzz: build-fuzz, $runs inputs per target, -seed=1"
  artifacts=${MESHER_FUZZ_ARTIFACTS:-$root/build-fuzz/artifacts}
  work=$(mktemp -d "${TMPDIR:-/tmp}/mesher_fuzz.XXXXXX")
  trap 'rm -rf "$work"' EXIT
  names=()
  for f in "${fuzzers[@]}"; do names+=("${f%%:*}"); done
  if need_clang &&
     cmake -S . -B build-fuzz "${gen[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
       -DCMAKE_CXX_COMPILER=clang++ -DMESHER_FUZZ=ON -DMESHER_BUILD_TESTS=OFF -DMESHER_BUILD_BENCH=OFF >/dev/null &&
     cmake --build build-fuzz -j2 --target "${names[@]}" make_mesh_seeds; then
    mkdir -p "$artifacts"
    bad=()
    # Two targets at a time (2 cores); each writes its own log. The corpus
    # is a fresh copy of the seeds each time, so every run starts alike.
    run_one() {  # run_one NAME SEEDS...
      local name=$1; shift
      local corpus="$work/$name"
      mkdir -p "$corpus"
      if [ "$name" = fuzz_mesh_readers ]; then
        build-fuzz/bin/make_mesh_seeds "$corpus" || return 1
      else
        # Each seed under its path (a/b.geo as a_b.geo): seed folders may
        # hold files of one name (examples/csg/language/closesurfaces_cone.geo
        # and tests/csg/diagnostics/closesurfaces_cone.geo), which one cp
        # into one folder refuses.
        local f
        for f in "$@"; do cp "$f" "$corpus/${f//\//_}" || return 1; done
      fi
      # -timeout: one input taking over 30 s is a hang (generous: a loaded
      # machine must not make this flaky; the known slow inputs take < 0.1 s);
      # -rss_limit_mb: a blow-up of memory is a finding too. ASan reports
      # leaks at exit.
      build-fuzz/bin/"$name" -runs="$runs" -seed=1 -timeout=30 -rss_limit_mb=2048 \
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
      finish fuzz ok "(${names[*]}: $runs inputs each, no crash, leak or timeout)"
    else
      finish fuzz FAILED "(${bad[*]}; reproducers in $artifacts)"
    fi
  else
    finish fuzz FAILED "(could not build the fuzz targets)"
  fi
fi

# --- 4. tsan job ---------------------------------------------------------------
# The volume front meshes domains, and the cells of a split domain, on
# threads (--threads): build-tsan (RelWithDebInfo at -O1, -fsanitize=thread)
# meshes the multi-domain inputs and a split cube with --threads 2, which must exit 0 with no race report and write the same
# .vol, byte for byte, as --threads 1 of the same build.
if $skip_tsan; then
  summary+=("robustness: tsan: skipped (MESHER_SKIP_TSAN=1)")
else
  begin "tsan: build-tsan, multi-domain and split volumes with --threads 2"
  out=$(mktemp -d "${TMPDIR:-/tmp}/mesher_tsan.XXXXXX")
  bad=()
  tsan_runs=(
    "examples/csg/ball_in_block.geo -h 3"
    "tests/hostile/degenerate/boxes_edge_two_domains.geo -h 0.5"
    "tests/hostile/degenerate/tangent_spheres_two_domains.geo -h 0.5"
    "examples/csg/cube.geo -h 1 --regions 2"
  )
  if cmake -S . -B build-tsan "${gen[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
       -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -fsanitize=thread" \
       -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DMESHER_BUILD_TESTS=OFF -DMESHER_BUILD_BENCH=OFF >/dev/null &&
     cmake --build build-tsan -j2 --target mesher; then
    for run in "${tsan_runs[@]}"; do
      read -r -a argv <<<"$run"
      base=$(basename "${argv[0]}")
      for t in 1 2; do
        if ! TSAN_OPTIONS=halt_on_error=1:exitcode=66 timeout 600 build-tsan/bin/mesher "${argv[@]}" \
             --threads $t -o "$out/$base.t$t.vol" -q >"$out/$base.t$t.log" 2>&1; then
          bad+=("$base --threads $t")
          echo "robustness: build-tsan/bin/mesher $run --threads $t failed:"
          tail -n 60 "$out/$base.t$t.log"
        fi
      done
      if [ -f "$out/$base.t1.vol" ] && [ -f "$out/$base.t2.vol" ] && ! cmp -s "$out/$base.t1.vol" "$out/$base.t2.vol"; then
        bad+=("$base: --threads 2 wrote another mesh than --threads 1")
        echo "robustness: $run: the meshes of --threads 1 and 2 differ"
      fi
    done
  else
    bad+=("(could not build build-tsan)")
  fi
  rm -rf "$out"
  if [ ${#bad[@]} -eq 0 ]; then
    finish tsan ok "(${#tsan_runs[@]} inputs, --threads 1 and 2: no race report, the same .vol)"
  else
    finish tsan FAILED "(${bad[*]})"
  fi
fi

rm -f "$times_file" "$times_file.start" "$times_file.end"
echo
for line in "${summary[@]}"; do echo "$line"; done
exit $failed
