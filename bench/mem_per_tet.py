#!/usr/bin/python3
"""Peak memory per tet of the whole mesher process (issue 8: "peak memory at
most 300 bytes per tet at 5M tets"), from the --report JSON's "memory"
object (getrusage ru_maxrss of the process, and its high-water mark after
each stage), on the scaled rows of compare_peers_3d.py (cube of edge 10,
sphere of radius 10) at h giving about 10k, 100k and 1M tets.

    /usr/bin/python3 bench/mem_per_tet.py                        # cube10 at 10k,100k
    /usr/bin/python3 bench/mem_per_tet.py --sizes 10k,100k,1M --rows cube10,sphere_r10
    /usr/bin/python3 bench/mem_per_tet.py --mesher build-x/bin/mesher --csv out/bench/mem.csv

Columns: tets, peak RSS (MiB), bytes per tet, the stage after which the peak
was first reached (the high-water mark only rises), and the mark after the
front. One run per row: the figure is a count of pages, not a timing.
"""

import argparse
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from peers3d.cases import GENERATED, SCALED  # noqa: E402


def run(mesher, geo, h, tmp, timeout):
    rep, vol = Path(tmp) / "r.json", Path(tmp) / "m.vol"
    for f in (rep, vol):
        if f.exists():
            f.unlink()
    try:
        p = subprocess.run([str(mesher), str(geo), "-h", repr(h), "-o", str(vol), "--report", str(rep), "-q"],
                           capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": f"timeout {timeout:g}s"}
    if p.returncode != 0 or not rep.exists():
        msg = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else f"exit {p.returncode}"
        return {"status": f"n/a: {msg[:120]}"}
    r = json.loads(rep.read_text())
    mem = r.get("memory")
    if not mem:
        return {"status": "n/a: the report has no \"memory\" (a mesher older than this script)"}
    tets = r["volume"]["tets"]
    peak = mem["peak_rss_bytes"]
    after = mem.get("peak_rss_bytes_after", {})
    stage = next((s for s, v in after.items() if v >= peak), "?")
    return {"status": "ok", "tets": tets, "peak_bytes": peak, "bytes_per_tet": peak / tets, "peak_stage": stage,
            "after_front_bytes": after.get("volume front")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--mesher", default=str(REPO / "build" / "bin" / "mesher"))
    ap.add_argument("--rows", default="cube10", help="comma list of " + ",".join(SCALED))
    ap.add_argument("--sizes", default="10k,100k", help="comma list of 10k,100k,1M,5M")
    ap.add_argument("--timeout", type=float, default=3600)
    ap.add_argument("--csv", help="also write the rows as CSV here")
    a = ap.parse_args()
    rows = []
    print("| row | size | h | tets | peak RSS MiB | bytes/tet | peak set by | MiB after front |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory(prefix="mem_per_tet_") as tmp:
        for name in a.rows.split(","):
            if name not in SCALED:
                sys.exit(f"unknown row {name!r}: one of {', '.join(SCALED)}")
            geo = REPO / "examples" / "csg" / f"{name}.geo"
            if name in GENERATED:
                geo = Path(tmp) / f"{name}.geo"
                geo.write_text(GENERATED[name])
            for size in a.sizes.split(","):
                h = SCALED[name][size]
                r = run(a.mesher, geo, h, tmp, a.timeout)
                r.update(row=name, size=size, h=h)
                rows.append(r)
                if r["status"] != "ok":
                    print(f"| {name} | {size} | {h} | {r['status']} | | | | |", flush=True)
                    continue
                af = r["after_front_bytes"]
                print(f"| {name} | {size} | {h} | {r['tets']} | {r['peak_bytes'] / 2**20:.1f} | "
                      f"{r['bytes_per_tet']:.0f} | {r['peak_stage']} | "
                      f"{af / 2**20:.1f} |" if af else "|", flush=True)
    if a.csv:
        Path(a.csv).parent.mkdir(parents=True, exist_ok=True)
        cols = ["row", "size", "h", "status", "tets", "peak_bytes", "bytes_per_tet", "peak_stage", "after_front_bytes"]
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
