#!/usr/bin/python3
"""The README's table of every shipped .geo file at its listed h, measured.

    /usr/bin/python3 scripts/examples_table.py                  # print the table
    /usr/bin/python3 scripts/examples_table.py --runs 3         # median times of 3 runs
    /usr/bin/python3 scripts/examples_table.py --update-readme  # also rewrite it in README.md
    /usr/bin/python3 scripts/examples_table.py --self-test      # table writer, marker replacement

Each example of EXAMPLES is meshed by

    build/bin/mesher examples/csg/NAME.geo -h H -o TMP/NAME.vol --report TMP/NAME.json -q

(run in the repository root; --mesher picks another binary). From the
report: "surface triangles" and "surface min angle" are the surface mesh
after surface improvement (report "surface"), "tets", "min dihedral", "mean
radius ratio" and "% tets < 20°" the volume mesh after 3D improvement
(report "volume"), "front s" the tetrahedral front's wall time
(timings_s["volume front"]). "CPU s" is the whole child process's user +
system time (os.wait4). With --runs N the two times are the medians of N
runs; every run must succeed and give the same mesh (counts and quality
figures; the mesher is deterministic), otherwise the script stops with a
non-zero exit naming the example.

--update-readme replaces what lies between <!-- examples_table:begin -->
and <!-- examples_table:end --> in README.md: a line saying at which commit
and on what load the figures were measured, then the table.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
README = REPO / "README.md"
BEGIN = "<!-- examples_table:begin -->"
END = "<!-- examples_table:end -->"

# (label in the table, file in examples/csg without .geo, h as written in the table), in the table's order.
EXAMPLES = [
    ("cube", "cube", "2"),
    ("cylinder_planes", "cylinder_planes", "1"),
    ("cone", "cone", "2"),
    ("torus", "torus", "1"),
    ("torus_cut", "torus_cut", "1"),
    ("ellipsoid", "ellipsoid", "2"),
    ("two_cylinders", "two_cylinders", "2"),
    ("p1_cylsphere (paper)", "p1_cylsphere", "25"),
    ("p2_tool (paper)", "p2_tool", "20"),
    ("elliptic_cylinder", "elliptic_cylinder", "1"),
    ("ball_in_block (2 domains)", "ball_in_block", "2"),
    ("p3_cubespheres (paper)", "p3_cubespheres", "8"),
]

COLUMNS = ["file", "h", "surface triangles", "surface min angle", "tets", "min dihedral", "mean radius ratio",
           "% tets < 20°", "front s", "CPU s"]


class Failure(Exception):
    """A run failed or runs disagree; the message names the example."""


# ---------------------------------------------------------------- measuring

def run_child(cmd, cwd):
    """Runs cmd; returns (exit status, user + system CPU s of the child, stderr text)."""
    with tempfile.TemporaryFile() as errf:
        p = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=errf)
        _, status, ru = os.wait4(p.pid, 0)
        p.returncode = os.waitstatus_to_exitcode(status)
        errf.seek(0)
        return p.returncode, ru.ru_utime + ru.ru_stime, errf.read().decode(errors="replace")


def figures(label, rep):
    """The table figures of one report (a dict) and the mesh identity that must not change between runs."""
    def get(*keys):
        d = rep
        for k in keys:
            if not isinstance(d, dict) or k not in d:
                raise Failure(f"{label}: the report has no {'.'.join(keys)}")
            d = d[k]
        return d

    if get("ok") is not True:
        raise Failure(f"{label}: the report says ok = {rep.get('ok')!r}, error: {rep.get('error', '?')}")
    if rep.get("mesh_kind") != "volume":
        raise Failure(f"{label}: the report's mesh_kind is {rep.get('mesh_kind')!r}, not 'volume'")
    fig = {
        "surface_triangles": get("surface", "triangles"),
        "surface_min_angle": get("surface", "min_angle"),
        "tets": get("volume", "tets"),
        "min_dihedral": get("volume", "min_dihedral"),
        "radius_ratio_mean": get("volume", "radius_ratio_mean"),
        "pct_below_20": get("volume", "pct_min_dihedral_below_20"),
    }
    front_s = get("timings_s", "volume front")
    mesh = dict(fig, points=get("volume", "points"), segments=rep.get("segments"),
                elements_per_domain=rep.get("elements_per_domain"))
    if "domains)" in label:  # "ball_in_block (2 domains)": the label must stay true
        n = int(label.rsplit("(", 1)[1].split()[0])
        got = len(mesh["elements_per_domain"] or {})
        if got != n:
            raise Failure(f"{label}: the label says {n} domains, the report has {got}")
    return fig, mesh, front_s


def measure(label, name, h, mesher, tmp, runs):
    """Meshes one example runs times; returns the row's figures with the median times."""
    geo = f"examples/csg/{name}.geo"
    vol, rep_path = Path(tmp) / f"{name}.vol", Path(tmp) / f"{name}.json"
    cmd = [str(mesher), geo, "-h", h, "-o", str(vol), "--report", str(rep_path), "-q"]
    first_mesh, cpus, fronts, fig = None, [], [], None
    for i in range(runs):
        for p in (vol, rep_path):
            if p.exists():
                p.unlink()
        status, cpu, err = run_child(cmd, REPO)
        what = f"{label} (run {i + 1} of {runs}: {' '.join(cmd)})"
        if status != 0:
            tail = "\n".join(err.strip().splitlines()[-5:])
            raise Failure(f"{what}: exit status {status}" + (f"\n{tail}" if tail else ""))
        if not vol.exists():
            raise Failure(f"{what}: exit status 0 but no {vol}")
        try:
            rep = json.loads(rep_path.read_text())
        except (OSError, ValueError) as e:
            raise Failure(f"{what}: cannot read the report {rep_path}: {e}")
        fig, mesh, front_s = figures(label, rep)
        if first_mesh is None:
            first_mesh = mesh
        elif mesh != first_mesh:
            diff = ", ".join(f"{k} {first_mesh[k]!r} -> {mesh[k]!r}" for k in mesh if mesh[k] != first_mesh[k])
            raise Failure(f"{what}: the mesh differs from run 1 ({diff}); the mesher should be deterministic")
        cpus.append(cpu)
        fronts.append(front_s)
    return dict(fig, label=label, h=h, front_s=statistics.median(fronts), cpu_s=statistics.median(cpus))


# ---------------------------------------------------------------- writing

def fmt_pct(v):
    """0 as "0"; otherwise two significant digits (0.0012, 0.15, 1.2, 12), never a non-zero shown as 0."""
    return "0" if v == 0 else f"{v:.2g}"


def table(rows):
    """The markdown table (ending in a newline) of rows as measure() returns them."""
    out = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for r in rows:
        cells = [r["label"], r["h"], str(r["surface_triangles"]), f"{r['surface_min_angle']:.1f}", str(r["tets"]),
                 f"{r['min_dihedral']:.1f}", f"{r['radius_ratio_mean']:.3f}", fmt_pct(r["pct_below_20"]),
                 f"{r['front_s']:.2f}", f"{r['cpu_s']:.2f}"]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


def provenance(commit, dirty, runs, load_start, load_end, cores, mesher_desc):
    """The line above the table: at which commit, with which binary, on what load."""
    times = "one run of each example" if runs == 1 else f"median times of {runs} runs of each example"
    dirty_s = f" with uncommitted changes in {dirty}" if dirty else ""
    return (f"Measured by `scripts/examples_table.py --update-readme` at commit {commit}{dirty_s} ({mesher_desc}; "
            f"{times}) on {cores} cores, 1-minute load average {load_start:.1f} at the start and {load_end:.1f} at "
            f"the end (the runs themselves keep one core busy; \"front s\" is a wall time, so under load it can "
            f"exceed the CPU time):\n")


def replace_block(text, block):
    """text with what lies between the BEGIN and END lines replaced by block (which ends in a newline).
    Raises ValueError unless each marker occurs exactly once, BEGIN first."""
    nb, ne = text.count(BEGIN), text.count(END)
    if nb != 1 or ne != 1:
        raise ValueError(f"expected one {BEGIN} and one {END}, found {nb} and {ne}")
    pre, rest = text.split(BEGIN, 1)
    if END not in rest:
        raise ValueError(f"{END} comes before {BEGIN}")
    post = rest.split(END, 1)[1]
    return pre + BEGIN + "\n" + block + END + post


def update_readme(block, path=README):
    text = path.read_text(encoding="utf-8")
    new = replace_block(text, block)
    tmp = path.with_name(path.name + ".examples_table.tmp")
    tmp.write_text(new, encoding="utf-8")
    os.replace(tmp, path)


# ---------------------------------------------------------------- self-test

def self_test():
    failures = []

    def check(cond, what):
        if not cond:
            failures.append(what)

    rows = [
        dict(label="cube", h="2", surface_triangles=312, surface_min_angle=39.89484577390829, tets=894,
             min_dihedral=28.133079397805517, radius_ratio_mean=0.8318691362786806, pct_below_20=0,
             front_s=0.053967758, cpu_s=0.0649),
        dict(label="ball_in_block (2 domains)", h="2", surface_triangles=2038, surface_min_angle=41.44, tets=13565,
             min_dihedral=20.96, radius_ratio_mean=0.8426, pct_below_20=0.0012, front_s=3.6051, cpu_s=12.3456),
    ]
    md = table(rows)
    lines = md.splitlines()
    check(md.endswith("\n") and len(lines) == 4, f"table: 4 lines ending in a newline, got {md!r}")
    check(lines[0] == "| file | h | surface triangles | surface min angle | tets | min dihedral | mean radius ratio "
          "| % tets < 20° | front s | CPU s |", f"table header: {lines[0]!r}")
    check(lines[1] == "|---|---|---|---|---|---|---|---|---|---|", f"table rule: {lines[1]!r}")
    check(lines[2] == "| cube | 2 | 312 | 39.9 | 894 | 28.1 | 0.832 | 0 | 0.05 | 0.06 |", f"cube row: {lines[2]!r}")
    check(lines[3] == "| ball_in_block (2 domains) | 2 | 2038 | 41.4 | 13565 | 21.0 | 0.843 | 0.0012 | 3.61 | 12.35 |",
          f"ball_in_block row: {lines[3]!r}")
    check(all(ln.count("|") == len(COLUMNS) + 1 for ln in lines), "every table line has one cell per column")
    check([fmt_pct(v) for v in (0, 0.0012, 0.153, 1.26, 12.3)] == ["0", "0.0012", "0.15", "1.3", "12"],
          "percent formatting")
    check(len({e[0] for e in EXAMPLES}) == len(EXAMPLES) == 12, "12 examples, distinct labels")
    check(all((REPO / "examples" / "csg" / f"{e[1]}.geo").exists() for e in EXAMPLES),
          "every example's .geo exists")

    fake = ("# Title\n\nSome text | with | pipes\n\n" + BEGIN + "\nmeasured by hand at commit d9fcae3:\n\n"
            "| file | h |\n|---|---|\n| old | 1 |\n" + END + "\n\nEvery example is within issue 6's bars.\n")
    block = provenance("abc1234", "", 3, 0.42, 1.37, 2, "build/bin/mesher built 2000-01-01 00:00") + "\n" + md
    new = replace_block(fake, block)
    check(new.startswith("# Title\n\nSome text | with | pipes\n\n" + BEGIN + "\nMeasured by"), "text before the block kept")
    check(new.endswith("\n" + END + "\n\nEvery example is within issue 6's bars.\n"), "text after the block kept")
    check("| old | 1 |" not in new and "d9fcae3" not in new, "old block removed")
    check(md in new and "commit abc1234" in new and "median times of 3 runs" in new, "new block inserted")
    check("load average 0.4 at the start and 1.4 at the end" in new, "load in the provenance line")
    check(replace_block(new, block) == new, "replacing twice changes nothing")
    check(new.count(BEGIN) == 1 and new.count(END) == 1, "markers kept once each")
    dirty = provenance("abc1234", "runtime/", 1, 0, 0, 2, "x")
    check("commit abc1234 with uncommitted changes in runtime/" in dirty and "one run of each" in dirty,
          "uncommitted changes named")
    for bad, what in ((fake.replace(END, ""), "no end marker"), (fake.replace(BEGIN, ""), "no begin marker"),
                      (fake + BEGIN + "\n", "two begin markers"),
                      (END + "\n" + fake.replace(END, "").replace(BEGIN, "") + BEGIN + "\n", "end before begin")):
        try:
            replace_block(bad, block)
            failures.append(f"replace_block accepted a text with {what}")
        except ValueError:
            pass

    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "README.md"
        p.write_text(fake, encoding="utf-8")
        update_readme(block, p)
        check(p.read_text(encoding="utf-8") == new, "update_readme writes what replace_block gives")
        check(sorted(os.listdir(d)) == ["README.md"], "update_readme leaves no temporary file")

    rep = {"ok": True, "mesh_kind": "volume", "segments": 60, "elements_per_domain": {"1": 10, "2": 20},
           "surface": {"triangles": 12, "min_angle": 40.0},
           "volume": {"tets": 30, "points": 9, "min_dihedral": 25.0, "radius_ratio_mean": 0.8,
                      "pct_min_dihedral_below_20": 0},
           "timings_s": {"volume front": 0.5}}
    fig, mesh, front = figures("x (2 domains)", rep)
    check(fig["tets"] == 30 and fig["surface_min_angle"] == 40.0 and front == 0.5, "figures read from a report")
    for broken, what in ((dict(rep, ok=False, error="volume: boom"), "ok false"),
                         ({k: v for k, v in rep.items() if k != "timings_s"}, "no timings_s"),
                         (dict(rep, elements_per_domain={"1": 30}), "one domain for a '2 domains' label")):
        try:
            figures("x (2 domains)", broken)
            failures.append(f"figures accepted a report with {what}")
        except Failure as e:
            check(str(e).startswith("x (2 domains):"), f"the failure names the example: {e}")

    check(changed_paths(" M runtime/a.cpp\0R  rulec/new.h\0rulec/old.h\0?? runtime/front3d/b.h\0")
          == ["runtime/a.cpp", "rulec/new.h", "runtime/front3d/b.h"], "git status -z parsing")
    check(changed_paths("") == [], "git status -z parsing, clean tree")

    if failures:
        for f in failures:
            print(f"self-test FAILED: {f}", file=sys.stderr)
        return 1
    print(f"self-test passed ({len(rows)} fake rows, marker replacement on a fake README)")
    return 0


# ---------------------------------------------------------------- main

def git(*args):
    p = subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True)
    if p.returncode != 0:
        raise Failure(f"git {' '.join(args)}: {p.stderr.strip()}")
    return p.stdout.rstrip("\n")


def changed_paths(porcelain_z):
    """The paths of `git status --porcelain -z`: entries "XY path", a rename or copy followed by its old path."""
    entries, paths, i = porcelain_z.split("\0"), [], 0
    while i < len(entries):
        e = entries[i]
        if len(e) > 3:
            paths.append(e[3:])
            if "R" in e[:2] or "C" in e[:2]:
                i += 1  # the old path
        i += 1
    return paths


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--runs", type=int, default=1, help="runs of each example; the times are medians [1]")
    ap.add_argument("--update-readme", action="store_true", help="rewrite the table in README.md between the markers")
    ap.add_argument("--mesher", default=str(REPO / "build" / "bin" / "mesher"), help="the binary [build/bin/mesher]")
    ap.add_argument("--out", help="keep the meshes and reports in this directory [a temporary one, removed]")
    ap.add_argument("--self-test", action="store_true", help="check the table writer and the marker replacement")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if a.runs < 1:
        ap.error("--runs must be at least 1")
    mesher = Path(a.mesher).resolve()
    if not os.access(mesher, os.X_OK):
        print(f"examples_table: no executable mesher at {mesher}", file=sys.stderr)
        return 2
    if a.update_readme:  # fail before the runs, not after
        try:
            replace_block(README.read_text(encoding="utf-8"), "")
        except ValueError as e:
            print(f"examples_table: {README}: {e}", file=sys.stderr)
            return 2

    try:
        commit = git("rev-parse", "--short", "HEAD")
        # sources of the binary that differ from HEAD (modified, staged or untracked): the binary may not be HEAD's
        changed = git("status", "--porcelain", "-z", "--", "runtime", "rules", "rulec", "grammar", "generated",
                      "cmake", "CMakeLists.txt")
        files = changed_paths(changed)
        dirty = ", ".join(sorted({f.split("/")[0] + ("/" if "/" in f else "") for f in files}))
        built = time.strftime("%Y-%m-%d %H:%M", time.localtime(mesher.stat().st_mtime))
        try:
            shown = mesher.relative_to(REPO)
        except ValueError:
            shown = mesher
        mesher_desc = f"{shown} built {built}"
        load_start = os.getloadavg()[0]
        rows = []
        with tempfile.TemporaryDirectory(prefix="examples_table.") as tmpd:
            out = Path(a.out).resolve() if a.out else Path(tmpd)
            out.mkdir(parents=True, exist_ok=True)
            for label, name, h in EXAMPLES:
                rows.append(measure(label, name, h, mesher, out, a.runs))
                r = rows[-1]
                print(f"examples_table: {label} h {h}: {r['tets']} tets, front {r['front_s']:.2f} s, "
                      f"CPU {r['cpu_s']:.2f} s", file=sys.stderr)
        load_end = os.getloadavg()[0]
    except Failure as e:
        print(f"examples_table: FAILED: {e}", file=sys.stderr)
        return 1

    block = provenance(commit, dirty, a.runs, load_start, load_end, os.cpu_count(), mesher_desc) + "\n" + table(rows)
    print(block, end="")
    if a.update_readme:
        update_readme(block)
        print(f"examples_table: updated {README}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
