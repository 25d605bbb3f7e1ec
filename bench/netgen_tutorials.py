#!/usr/bin/python3
"""Issue 20's first test of a Netgen user: Netgen's own tutorial .geo files,
meshed by our mesher and by Netgen 6.2 at each file's default size (no -h,
GenerateMesh() without maxh), each run in its own process with a timeout.

The files are Netgen's (the `tutorials` folder of the NGSolve / Netgen
sources); they are not shipped here. Point the script at a folder of them:

    bench/netgen_tutorials.py DIR                    table on stdout, CSV in bench/results
    bench/netgen_tutorials.py DIR --update-readme    and the README's table
    bench/netgen_tutorials.py DIR --only cone,torus  some files

Per file and tool: status (ours: the mesher's exit status, which means its
own checks passed, and its last error line; Netgen: a mesh with tets that
`mesher --check` passes, or what stopped it), CPU time (ours: the whole
process; Netgen: the GenerateMesh call), tets, min dihedral (one quality
code for both, bench/peers3d/quality.py) and volume.
"""

import argparse
import csv
import json
import re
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

CSV = ROOT / "bench" / "results" / "netgen_tutorials.csv"
FIELDS = ["file", "ours_status", "ours_cpu_s", "ours_tets", "ours_min_dihedral", "ours_volume",
          "ng_status", "ng_cpu_s", "ng_tets", "ng_min_dihedral", "ng_volume"]

# Netgen in a process of its own: its GenerateMesh at the file's default
# size, CPU time of that call alone, the mesh saved for our checker.
NETGEN = r"""
import json, os, sys, time
os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
from netgen.csg import CSGeometry
geo = CSGeometry(sys.argv[1])
c0 = time.process_time()
mesh = geo.GenerateMesh()
cpu = time.process_time() - c0
mesh.Save(sys.argv[2])
open(sys.argv[3], "w").write(json.dumps({"cpu_s": cpu, "tets": len(mesh.Elements3D())}))
os._exit(0)  # Netgen 6.2 may abort in its destructors after a good mesh (munmap_chunk)
"""


def last_error(err):
    lines = [ln for ln in err.splitlines() if "error" in ln]
    return (lines[-1] if lines else (err.strip().splitlines() or ["failed"])[-1]).strip()


def mesh_figures(vol):
    pts, tets = read_mesh_tets(vol)
    st = tet_stats(pts, tets)
    return st.get("tets"), st.get("min_dihedral"), st.get("volume")


def run_ours(mesher, geo, tmp, timeout):
    vol, rep = Path(tmp) / f"{geo.stem}.vol", Path(tmp) / f"{geo.stem}.json"
    wall, rc, _, cpu, err = run_measured([mesher, geo, "-q", "-o", vol, "--report", rep], timeout)
    if rc == "timeout":
        return {"ours_status": f"no mesh in {timeout} s"}
    if rc != 0:
        return {"ours_status": last_error(err).replace(str(geo.parent) + "/", ""), "ours_cpu_s": round(cpu, 3)}
    tets, dih, v = mesh_figures(vol)
    return {"ours_status": "ok", "ours_cpu_s": round(cpu, 3), "ours_tets": tets,
            "ours_min_dihedral": round(dih, 2), "ours_volume": v}


def run_netgen(mesher, geo, tmp, timeout):
    vol, info = Path(tmp) / f"{geo.stem}.ng.vol", Path(tmp) / f"{geo.stem}.ng.json"
    script = Path(tmp) / "netgen_run.py"
    script.write_text(NETGEN)
    _, rc, _, _, err = run_measured(["/usr/bin/python3", script, geo, vol, info], timeout)
    if rc == "timeout":
        return {"ng_status": f"no mesh in {timeout} s"}
    if not info.exists():
        return {"ng_status": last_error(err) if err.strip() else f"exit {rc}"}
    r = json.loads(info.read_text())
    out = {"ng_cpu_s": round(r["cpu_s"], 3)}
    if r["tets"] == 0:
        return dict(out, ng_status="no tets")
    chk = subprocess.run([mesher, "--check", vol, "-q"], capture_output=True, text=True)
    tets, dih, v = mesh_figures(vol)
    return dict(out, ng_status="ok" if chk.returncode == 0 else "invalid (mesher --check)", ng_tets=tets,
                ng_min_dihedral=round(dih, 2), ng_volume=v)


def fmt(v, f):
    return "–" if v in (None, "") else f(float(v))


def table(rows):
    out = ["| file | ours | tets | CPU s | min dihedral | volume | Netgen 6.2 | tets | CPU s | min dihedral | volume |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    g = lambda v: f"{v:.6g}"  # noqa: E731
    for r in rows:
        st = lambda p: r[f"{p}_status"] if r[f"{p}_status"] == "ok" else f"**{r[p + '_status']}**"  # noqa: E731
        out.append(f"| {r['file']} | {st('ours')} | {fmt(r.get('ours_tets'), lambda v: f'{v:.0f}')} "
                   f"| {fmt(r.get('ours_cpu_s'), lambda v: f'{v:.2f}')} "
                   f"| {fmt(r.get('ours_min_dihedral'), lambda v: f'{v:.1f}')} | {fmt(r.get('ours_volume'), g)} "
                   f"| {st('ng')} | {fmt(r.get('ng_tets'), lambda v: f'{v:.0f}')} "
                   f"| {fmt(r.get('ng_cpu_s'), lambda v: f'{v:.2f}')} "
                   f"| {fmt(r.get('ng_min_dihedral'), lambda v: f'{v:.1f}')} | {fmt(r.get('ng_volume'), g)} |")
    ok = lambda p: sum(r[f"{p}_status"] == "ok" for r in rows)  # noqa: E731
    out.append("")
    out.append(f"Valid meshes: ours {ok('ours')} of {len(rows)}, Netgen 6.2 {ok('ng')} of {len(rows)}.")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="folder of Netgen's tutorial .geo files")
    ap.add_argument("--only", help="comma-separated file stems")
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--mesher", default=str(ROOT / "build" / "bin" / "mesher"))
    ap.add_argument("--no-netgen", action="store_true")
    ap.add_argument("--csv", default=str(CSV))
    ap.add_argument("--update-readme", action="store_true")
    args = ap.parse_args()
    files = sorted(Path(args.dir).glob("*.geo"))
    if args.only:
        keep = set(args.only.split(","))
        files = [f for f in files if f.stem in keep]
    if not files:
        sys.exit(f"no .geo files in {args.dir}")
    rows = []
    tmp = tempfile.mkdtemp(prefix="netgen_tutorials_")
    for geo in files:
        row = {"file": geo.name}
        row.update(run_ours(args.mesher, geo, tmp, args.timeout))
        row.update({"ng_status": "not run"} if args.no_netgen else run_netgen(args.mesher, geo, tmp, args.timeout))
        rows.append(row)
        print(f"{geo.name:24s} ours {row['ours_status'][:60]:60s} {row.get('ours_tets', '-')!s:>7} | netgen "
              f"{row['ng_status'][:30]:30s} {row.get('ng_tets', '-')!s:>7}", flush=True)
    Path(args.csv).parent.mkdir(parents=True, exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in FIELDS})
    lines = table(rows)
    print("\n".join(lines))
    if args.update_readme:
        rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True).stdout.strip()
        stamp = (f"Measured by `bench/netgen_tutorials.py DIR --update-readme` at commit {rev} "
                 f"({time.strftime('%Y-%m-%d %H:%M', time.gmtime())} UTC), each file at its default size.")
        readme = ROOT / "README.md"
        text = readme.read_text()
        new, n = re.subn(r"(<!-- netgen_tutorials:begin -->\n).*?(<!-- netgen_tutorials:end -->)",
                         lambda m: m.group(1) + stamp + "\n\n" + "\n".join(lines) + "\n" + m.group(2), text,
                         flags=re.S)
        if not n:
            sys.exit("README.md has no <!-- netgen_tutorials:begin --> marker")
        readme.write_text(new)


if __name__ == "__main__":
    main()
