#!/usr/bin/python3
"""Issue 19's sweep: seeded random CSG models (tests/random_csg, the
`random_csg` program) meshed by our mesher and by Netgen 6.2 at the same h,
each run in its own process with a timeout.

    bench/random_csg_sweep.py --seed N             writes seed_N.geo (the model) and exits
    bench/random_csg_sweep.py --seeds 1-100        the sweep: CSV + per-category table
    bench/random_csg_sweep.py --seeds 1-100 --update-readme
    bench/random_csg_sweep.py --table-only         the table from an existing CSV

Per model and tool: valid (ours: the mesher's exit status, which means its own
checks passed, and `mesher --check` on the written file; Netgen: a mesh with
tets, written to .vol, that `mesher --check` passes), CPU time (ours: the
whole process; Netgen: the GenerateMesh call), tets and min dihedral (one
quality code for both, bench/peers3d/quality.py), volume error against the
model's reference (`random_csg --verify`: per-domain volume against the
octree reference within the bound of tests/random_csg/gen/mesh_verify.h, and
the point test that finds missing or extra pieces).
"""

import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
from peers3d.measure import run_measured  # noqa: E402
from peers3d.meshfiles import read_mesh_tets  # noqa: E402
from peers3d.quality import tet_stats  # noqa: E402

CSV = ROOT / "bench" / "results" / "random_csg_sweep.csv"
FIELDS = ["seed", "category", "kind", "h",
          "ours_status", "ours_valid", "ours_cpu_s", "ours_wall_s", "ours_tets", "ours_min_dihedral",
          "ours_vol_err", "ours_verify",
          "ng_status", "ng_valid", "ng_cpu_s", "ng_wall_s", "ng_tets", "ng_min_dihedral", "ng_vol_err",
          "ng_verify"]

NETGEN = r"""
import json, os, sys, time
os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
from netgen.csg import CSGeometry
geo = CSGeometry(sys.argv[1])
c0, t0 = time.process_time(), time.perf_counter()
mesh = geo.GenerateMesh(maxh=float(sys.argv[2]))
wall, cpu = time.perf_counter() - t0, time.process_time() - c0
mesh.Save(sys.argv[3])
open(sys.argv[4], "w").write(json.dumps({"wall_s": wall, "cpu_s": cpu, "tets": len(mesh.Elements3D())}))
"""


def parse_seeds(s):
    out = []
    for part in s.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def last_line(err, rc):
    lines = [ln.strip() for ln in err.splitlines() if ln.strip()]
    return (lines[-1] if lines else f"exit {rc}")[:160]


def verify(tool_bin, seed, mesh, timeout):
    p = subprocess.run([str(tool_bin), "--seed", str(seed), "--verify", str(mesh)],
                       capture_output=True, text=True, timeout=timeout)
    if p.returncode not in (0, 1):
        return None, "verify: " + last_line(p.stderr, p.returncode)
    v = json.loads(p.stdout)
    errs = [d["rel_error"] for d in v["domains"]]
    worst = max(errs, key=abs) if errs else None
    return worst, ("" if v["ok"] else v["message"][:200])


def check(mesher, mesh):
    p = subprocess.run([str(mesher), "--check", str(mesh)], capture_output=True, text=True, timeout=600)
    return p.returncode == 0, last_line(p.stdout + p.stderr, p.returncode)


def run_ours(mesher, tool_bin, seed, geo, h, tmp, timeout):
    vol = Path(tmp) / f"seed_{seed}_ours.vol"
    cmd = [mesher, geo, "-h", repr(h), "-o", vol, "-q"]
    wall, rc, _, cpu, err = run_measured(cmd, timeout)
    r = {"ours_status": "ok", "ours_valid": 0}
    if rc == "timeout":
        r["ours_status"] = f"timeout {timeout:g} s"
        return r
    if rc != 0 or not vol.exists():
        r["ours_status"] = f"exit {rc}: {last_line(err, rc)}"
        return r
    ok, msg = check(mesher, vol)
    pts, tets = read_mesh_tets(vol)
    q = tet_stats(pts, tets)
    err_v, vmsg = verify(tool_bin, seed, vol, 600)
    r.update(ours_valid=int(ok and q.get("inverted", 0) == 0), ours_cpu_s=round(cpu, 3),
             ours_wall_s=round(wall, 3), ours_tets=q["tets"],
             ours_min_dihedral=round(q.get("min_dihedral", 0), 2), ours_vol_err=err_v, ours_verify=vmsg)
    if not ok:
        r["ours_status"] = "mesher --check: " + msg
    vol.unlink()
    return r


def run_netgen(mesher, tool_bin, seed, geo, h, tmp, timeout):
    vol, js = Path(tmp) / f"seed_{seed}_netgen.vol", Path(tmp) / f"seed_{seed}_netgen.json"
    for f in (vol, js):
        if f.exists():
            f.unlink()
    cmd = ["/usr/bin/python3", "-c", NETGEN, geo, repr(h), vol, js]
    _, rc, _, _, err = run_measured(cmd, timeout)
    r = {"ng_status": "ok", "ng_valid": 0}
    if rc == "timeout":
        r["ng_status"] = f"timeout {timeout:g} s"
        return r
    if rc != 0 or not js.exists():
        r["ng_status"] = (f"killed by signal {-rc}" if isinstance(rc, int) and rc < 0
                          else f"exit {rc}: {last_line(err, rc)}")
        return r
    t = json.loads(js.read_text())
    r.update(ng_cpu_s=round(t["cpu_s"], 3), ng_wall_s=round(t["wall_s"], 3), ng_tets=t["tets"])
    if t["tets"] == 0:
        r["ng_status"] = "no tets"
        return r
    ok, msg = check(mesher, vol)
    pts, tets = read_mesh_tets(vol)
    q = tet_stats(pts, tets)
    err_v, vmsg = verify(tool_bin, seed, vol, 600)
    r.update(ng_valid=int(ok and q.get("inverted", 0) == 0), ng_min_dihedral=round(q.get("min_dihedral", 0), 2),
             ng_vol_err=err_v, ng_verify=vmsg)
    if not ok:
        r["ng_status"] = "mesher --check: " + msg
    vol.unlink()
    return r


def sweep(args):
    mesher, tool_bin = ROOT / args.build / "bin" / "mesher", ROOT / args.build / "bin" / "random_csg"
    rows = {}
    if args.resume and Path(args.csv).exists():
        with open(args.csv) as f:
            rows = {int(r["seed"]): r for r in csv.DictReader(f)}
    tmp = tempfile.mkdtemp(prefix="random_csg_sweep_")
    for seed in parse_seeds(args.seeds):
        if seed in rows:
            continue
        geo = Path(tmp) / f"seed_{seed}.geo"
        info = json.loads(subprocess.run([str(tool_bin), "--seed", str(seed), "-o", str(geo), "--info"],
                                         capture_output=True, text=True, check=True).stdout)
        row = {"seed": seed, "category": info["category"], "kind": info["kind"], "h": info["h"]}
        row.update(run_ours(mesher, tool_bin, seed, geo, info["h"], tmp, args.timeout))
        if not args.no_netgen:
            row.update(run_netgen(mesher, tool_bin, seed, geo, info["h"], tmp, args.timeout))
        rows[seed] = row
        print(f"seed {seed:4d} {row['category']:12s} ours {row['ours_status'][:50]:50s} "
              f"{row.get('ours_tets', '-')!s:>7} tets {row.get('ours_cpu_s', '-')!s:>7} s | netgen "
              f"{row.get('ng_status', '-')[:30]:30s} {row.get('ng_tets', '-')!s:>7} tets "
              f"{row.get('ng_cpu_s', '-')!s:>7} s", flush=True)
        write_csv(args.csv, rows)
    return rows


def write_csv(path, rows):
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for s in sorted(rows):
            w.writerow({k: rows[s].get(k, "") for k in FIELDS})


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def ok_row(r, p):
    """valid and held against the model (volume bound and point test)"""
    return str(r.get(f"{p}_valid")) == "1" and not r.get(f"{p}_verify")


def table(rows):
    rows = [rows[s] for s in sorted(rows)]
    cats = ["generic", "thin", "small", "two_domains"]
    out = ["| category | models | valid: ours / Netgen | held the model's volume and points: ours / Netgen "
           "| CPU s median (max): ours / Netgen | tets median (max): ours / Netgen "
           "| min dihedral min (median): ours / Netgen | abs volume error median (max) %: ours / Netgen |",
           "|---|---|---|---|---|---|---|---|"]

    def med_max(vals, fmt):
        vals = [v for v in vals if v is not None]
        return f"{fmt(statistics.median(vals))} ({fmt(max(vals))})" if vals else "–"

    def min_med(vals):
        vals = [v for v in vals if v is not None]
        return f"{min(vals):.1f} ({statistics.median(vals):.1f})" if vals else "–"

    for c in cats + ["all"]:
        rs = [r for r in rows if c == "all" or r["category"] == c]
        if not rs:
            continue
        cell = []
        for p in ("ours", "ng"):
            cell.append(sum(str(r.get(f"{p}_valid")) == "1" for r in rs))
        held = [sum(ok_row(r, p) for r in rs) for p in ("ours", "ng")]
        f2 = lambda v: f"{v:.2f}"  # noqa: E731
        fi = lambda v: f"{v:.0f}"  # noqa: E731
        fp = lambda v: f"{100 * v:.2f}"  # noqa: E731
        val = lambda p, k: [num(r.get(f"{p}_{k}")) if str(r.get(f"{p}_valid")) == "1" else None for r in rs]  # noqa: E731
        absv = lambda p: [abs(v) if v is not None else None for v in val(p, "vol_err")]  # noqa: E731
        name = f"**{c}**" if c == "all" else c
        out.append(f"| {name} | {len(rs)} | {cell[0]} / {cell[1]} | {held[0]} / {held[1]} "
                   f"| {med_max(val('ours', 'cpu_s'), f2)} / {med_max(val('ng', 'cpu_s'), f2)} "
                   f"| {med_max(val('ours', 'tets'), fi)} / {med_max(val('ng', 'tets'), fi)} "
                   f"| {min_med(val('ours', 'min_dihedral'))} / {min_med(val('ng', 'min_dihedral'))} "
                   f"| {med_max(absv('ours'), fp)} / {med_max(absv('ng'), fp)} |")
    return out


def goals(rows):
    rows = [rows[s] for s in sorted(rows)]
    both = [r for r in rows if str(r.get("ours_valid")) == "1" and str(r.get("ng_valid")) == "1"]
    ng_ok = [r for r in rows if str(r.get("ng_valid")) == "1"]
    slow = [r for r in ng_ok if str(r.get("ours_valid")) != "1" or num(r["ours_cpu_s"]) > 5 * max(num(r["ng_cpu_s"]), 1e-3)]
    tets = [r for r in ng_ok if str(r.get("ours_valid")) != "1"
            or not (num(r["ng_tets"]) / 3 <= num(r["ours_tets"]) <= 3 * num(r["ng_tets"]))]
    ours_bad = [r for r in rows if not ok_row(r, "ours")]

    def seeds(rs):
        return ", ".join(str(r["seed"]) for r in rs)

    lines = [f"- Both valid on {len(both)} of {len(rows)} models; ours valid on "
             f"{sum(str(r.get('ours_valid')) == '1' for r in rows)}, Netgen on {len(ng_ok)}.",
             f"- Ours at most 5x Netgen's CPU time on every model where Netgen meshes: "
             f"**{'met' if not slow else 'not met'}**"
             + (f" ({len(slow)} of {len(ng_ok)} models over it or without our mesh: seeds {seeds(slow)})." if slow else "."),
             f"- Our tet count within 3x of Netgen's on every model where Netgen meshes: "
             f"**{'met' if not tets else 'not met'}**"
             + (f" ({len(tets)} of {len(ng_ok)} outside or without our mesh: seeds {seeds(tets)})." if tets else "."),
             f"- Models where our mesh is missing, invalid or does not hold the model's volume or points: "
             f"{len(ours_bad)}" + (f" (seeds {seeds(ours_bad)})." if ours_bad else ".")]
    return lines


def failures(rows):
    out = []
    for s in sorted(rows):
        r = rows[s]
        if ok_row(r, "ours"):
            continue
        what = r["ours_status"] if r["ours_status"] != "ok" else (r.get("ours_verify") or "invalid")
        out.append(f"seed {s} ({r['category']}, {r['kind']}, h {r['h']}): {what}")
    return out


def update_readme(rows, stamp):
    readme = ROOT / "README.md"
    text = readme.read_text()
    def ng_why(r):
        return re.sub(r"/tmp/\S+/", "", r["ng_status"])[:100]
    ng_bad = [f"seed {s} ({rows[s]['category']}): {ng_why(rows[s])}" for s in sorted(rows)
              if str(rows[s].get("ng_valid")) != "1"]
    body = "\n".join([stamp, ""] + table(rows) + [""] + goals(rows) + [
        "", "Our failures (`bench/random_csg_sweep.py --seed N` writes the model; its `# h` line is the h):", ""]
        + [f"- {f[:220]}" for f in failures(rows)] + ["", "Netgen's: " + ("; ".join(ng_bad) or "none") + "."])
    new = re.sub(r"(<!-- random_csg_sweep:begin -->\n).*?(<!-- random_csg_sweep:end -->)",
                 lambda m: m.group(1) + body + "\n" + m.group(2), text, flags=re.S)
    if new == text and "random_csg_sweep:begin" not in text:
        sys.exit("README.md has no <!-- random_csg_sweep:begin --> marker")
    readme.write_text(new)


def self_test():
    """The table and goal lines on made-up rows (no meshing): a model 6x
    slower than Netgen breaks the time goal, one with 4x Netgen's tets the
    count goal, our failure counts against both and is listed."""
    def row(seed, cat, ours, ng):
        r = {"seed": seed, "category": cat, "kind": "k", "h": 1, "ours_status": "ok", "ng_status": "ok"}
        for p, v in (("ours", ours), ("ng", ng)):
            if v is None:
                r.update({f"{p}_status": "exit 1: stuck", f"{p}_valid": 0})
            else:
                r.update({f"{p}_valid": 1, f"{p}_cpu_s": v[0], f"{p}_tets": v[1], f"{p}_min_dihedral": 20,
                          f"{p}_vol_err": -0.01, f"{p}_verify": ""})
        return r
    good = {1: row(1, "generic", (1, 1000), (0.5, 900)), 2: row(2, "thin", (2, 2000), (1, 1000))}
    g = goals(good)
    assert "**met**" in g[1] and "**met**" in g[2] and g[3].endswith(": 0."), g
    bad = dict(good)
    bad[3] = row(3, "small", (6, 1000), (1, 1000))
    bad[4] = row(4, "two_domains", (1, 4000), (1, 1000))
    bad[5] = row(5, "thin", None, (1, 1000))
    g = goals(bad)
    assert "**not met** (2 of 5" in g[1] and "seeds 3, 5" in g[1], g[1]
    assert "**not met** (2 of 5" in g[2] and "seeds 4, 5" in g[2], g[2]
    assert "seeds 5" in g[3], g[3]
    t = table(bad)
    assert len(t) == 2 + 5 and "| thin | 2 | 1 / 2 |" in t[3], t
    assert failures(bad) == ["seed 5 (thin, k, h 1): exit 1: stuck"], failures(bad)
    print("random_csg_sweep self-test passed")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seed", type=int, help="write seed_N.geo (into --out-dir) and exit")
    ap.add_argument("--out-dir", default=".", help="where --seed writes its .geo [.]")
    ap.add_argument("--seeds", default="1-100", help="seeds of the sweep, e.g. 1-100 or 3,7,10-12 [1-100]")
    ap.add_argument("--timeout", type=float, default=60, help="seconds per model and tool [60]")
    ap.add_argument("--build", default="build", help="build folder with bin/mesher and bin/random_csg [build]")
    ap.add_argument("--csv", default=str(CSV), help=f"the run's CSV [{CSV.relative_to(ROOT)}]")
    ap.add_argument("--resume", action="store_true", help="keep the seeds already in the CSV")
    ap.add_argument("--no-netgen", action="store_true", help="ours only")
    ap.add_argument("--table-only", action="store_true", help="print (and with --update-readme write) the table of --csv")
    ap.add_argument("--update-readme", action="store_true", help="write the table into README.md")
    ap.add_argument("--self-test", action="store_true", help="check the table and goal logic, no meshing")
    args = ap.parse_args()
    if args.self_test:
        self_test()
        return
    tool_bin = ROOT / args.build / "bin" / "random_csg"
    if args.seed is not None:
        out = Path(args.out_dir) / f"seed_{args.seed}.geo"
        subprocess.run([str(tool_bin), "--seed", str(args.seed), "-o", str(out)], check=True)
        print(out)
        return
    t0 = time.time()
    meta_path = Path(args.csv).with_suffix(".json")
    if args.table_only:
        with open(args.csv) as f:
            rows = {int(r["seed"]): r for r in csv.DictReader(f)}
        meta = json.loads(meta_path.read_text()) if meta_path.exists() else {}
    else:
        rows = sweep(args)
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True).stdout.strip()
        meta = {"seeds": args.seeds, "timeout": args.timeout, "commit": commit, "cores": os.cpu_count(),
                "seconds": round(time.time() - t0), "load_end": round(os.getloadavg()[0], 1)}
        meta_path.write_text(json.dumps(meta) + "\n")
    stamp = (f"Measured by `bench/random_csg_sweep.py --seeds {meta.get('seeds', '?')} --timeout "
             f"{meta.get('timeout', 0):g}` at commit {meta.get('commit', '?')} (the mesher's code is main's) on "
             f"{meta.get('cores', '?')} cores shared with other jobs (1-minute load average "
             f"{meta.get('load_end', '?')} just after the end; the run took {meta.get('seconds', 0) / 60:.0f} minutes), "
             f"{len(rows)} models, one run each; CPU time, tets, min dihedral and volume error over each "
             f"tool's valid meshes (ours: the whole `mesher` process; Netgen: the `GenerateMesh` call):")
    print("\n".join(table(rows) + [""] + goals(rows) + [""] + failures(rows)))
    if args.update_readme:
        update_readme(rows, stamp)


if __name__ == "__main__":
    main()
