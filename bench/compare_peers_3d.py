#!/usr/bin/python3
"""Volume meshing side by side (issue 8): our mesher against Netgen 6.2, Gmsh 4.8
(Delaunay and HXT) and TetGen 1.5 on the same CSG inputs, in the same run.

    /usr/bin/python3 bench/compare_peers_3d.py                       # table to stdout and out/bench/
    /usr/bin/python3 bench/compare_peers_3d.py --build --update-readme
    /usr/bin/python3 bench/compare_peers_3d.py --rows cube,p1 --reps 5
    /usr/bin/python3 bench/compare_peers_3d.py --sizes 10k --tool-timeout ours=120,netgen=300 --deadline 20:15
    /usr/bin/python3 bench/compare_peers_3d.py --check-rebuild       # Gmsh rebuild volumes vs closed forms
    /usr/bin/python3 bench/compare_peers_3d.py --self-test           # quality code, .geo reader, .smesh
    /usr/bin/python3 bench/compare_peers_3d.py OUT --join DIR... OLD.md --update-readme   # join runs (peers3d/join.py)
    /usr/bin/python3 bench/compare_peers_3d.py OUT --equal-count 50k,300k --rows p3,sphere   # equal tet counts

The pieces live in bench/peers3d/ (its __init__ lists them); this file is
the command line.

Rows: every shipped examples/csg/*.geo at the h in CASES, then a cube, a
sphere and the paper's p3 at h giving about 10k and 100k tets (SCALED; 1M
with --large, 5M with --huge: hours for Netgen on 2 cores; --sizes picks
any of 10k,100k,1M,5M, --rows keeps rows whose name has a given substring).

Equal-count mode (--equal-count TETS,..., issue 18): for each case (--rows
words, default p3_cubespheres, cube10, sphere_r10) and target, each tool's
h is searched by untimed runs (tets ~ h^-3 from a first guess, then secant
or bisection in log h on the measured counts, at most --calib-tries runs)
until its count is within sqrt(1 + --agree/100) of the target, so that all
counts agree within --agree percent (15); then every tool is timed at its
own h like a row of the default mode. The h found are cached in
OUT/equal_count_h.json (--h-cache FILE; --recalibrate searches again). The
table (OUT/compare_peers_3d_equal.md, .csv) gives each tool's h, tets,
tets per CPU and per wall second, and says whether the counts agree.

Bounding a run: each single run of a tool is killed after --timeout seconds
(per tool: --tool-timeout ours=120,netgen=300) and its row says "timeout";
a failed or timed-out run is not repeated. With --deadline HH:MM no run
starts after the deadline and none outlives it: the remaining rows say
"not run: deadline", a row cut after some repetitions keeps the median of
those (its label says how many). The markdown and CSV are rewritten after
every row, so a killed run leaves the table of the rows done.

What is timed (wall clock; runs interleaved; median of --reps):
  * ours: the whole `mesher FILE -h H -o OUT.vol --report R.json -q`
    process; peak RSS and CPU from wait4 (what /usr/bin/time -v shows);
  * Netgen: the CSGeometry(FILE).GenerateMesh(maxh=H) call (the paper's
    spelling `plain` is handed over as `plane`);
  * Gmsh: gmsh.model.mesh.generate(3) (1D, 2D, 3D and its default
    optimisation), one thread, Mesh.Algorithm3D 1 (Delaunay) or 10 (HXT),
    Mesh.MeshSizeMax H; the geometry is rebuilt with the OpenCASCADE kernel
    from this script's reading of the .geo (not timed);
  * TetGen: the `tetgen -pq1.414a<H^3/(6 sqrt 2)> -Q` process on our surface
    mesh (`--stage surface`), written as .smesh; while our surface stage
    does not exist, on Netgen's surface mesh instead (the row says so). Its
    time is the volume stage only: the surface is given.
Netgen and Gmsh run in a fresh Python process per run; their peak RSS is
getrusage(RUSAGE_SELF) there (includes Python and the library; "before" is
the resident size just before the call).

Quality, for every tool by the same code (tet_stats below, numpy, from the
written or returned coordinates): minimum and maximum dihedral angle, mean
radius ratio 3 r_in / r_circ (1 for the regular tet), percentage of tets
whose smallest dihedral angle is below 20 degrees, and the volume error
(sum of tet volumes - exact volume) / exact volume, the exact volume being
the closed form where CLOSED_FORM has one, else OpenCASCADE's mass of the
rebuilt solids (p1, p2, p3; --check-rebuild compares the two: equal to
1e-11 for solids built from OCC primitives, off by up to 1e-2 for affinely
mapped ones, whose BSpline surfaces are exact but whose mass OCC
integrates coarsely).
"""

import argparse
import datetime
import os
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_peers import ensure_peers, machine, peer_versions, snapshot_build, update_readme_block  # noqa: E402
from peers3d.calibrate import TRIES, Cache  # noqa: E402
from peers3d.cases import CASES, CLOSED_FORM, GENERATED, REPO, SCALED, SIZES, TOOLS, geo_files  # noqa: E402
from peers3d import equal  # noqa: E402
from peers3d.goals import goals  # noqa: E402
from peers3d.runcsv import write_csv  # noqa: E402
from peers3d.runloop import Session  # noqa: E402
from peers3d.runners import run_worker  # noqa: E402
from peers3d.table import markdown  # noqa: E402


def update_readme(md):
    update_readme_block("compare_peers_3d", md, "compare_peers_3d")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("out", nargs="?", default=str(REPO / "out" / "bench"), help="output directory [out/bench]")
    ap.add_argument("--reps", type=int, default=3, help="runs per tool and row, median reported [3]")
    ap.add_argument("--mesher", help="our mesher [build-bench3d/snapshot/head/bin/mesher with --build, else build-bench3d/bin/mesher]")
    ap.add_argument("--build", action="store_true", help="build the committed HEAD (git archive into build-bench3d/snapshot/src, build in .../head)")
    ap.add_argument("--rows", "--only", dest="rows",
                    help="comma-separated substrings of row names to keep (e.g. cone,cube10)")
    ap.add_argument("--sizes", help="scaling sizes to run, comma-separated from 10k,100k,1M,5M [10k,100k]; "
                    "'none' for no scaling rows")
    ap.add_argument("--tools", default=",".join(TOOLS), help=f"tools to run [{','.join(TOOLS)}]")
    ap.add_argument("--no-examples", action="store_true", help="leave out the shipped examples")
    ap.add_argument("--no-scaled", action="store_true", help="leave out the scaling rows")
    ap.add_argument("--large", action="store_true", help="add the ~1M-tet scaling rows (same as --sizes 10k,100k,1M)")
    ap.add_argument("--huge", action="store_true", help="add the ~5M-tet scaling rows")
    ap.add_argument("--timeout", type=float, default=600,
                    help="seconds per single run of any tool; a run over it is killed and its row says "
                         "'timeout' (no further repetitions of that tool on that row) [600]")
    ap.add_argument("--tool-timeout", default="",
                    help="per-tool timeouts overriding --timeout, e.g. ours=120,netgen=300")
    ap.add_argument("--deadline", help="HH:MM (today, local time) or seconds from now: no run starts after it "
                    "and no run outlives it; rows not finished say 'not run: deadline'; the table is written anyway")
    ap.add_argument("--single-above", type=float, default=0,
                    help="a tool whose first run on a row took longer than this many seconds (wall) is not "
                         "repeated on that row (its label says so); 0: always --reps runs [0]")
    ap.add_argument("--peers-once-without-ours", action="store_true",
                    help="on a row where our mesher gave no mesh, run each peer once (no ratio can be formed)")
    ap.add_argument("--note", action="append", default=[],
                    help="a line to add under the table's header (e.g. why the 1M rows were not run); repeatable")
    ap.add_argument("--check-rebuild", action="store_true",
                    help="only compare the Gmsh (OpenCASCADE) rebuild's volume with the closed forms")
    ap.add_argument("--join", nargs="+", metavar="DIR[:TOOLS][@ROWS]",
                    help="mesh nothing: join the tables of earlier runs (each DIR's compare_peers_3d.csv and the "
                         "header of its .md, or a markdown FILE with a table of this script, whose rows are "
                         "medians; runs made at the same time, e.g. the 5M rows beside the others) into "
                         "one table and one judgement of the goals, written to OUT; DIR:netgen,tetgen takes only "
                         "those tools' rows from DIR, DIR@1M only the rows whose name contains 1M")
    ap.add_argument("--equal-count", metavar="TETS,...",
                    help="equal-count mode: for each case (--rows, default p3_cubespheres,cube10,sphere_r10) and "
                         "target tet count (e.g. 50k,300k), search each tool's h by untimed runs until its count "
                         "is near the target, then time every tool at its own h")
    ap.add_argument("--agree", type=float, default=15,
                    help="equal-count: percent within which the tools' counts must agree (each is searched "
                         "within a factor sqrt(1 + agree) of the target) [15]")
    ap.add_argument("--calib-tries", type=int, default=TRIES,
                    help=f"equal-count: most untimed runs per tool and case to find h [{TRIES}]")
    ap.add_argument("--h-cache", help="equal-count: JSON file of the h found [OUT/equal_count_h.json]")
    ap.add_argument("--recalibrate", action="store_true",
                    help="equal-count: search h again even where the cache has it (e.g. after a change of ours)")
    ap.add_argument("--update-readme", action="store_true", help="replace the generated block in bench/README.md")
    ap.add_argument("--self-test", action="store_true", help="check the quality code, .geo reading and .smesh writer")
    ap.add_argument("--worker", nargs=5, metavar=("TOOL", "FILE", "H", "OUT", "TMP"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        from peers3d.worker import worker  # the worker process needs only this
        worker(a.worker[0], a.worker[1], float(a.worker[2]), a.worker[3], a.worker[4])
        return 0
    if a.self_test:
        try:
            import numpy  # noqa: F401
        except ImportError:
            print("compare_peers_3d: --self-test needs numpy (python3-numpy): skipped")
            return 77  # ctest's SKIP_RETURN_CODE
        from peers3d.selftest import self_test
        return 1 if self_test() else 0

    outdir = Path(a.out)
    if a.join:
        from peers3d.join import join_runs
        md = join_runs(a.join, outdir, sys.argv[1:])
        if a.update_readme:
            update_readme(md)
        print(md)
        return 0
    outdir.mkdir(parents=True, exist_ok=True)
    files = geo_files(outdir)
    if a.check_rebuild:
        return check_rebuild(files, a.timeout)
    if a.equal_count:
        return run_equal(a, outdir, files)
    return run_table(a, outdir, files)


def check_rebuild(files, timeout):
    bad = 0
    with tempfile.TemporaryDirectory(prefix="compare_peers_3d_") as tmp:
        for n in sorted(set(CASES) | set(GENERATED)):
            r = run_worker("volume", files[n], 1.0, tmp, timeout)
            exact = r.get("exact_volume")
            cf = CLOSED_FORM.get(n)
            rel = (exact - cf) / cf if exact is not None and cf else None
            bad += rel is not None and abs(rel) > 1e-6 or exact is None
            print(f"{n:20s} OCC volume {exact if exact is None else f'{exact:.6f}'}  closed form "
                  f"{'—' if cf is None else f'{cf:.6f}'}  rel. diff {'—' if rel is None else f'{rel:.1e}'}"
                  + ("" if exact is not None else f"  {r['status']}"))
    return 1 if bad else 0


def our_mesher(a):
    """(mesher path, what the table says about its build)."""
    commit = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    if a.build:
        try:
            mesher, full = snapshot_build(REPO / "build-bench3d" / "snapshot", 2)
        except subprocess.CalledProcessError as e:
            sys.exit(f"compare_peers_3d: building the committed HEAD failed ({' '.join(map(str, e.cmd[:3]))} ...)")
        return mesher, f"commit {full[:10]} (git archive of HEAD, build-bench3d/snapshot/head)"
    mesher = Path(a.mesher) if a.mesher else REPO / "build-bench3d" / "bin" / "mesher"
    dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--", "runtime", "rules", "rulec",
                            "generated", "grammar"], capture_output=True, text=True).stdout.strip()
    shown = mesher.relative_to(REPO) if mesher.is_absolute() and mesher.is_relative_to(REPO) else mesher
    stamp = datetime.datetime.fromtimestamp(mesher.stat().st_mtime).strftime("%H:%M") if mesher.exists() else "?"
    return mesher, f"{shown} (built {stamp}; working tree at {commit} when run" + \
        (", with uncommitted changes)" if dirty else ")")


def timeouts(a):
    """({tool: timeout s}, deadline as a time.time() value or None)."""
    tool_timeout = {t: a.timeout for t in TOOLS}
    for item in filter(None, a.tool_timeout.split(",")):
        t, _, v = item.partition("=")
        if t not in TOOLS:
            sys.exit(f"compare_peers_3d: --tool-timeout: unknown tool {t!r}")
        tool_timeout[t] = float(v)
    deadline = None
    if a.deadline:
        if ":" in a.deadline:
            hh, mm = (int(x) for x in a.deadline.split(":"))
            now = datetime.datetime.now()
            deadline = now.replace(hour=hh, minute=mm, second=0, microsecond=0).timestamp()
        else:
            deadline = time.time() + float(a.deadline)
    return tool_timeout, deadline


def header(a, built, tools, tool_timeout, deadline, started, stamp, load0, loads, final):
    """The lines above a run's table: when, where, which builds, how bounded, how to reproduce."""
    v = peer_versions()
    cmdline = "/usr/bin/python3 bench/compare_peers_3d.py " + " ".join(shlex.quote(x) for x in sys.argv[1:])
    return [
        f"Measured {stamp} on {machine()}; load average {load0:.1f} at the start, {os.getloadavg()[0]:.1f} "
        f"at the end, {max(loads):.1f} at most between rows (the machine is shared with other engineers' "
        "builds and tests: compare the ratios measured in one run, not absolute times).",
        f"Ours: {built}, one thread. Netgen {v['python3-netgen']}, Gmsh {v['gmsh']}, TetGen {v['tetgen']} "
        "(Debian packages).",
        f"Median of {a.reps} runs per row, runs interleaved; the run took {time.time() - started:.0f} s"
        + ("" if final else " so far (partial table: the run was still going)") +
        f". Timeout per single run: {', '.join(f'{t} {tool_timeout[t]:g} s' for t in tools)}"
        + (f"; deadline {datetime.datetime.fromtimestamp(deadline).strftime('%H:%M')}" if deadline else "")
        + f". Reproduce with `{cmdline.strip()}`."]


def run_table(a, outdir, files):
    mesher, built = our_mesher(a)
    have_mesher = Path(mesher).exists()
    peers_ok = ensure_peers()
    tools = [t for t in a.tools.split(",") if t in TOOLS]
    tool_timeout, deadline = timeouts(a)

    rows_in = []  # (row name, file, h)
    if not a.no_examples:
        rows_in += [(n, files[n], h) for n, h in CASES.items()]
    if a.sizes:
        sizes = [] if a.sizes == "none" else [x.strip() for x in a.sizes.split(",") if x.strip()]
        bad = [x for x in sizes if x not in SIZES]
        if bad:
            sys.exit(f"compare_peers_3d: unknown size(s) {','.join(bad)} (choose from {','.join(SIZES)})")
    else:
        sizes = ["10k", "100k"] + (["1M"] if a.large or a.huge else []) + (["5M"] if a.huge else [])
    if a.no_scaled:
        sizes = []
    for n, hs in SCALED.items():
        rows_in += [(f"{n} (~{s})", files[n], hs[s]) for s in SIZES if s in sizes]
    if a.rows:
        rows_in = [r for r in rows_in if any(k in r[0] for k in a.rows.split(","))]
    not_selected = [s for s in SIZES if s not in sizes]

    started, stamp, load0 = time.time(), datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), os.getloadavg()[0]
    loads = [load0]
    rows = []

    def write_tables(final):
        lines = header(a, built, tools, tool_timeout, deadline, started, stamp, load0, loads, final)
        skipped = [f"{n} (~{s})" for n in SCALED for s in not_selected]
        if skipped:
            lines.append(f"Not run (not selected, `--sizes`): {', '.join(skipped)}.")
        if a.single_above:
            lines.append(f"A tool whose first run on a row took over {a.single_above:g} s wall was not repeated "
                         "there (to bound the run; its label says so).")
        if a.peers_once_without_ours:
            lines.append("On a row where our mesher gave no mesh, each peer ran once (no ratio to form).")
        lines += a.note
        md = "\n".join(lines + ["", markdown(rows), "", "Goals of issue 8, computed from the rows above:", "",
                                goals(rows, list(SCALED)), ""])
        (outdir / "compare_peers_3d.md").write_text(md)
        write_csv(outdir / "compare_peers_3d.csv", rows)
        return md

    with tempfile.TemporaryDirectory(prefix="compare_peers_3d_") as tmp:
        s = Session(tools, a.reps, mesher, have_mesher, peers_ok, a.timeout, tool_timeout, deadline, tmp,
                    a.single_above, a.peers_once_without_ours)
        s.started = started
        for name, path, h in rows_in:
            rows += s.measure(name, path, {t: h for t in tools})
            loads.append(os.getloadavg()[0])
            write_tables(final=False)  # a partial table survives a killed run

    md = write_tables(final=True)
    if a.update_readme:
        update_readme(md)
    print(md)
    return 0


def run_equal(a, outdir, files):
    """--equal-count: the table at equal tet counts (peers3d.equal)."""
    try:
        targets = equal.parse_targets(a.equal_count)
    except ValueError as e:
        sys.exit(f"compare_peers_3d: {e}")
    names = list(dict.fromkeys(list(SCALED) + list(CASES)))
    cases = [n for n in names if any(k in n for k in a.rows.split(","))] if a.rows else equal.DEFAULT_CASES
    if not cases:
        sys.exit(f"compare_peers_3d: --rows {a.rows}: no case (choose from {', '.join(names)})")
    mesher, built = our_mesher(a)
    peers_ok = ensure_peers()
    tools = [t for t in a.tools.split(",") if t in TOOLS]
    tool_timeout, deadline = timeouts(a)
    cache = Cache(a.h_cache or outdir / "equal_count_h.json")
    agree = a.agree / 100
    started, stamp, load0 = time.time(), datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), os.getloadavg()[0]
    loads, rows = [load0], []

    def write_tables(final):
        lines = header(a, built, tools, tool_timeout, deadline, started, stamp, load0, loads, final)
        shown = cache.path.resolve().relative_to(REPO) if cache.path.resolve().is_relative_to(REPO) else cache.path
        lines.append(equal.describe(agree, a.calib_tries) + f" The h found are cached in `{shown}`.")
        lines += a.note
        md = "\n".join(lines + ["", equal.markdown(rows, agree), "", "Tet counts of the timed runs:", "",
                                equal.agreement(rows, agree), "",
                                "Goals of issue 18 at equal tet counts, computed from the rows above:", "",
                                equal.goals(rows, agree), ""])
        (outdir / "compare_peers_3d_equal.md").write_text(md)
        write_csv(outdir / "compare_peers_3d_equal.csv", rows, equal.CSV_COLS_EQUAL)
        return md

    with tempfile.TemporaryDirectory(prefix="compare_peers_3d_") as tmp:
        s = Session(tools, a.reps, mesher, Path(mesher).exists(), peers_ok, a.timeout, tool_timeout, deadline, tmp,
                    a.single_above, a.peers_once_without_ours)
        s.started = started
        for case in cases:
            for label, target in targets:
                rows += equal.run_case(s, cache, case, files[case], label, target, a.recalibrate, a.calib_tries,
                                       agree)
                loads.append(os.getloadavg()[0])
                write_tables(final=False)  # a partial table survives a killed run
    md = write_tables(final=True)
    if a.update_readme:
        update_readme_block("compare_peers_3d_equal", md, "compare_peers_3d")
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
