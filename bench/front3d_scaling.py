#!/usr/bin/python3
"""Our volume mesher alone on growing inputs (issue 8, "time per tet flat
within 1.5x from 10k to 5M tets; peak memory at most 300 bytes per tet"):
a cube of edge 10 and a sphere of radius 10 (the rows of compare_peers_3d.py)
at h giving about 10k, 100k and 1M tets (--sizes; 5M too if asked).

    /usr/bin/python3 bench/front3d_scaling.py --sizes 10k,100k --reps 3
    /usr/bin/python3 bench/front3d_scaling.py --mesher build/bin/mesher --timeout 1800 --update-readme

Per run: the whole `mesher FILE -h H -o OUT.vol --report R.json -q` process
(wall and CPU from wait4, peak RSS from /usr/bin/time's %M), and from the
report the stage times "volume front" and "volume improve" (the default 3
sweeps). Columns: tets, microseconds per tet for the front alone, for front
+ improvement and for the whole process (CPU of the process), peak RSS per
tet (the whole process: surface, front, improvement, checking, writing).
Median of --reps runs; a run over --timeout is killed and its row says so.
"""

import argparse
import csv
import datetime
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_peers import machine, update_readme_block  # noqa: E402
from peers3d.cases import GENERATED, SCALED  # noqa: E402
from peers3d.measure import run_measured  # noqa: E402

ROWS = ["cube10", "sphere_r10"]


def run_once(mesher, geo, h, tmp, timeout):
    rep, vol = Path(tmp) / "r.json", Path(tmp) / "m.vol"
    for f in (rep, vol):
        if f.exists():
            f.unlink()
    wall, rc, peak, cpu, err = run_measured([mesher, geo, "-h", repr(h), "-o", vol, "--report", rep, "-q"],
                                            timeout)
    if rc == "timeout":
        return {"status": f"timeout {timeout:g}s"}
    r = json.loads(rep.read_text()) if rep.exists() else {}
    if rc != 0 or not vol.exists():
        msg = err.strip().splitlines()[-1] if err.strip() else f"exit {rc}"
        return {"status": f"n/a: {msg[:120]}"}
    t = r.get("timings_s", {})
    tets = r.get("tets") or r.get("volume", {}).get("tets")
    return {"status": "ok", "wall_s": wall, "cpu_s": cpu, "peak_kib": peak, "tets": tets,
            "front_s": t.get("volume front"), "improve_s": t.get("volume improve", 0.0),
            "min_dihedral": r.get("volume", {}).get("min_dihedral"),
            "radius_ratio_mean": r.get("volume", {}).get("radius_ratio_mean")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("out", nargs="?", default=str(REPO / "out" / "bench"), help="output directory [out/bench]")
    ap.add_argument("--mesher", default=str(REPO / "build-bench3d" / "bin" / "mesher"))
    ap.add_argument("--sizes", default="10k,100k,1M", help="from 10k,100k,1M,5M [10k,100k,1M]")
    ap.add_argument("--rows", default=",".join(ROWS), help=f"from {','.join(ROWS)}")
    ap.add_argument("--reps", type=int, default=1, help="runs per row, median reported [1]")
    ap.add_argument("--timeout", type=float, default=1800, help="seconds per run [1800]")
    ap.add_argument("--update-readme", action="store_true", help="replace the block in bench/README.md")
    a = ap.parse_args()
    outdir = Path(a.out)
    outdir.mkdir(parents=True, exist_ok=True)
    commit = os.popen(f"git -C {REPO} rev-parse --short HEAD").read().strip()
    dirty = os.popen(f"git -C {REPO} status --porcelain -- runtime rules rulec generated").read().strip()
    stamp, load0 = datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), os.getloadavg()[0]
    rows = []
    with tempfile.TemporaryDirectory(prefix="front3d_scaling_") as tmp:
        for name in a.rows.split(","):
            geo = outdir / f"{name}.geo"
            geo.write_text(GENERATED[name])
            for size in a.sizes.split(","):
                h = SCALED[name][size]
                runs = []
                for k in range(a.reps):
                    r = run_once(a.mesher, geo, h, tmp, a.timeout)
                    print(f"{name} ~{size} h={h:g} rep {k + 1}: {r['status']}"
                          + (f" {r['tets']} tets, {r['wall_s']:.2f} s wall, {r['cpu_s']:.2f} s CPU"
                             if r["status"] == "ok" else ""), file=sys.stderr, flush=True)
                    runs.append(r)
                    if r["status"] != "ok":
                        break
                row = {"input": f"{name} (~{size})", "h": h}
                if runs[-1]["status"] != "ok":
                    row["status"] = runs[-1]["status"]
                else:
                    med = lambda k: statistics.median(x[k] for x in runs)  # noqa: E731
                    tets = runs[-1]["tets"]
                    row.update(status="ok", reps=len(runs), tets=tets, wall_s=med("wall_s"), cpu_s=med("cpu_s"),
                               front_s=med("front_s"), improve_s=med("improve_s"),
                               peak_mib=max(x["peak_kib"] for x in runs) / 1024,
                               min_dihedral=runs[-1]["min_dihedral"],
                               radius_ratio_mean=runs[-1]["radius_ratio_mean"])
                    row["us_front"] = row["front_s"] / tets * 1e6
                    row["us_front_improve"] = (row["front_s"] + row["improve_s"]) / tets * 1e6
                    row["us_process_cpu"] = row["cpu_s"] / tets * 1e6
                    row["bytes_per_tet"] = row["peak_mib"] * 2 ** 20 / tets
                rows.append(row)
    head = ["input", "h", "tets", "front us/tet", "front+improve us/tet", "process CPU us/tet", "wall s",
            "peak RSS MiB", "bytes/tet", "min dihedral", "mean radius ratio"]
    md = [f"Measured {stamp} on {machine()}, load average {load0:.1f} at the start, {os.getloadavg()[0]:.1f} at "
          f"the end (shared machine). Ours: {a.mesher} (built "
          f"{datetime.datetime.fromtimestamp(Path(a.mesher).stat().st_mtime):%H:%M}; HEAD {commit} when run"
          + (", uncommitted changes in the tree)" if dirty else ")") +
          f", one thread; median of {a.reps} run(s). Reproduce with `/usr/bin/python3 bench/front3d_scaling.py "
          + " ".join(sys.argv[1:]) + "`.", "",
          "| " + " | ".join(head) + " |", "| --- | ---: | " + " | ".join(["---:"] * (len(head) - 2)) + " |"]
    for r in rows:
        if r["status"] != "ok":
            md.append(f"| {r['input']} | {r['h']:g} | {r['status']} |" + " |" * (len(head) - 3))
            continue
        md.append(f"| {r['input']} | {r['h']:g} | {r['tets']} | {r['us_front']:.1f} | {r['us_front_improve']:.1f} | "
                  f"{r['us_process_cpu']:.1f} | {r['wall_s']:.3g} | {r['peak_mib']:.0f} | {r['bytes_per_tet']:.0f} | "
                  f"{r['min_dihedral']:.1f} | {r['radius_ratio_mean']:.3f} |")
    for name in a.rows.split(","):
        s = [r for r in rows if r["input"].startswith(name + " ") and r["status"] == "ok"]
        if len(s) >= 2:
            per = [r["us_front_improve"] for r in s]
            md.append(f"\n{name}: front + improvement per tet {max(per) / min(per):.2f}x spread from {s[0]['tets']} "
                      f"to {s[-1]['tets']} tets (goal: within 1.5x to 5M); {s[-1]['bytes_per_tet']:.0f} bytes per "
                      f"tet at {s[-1]['tets']} tets (goal: at most 300 at 5M).")
    text = "\n".join(md) + "\n"
    (outdir / "front3d_scaling.md").write_text(text)
    with open(outdir / "front3d_scaling.csv", "w", newline="") as f:
        cols = ["input", "h", "status", "reps", "tets", "front_s", "improve_s", "wall_s", "cpu_s", "peak_mib",
                "us_front", "us_front_improve", "us_process_cpu", "bytes_per_tet", "min_dihedral",
                "radius_ratio_mean"]
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    if a.update_readme:
        update_readme_block("front3d_scaling", text, "front3d_scaling")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
