"""The markdown table of a run (or of a join), and its reader: a joined
table, or a run's .md, is a source for a later join (peers3d.join)."""

import re
import sys

# what a label says, read back by the join: its tool (by prefix), fewer runs than asked,
# the runs of a joined row, our stage times
LABEL_TOOL = [("ours", "ours"), ("Netgen 6.2", "netgen"), ("Gmsh 4.8 Delaunay", "gmsh-delaunay"),
              ("Gmsh 4.8 HXT", "gmsh-hxt"), ("tetgen", "tetgen")]
RE_FEWER = re.compile(r" \((\d+) of \d+ runs: [^)]*\)")
RE_JOINED = re.compile(r" \((\d+) runs, from \d+ of the joined runs[^)]*\)")
RE_STAGES = re.compile(r" \(volume front ([0-9.e+]+) s, improve ([0-9.e+]+) s\)")


def fmt_t(v):
    return "—" if v is None else (f"{v:.3g}" if v < 100 else f"{v:.0f}")


def fmt_rate(n, t):
    if not n or not t:
        return "—"
    v = n / t
    return f"{v / 1e6:.2f} M" if v >= 1e6 else (f"{v / 1e3:.1f} k" if v >= 1e3 else f"{v:.0f}")


def markdown(rows):
    head = ["input", "h", "tool", "wall s (median)", "CPU s", "peak RSS MiB", "tets", "tets/s", "min dihedral",
            "max dihedral", "mean radius ratio", "% tets < 20°", "volume error", "peer / our wall",
            "peer / our CPU"]
    out = ["| " + " | ".join(head) + " |", "| --- | ---: | --- | " + " | ".join(["---:"] * (len(head) - 3)) + " |"]
    for r in rows:
        if r["status"] != "ok":
            out.append(f"| {r['input']} | {r['h']:g} | {r['label']} | {r['status']} |" + " |" * (len(head) - 4))
            continue
        mem = f"{r['peak_rss_mib']:.0f}" + (f" ({r['rss_before_mib']:.0f} before)" if r.get("rss_before_mib") else "")
        verr = r.get("volume_error")
        cells = [r["input"], f"{r['h']:g}", r["label"], fmt_t(r["wall_s"]), fmt_t(r.get("cpu_s")), mem,
                 str(r["tets"]),
                 fmt_rate(r["tets"], r["wall_s"]), f"{r['min_dihedral']:.1f}", f"{r['max_dihedral']:.1f}",
                 f"{r['radius_ratio_mean']:.3f}", f"{r['pct_below_20']:.2f}",
                 "—" if verr is None else f"{100 * verr:+.3f} %",
                 "1" if r["tool"] == "ours" else (f"{r['ratio']:.2f}x" if r.get("ratio") else "—"),
                 "1" if r["tool"] == "ours" else (f"{r['cpu_ratio']:.2f}x" if r.get("cpu_ratio") else "—")]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def _num(cell):
    return None if cell in ("", "—") else float(cell)


def parse_table(md):
    """(header paragraphs, rows) of a markdown table this script wrote (a
    run's .md or a joined block): see the module's comment for what a row
    of medians can be joined with."""
    m = re.search(r"<!-- compare_peers_3d:begin -->\n(.*?)<!-- compare_peers_3d:end -->", md, re.S)
    if m:
        md = m.group(1)
    paras = md.strip().split("\n\n")
    runs = [p for p in paras if p.startswith("**Run ")]
    run_reps = None
    if not runs:  # a single run: its header gives the repetitions of an unlabelled row
        runs = [paras[0]]
        got = re.search(r"Median of (\d+) runs? per row", paras[0])
        run_reps = int(got.group(1)) if got else None
    rows = []
    lines = md.splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if ln.startswith("| input | h | tool |"))
    except StopIteration:
        sys.exit("compare_peers_3d: --join: no table of compare_peers_3d.py in the markdown source")
    for ln in lines[start + 2:]:
        if not ln.startswith("| "):
            break
        c = [x.strip() for x in ln.strip()[2:-2].split(" | ")]
        label = c[2]
        tool = next((t for prefix, t in LABEL_TOOL if label.startswith(prefix)), None)
        if tool is None:
            sys.exit(f"compare_peers_3d: --join: row '{c[0]}': unknown tool in label '{label}'")
        r = {"input": c[0], "h": float(c[1]), "tool": tool, "label": label}
        try:
            wall = float(c[3])
        except ValueError:  # timeout, error, not run
            r["status"] = c[3]
            rows.append(r)
            continue
        mem = re.match(r"([0-9.]+)(?: \(([0-9.]+) before\))?$", c[5])
        r.update(status="ok", wall_s=wall, cpu_s=_num(c[4]), peak_rss_mib=float(mem.group(1)),
                 tets=int(c[6]), min_dihedral=float(c[8]), max_dihedral=float(c[9]),
                 radius_ratio_mean=float(c[10]), pct_below_20=float(c[11]),
                 volume_error=None if c[12] == "—" else float(c[12].rstrip(" %")) / 100)
        if mem.group(2):
            r["rss_before_mib"] = float(mem.group(2))
        r["bytes_per_tet"] = r["peak_rss_mib"] * 2 ** 20 / r["tets"]
        st = RE_STAGES.search(label)
        if st:
            r["front_s"], r["improve_s"] = float(st.group(1)), float(st.group(2))
        fewer, joined = RE_FEWER.search(label), RE_JOINED.search(label)
        reps = int(fewer.group(1)) if fewer else int(joined.group(1)) if joined else run_reps
        r["reps"] = reps
        if reps == 1:
            r["wall_s_all"] = repr(wall)
            if r["cpu_s"] is not None:
                r["cpu_s_all"] = repr(r["cpu_s"])
            for k in ("front_s", "improve_s"):
                if k in r:
                    r[k + "_all"] = repr(r[k])
        else:
            r["median_only"] = 1
        rows.append(r)
    return runs, rows
