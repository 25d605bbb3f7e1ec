"""Joining runs of bench/compare_peers_3d.py into one table (`--join`).

A source is either a run's directory (its compare_peers_3d.csv holds every
run's wall and CPU time, and the first paragraph of its .md the run's
header), or a markdown file holding a table the script wrote (a run's .md,
or bench/README.md with a joined block, e.g. from `git show REV:bench/README.md`).
A markdown source has medians only: a row whose label says it had one run
(`(1 of 3 runs: ...)`) carries that run, as printed (3 significant digits),
and joins a newer run's repetitions like a CSV row; any other row of it is a
median of runs that cannot be taken apart ("median only"). Such a row is kept
as it is when no other source has it, and is replaced by the other sources'
runs of the same row and tool when they have 3 or more; fewer is an error,
since neither the old median nor the new runs alone would be what the table
claims.
"""

import csv
import re
import shlex
import statistics
import sys
from pathlib import Path

from compare_peers_3d import CASES, SCALED, TOOLS, fmt_t, goals, markdown, write_csv

NUMERIC = {"h", "wall_s", "cpu_s", "peak_rss_mib", "rss_before_mib", "min_dihedral", "max_dihedral",
           "radius_ratio_mean", "pct_below_20", "volume", "exact_volume", "volume_error", "ratio", "cpu_ratio",
           "bytes_per_tet", "front_s", "improve_s"}
INTEGER = {"reps", "tets", "points", "inverted", "median_only"}
LABEL_TOOL = [("ours", "ours"), ("Netgen 6.2", "netgen"), ("Gmsh 4.8 Delaunay", "gmsh-delaunay"),
              ("Gmsh 4.8 HXT", "gmsh-hxt"), ("tetgen", "tetgen")]
RE_FEWER = re.compile(r" \((\d+) of \d+ runs: [^)]*\)")
RE_JOINED = re.compile(r" \((\d+) runs, from \d+ of the joined runs[^)]*\)")
RE_STAGES = re.compile(r" \(volume front ([0-9.e+]+) s, improve ([0-9.e+]+) s\)")


def read_run(d):
    """(header paragraphs, rows) of an earlier run in directory d: the rows
    from its CSV with the numbers typed back (empty cells dropped, as in a
    row built by main), the header from the first paragraph of its .md (a
    joined table's directory: its run paragraphs)."""
    rows = []
    with open(Path(d) / "compare_peers_3d.csv", newline="") as f:
        for rec in csv.DictReader(f):
            r = {}
            for k, v in rec.items():
                if v == "" or v is None:
                    continue
                r[k] = int(float(v)) if k in INTEGER else float(v) if k in NUMERIC else v
            rows.append(r)
    md = (Path(d) / "compare_peers_3d.md").read_text()
    runs = [p for p in md.split("\n\n") if p.startswith("**Run ")]
    return (runs if runs else [md.split("\n\n", 1)[0]]), rows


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


def _rows_named(paragraph):
    """The row names a joined table's run paragraph lists: "(a, b; only ...): Measured ..."."""
    paragraph = re.sub(r"^(\(from the table in `[^`]*`, medians only\) |\[[^\]]*\] )+", "", paragraph)
    m = re.search(r"\(([^:]*?)\): ", paragraph)
    return m.group(1).split("; only")[0].split(", ") if m else []


def row_order(name):
    """Examples first (CASES order), then the scaled rows by geometry and size."""
    sizes = ["10k", "100k", "1M", "5M"]
    for i, n in enumerate(CASES):
        if name == n:
            return (0, i, 0)
    for i, n in enumerate(SCALED):
        for j, sz in enumerate(sizes):
            if name == f"{n} (~{sz})":
                return (1, i, j)
    return (2, 0, 0)


def _runs_of(r, key):
    """Every run's value of key ('wall_s', 'front_s', ...) of a row that
    carries its runs; a row with only the median of its runs repeats it."""
    if r.get(key + "_all"):
        return [float(x) for x in str(r[key + "_all"]).split()]
    n = r.get("reps") or len(str(r.get("wall_s_all", "")).split()) or 1
    return [r[key]] * n if r.get(key) is not None else []


def combine(key, rows):
    """One row of (input, tool) from the sources' rows of it, in source order."""
    oks = [r for r in rows if r["status"] == "ok"]
    if not oks:  # a failure (timeout, error) beats "not run"
        return dict(next((r for r in rows if not r["status"].startswith("not run")), rows[0]))
    raw = [r for r in oks if not r.get("median_only")]
    med = [r for r in oks if r.get("median_only")]
    nraw = sum(len(_runs_of(r, "wall_s")) for r in raw)
    what = f"{key[0]} / {key[1]}"
    if len(med) > 1 or (med and raw and nraw < 3):
        sys.exit(f"compare_peers_3d: --join: {what}: a median of earlier runs "
                 f"({', '.join(str(r.get('reps') or '?') for r in med)} runs) cannot be joined with "
                 f"{nraw} other run(s); bring 3 or more runs to replace it")
    if not raw:
        return dict(med[0])
    j = dict(raw[0])
    if med and len(raw) == 1:
        j["label"] += " (replacing an earlier table's median)"
    walls, cpus = _runs_of(j, "wall_s"), _runs_of(j, "cpu_s")
    fronts, improves = _runs_of(j, "front_s"), _runs_of(j, "improve_s")
    for r in raw[1:]:
        if j.get("tets") != r.get("tets"):
            if key[1] == "ours":  # our mesher is deterministic: another mesh means another build or input
                sys.exit(f"compare_peers_3d: --join: {what} gave {j.get('tets')} and {r.get('tets')} tets in "
                         "two runs: not the same mesh, not joined")
            j["label"] += f" (another run: {r.get('tets')} tets)"  # the quality columns are the first run's
        walls += _runs_of(r, "wall_s")
        cpus += _runs_of(r, "cpu_s")
        fronts += _runs_of(r, "front_s")
        improves += _runs_of(r, "improve_s")
        j["peak_rss_mib"] = max(j["peak_rss_mib"], r["peak_rss_mib"])
    if len(raw) > 1:
        j.update(wall_s=statistics.median(walls), cpu_s=statistics.median(cpus) if cpus else None,
                 reps=len(walls), wall_s_all=" ".join(f"{x:.4f}" for x in walls),
                 cpu_s_all=" ".join(f"{x:.4f}" for x in cpus))
        j["bytes_per_tet"] = j["peak_rss_mib"] * 2 ** 20 / j["tets"]
        base = RE_STAGES.sub("", RE_FEWER.sub("", j["label"]))
        if fronts and len(fronts) == len(walls):
            j.update(front_s=statistics.median(fronts), improve_s=statistics.median(improves),
                     front_s_all=" ".join(f"{x:.4f}" for x in fronts),
                     improve_s_all=" ".join(f"{x:.4f}" for x in improves))
            base += f" (volume front {fmt_t(j['front_s'])} s, improve {fmt_t(j['improve_s'])} s)"
        j["label"] = base + f" ({len(walls)} runs, from {len(raw)} of the joined runs" + \
            (", replacing an earlier table's median" if med else "") + ")"
    return j


def join_runs(specs, outdir, argv):
    """The markdown of several runs' rows as one table (stable within a row:
    the tools keep their order); also writes the joined rows' CSV, which a
    later join can take as a source."""
    headers, rows = [], []
    for spec in map(str, specs):
        # DIR:tool,tool takes only those tools' rows from DIR (a run whose
        # rows of ours a later build has replaced, say); DIR@word,word (or
        # DIR:tools@words) only the rows whose name contains one of the words.
        spec_rows = ""
        if "@" in spec:
            spec, spec_rows = spec.rsplit("@", 1)
        d, _, only = spec.partition(":")
        p = Path(d)
        hd, rr = parse_table(p.read_text()) if p.is_file() else read_run(p)
        hd = [re.sub(r"^\*\*Run \d+\*\* ", "", h) for h in hd]
        if only:
            keep = set(only.split(","))
            unknown = keep - set(TOOLS)
            if unknown:
                sys.exit(f"compare_peers_3d: --join {spec}: unknown tools {', '.join(sorted(unknown))}")
            rr = [r for r in rr if r["tool"] in keep]
        if spec_rows:
            words = spec_rows.split(",")
            rr = [r for r in rr if any(w in r["input"] for w in words)]
        if not rr:
            sys.exit(f"compare_peers_3d: --join {spec}{'@' + spec_rows if spec_rows else ''}: no rows taken")
        taken = ""
        if only or spec_rows:
            taken = "; only " + (", ".join(only.split(",")) if only else "every tool") + \
                (f" in the rows with {' or '.join(repr(w) for w in spec_rows.split(','))}" if spec_rows else "") + \
                " taken from it"
        if len(hd) == 1:
            got = sorted({r["input"] for r in rr}, key=row_order)
            hd = [f"({', '.join(got)}{taken}): " + hd[0].replace("\n", " ")]
        else:  # a joined table's runs: those that had a row taken
            names = {r["input"] for r in rr}
            hd = [f"[{taken[2:]}] " + h if taken else h for h in hd if names & set(_rows_named(h))]
        if p.is_file():
            hd = [f"(from the table in `{d}`, medians only) " + h for h in hd]
        headers += hd
        rows += rr
    groups = {}
    for r in sorted(rows, key=lambda r: row_order(r["input"])):  # sorted() is stable
        groups.setdefault((r["input"], r["tool"]), []).append(r)
    joined = [combine(k, g) for k, g in groups.items()]
    ours = {j["input"]: j for j in joined if j["tool"] == "ours" and j["status"] == "ok"}
    for j in joined:  # ratios from the joined medians
        j.pop("ratio", None)
        j.pop("cpu_ratio", None)
        o = ours.get(j["input"])
        if j["tool"] != "ours" and j["status"] == "ok" and o:
            j["ratio"] = j["wall_s"] / o["wall_s"]
            if o.get("cpu_s") and j.get("cpu_s"):
                j["cpu_ratio"] = j["cpu_s"] / o["cpu_s"]
    cmdline = "/usr/bin/python3 bench/compare_peers_3d.py " + " ".join(shlex.quote(x) for x in argv)
    lines = [f"This table joins {len(headers)} runs, made side by side on the same machine (one tool at a time "
             "in each run, each tool single-threaded, so two tools ran at once on the 2 cores: absolute times "
             "carry that load; compare ratios within a row, which come from one run). Joined with "
             f"`{cmdline.strip()}`; each run's own command is in its paragraph.", ""]
    for k, hd in enumerate(headers, 1):
        lines += [f"**Run {k}** " + hd, ""]
    names = {r["input"] for r in joined}
    absent = [n for n in CASES if n not in names] + \
        [f"{n} (~{sz})" for n in SCALED for sz in ["10k", "100k", "1M", "5M"] if f"{n} (~{sz})" not in names]
    lines += [("Rows in none of the joined runs: " + ", ".join(absent) + ".") if absent else
              "Every row (the shipped examples and every scaled size) is in one of the joined runs; a run's "
              "\"not selected\" line refers to that run alone.", ""]
    md = "\n".join(lines + [markdown(joined), "", "Goals of issue 8, computed from the rows above:", "",
                            goals(joined, list(SCALED)), ""])
    outdir.mkdir(parents=True, exist_ok=True)
    (outdir / "compare_peers_3d.md").write_text(md)
    write_csv(outdir / "compare_peers_3d.csv", joined)
    return md


def self_test(check):
    """The markdown reader against the writer: a table written by markdown()
    reads back to the same numbers, with the runs a label states."""
    rows = [{"input": "cube10 (~5M)", "h": 0.115, "tool": "ours", "status": "ok",
             "label": "ours (1 of 3 runs: first over 400 s) (volume front 778 s, improve 89.8 s)",
             "wall_s": 873.2, "cpu_s": 838.4, "peak_rss_mib": 1095.2, "tets": 4916151, "min_dihedral": 24.12,
             "max_dihedral": 154.0, "radius_ratio_mean": 0.8741, "pct_below_20": 0.0, "volume_error": 1e-7},
            {"input": "cube10 (~5M)", "h": 0.115, "tool": "gmsh-hxt", "status": "ok", "label": "Gmsh 4.8 HXT",
             "wall_s": 11.04, "cpu_s": 10.7, "peak_rss_mib": 608, "rss_before_mib": 93, "tets": 2542174,
             "min_dihedral": 13.6, "max_dihedral": 152.5, "radius_ratio_mean": 0.778, "pct_below_20": 0.83,
             "volume_error": -2e-4},
            {"input": "sphere_r10 (~5M)", "h": 0.185, "tool": "netgen", "status": "timeout 2400s",
             "label": "Netgen 6.2"}]
    md = "Measured now. Median of 3 runs per row.\n\n" + markdown(rows) + "\n"
    hd, back = parse_table(md)
    o, g, n = back
    check("markdown source: header, tools and status read back",
          hd == ["Measured now. Median of 3 runs per row."] and [r["tool"] for r in back] ==
          ["ours", "gmsh-hxt", "netgen"] and n["status"] == "timeout 2400s")
    check("markdown source: a row of one run carries it (3 significant digits)",
          o["reps"] == 1 and o["wall_s_all"] == "873.0" and o["cpu_s_all"] == "838.0" and o["front_s"] == 778
          and o["improve_s"] == 89.8 and o["tets"] == 4916151 and abs(o["volume_error"] - 0) < 1e-9
          and not o.get("median_only"))
    check("markdown source: an unlabelled row has the run's repetitions and is a median only",
          g["reps"] == 3 and g.get("median_only") == 1 and g["rss_before_mib"] == 93 and g["wall_s"] == 11.0)
    two = dict(o, wall_s_all="900 910", cpu_s_all="880 890", front_s_all="800 790", improve_s_all="90 91",
               reps=2)
    j = combine(("cube10 (~5M)", "ours"), [o, two])
    check("one run joined with two: median of the three, stages too, label says so",
          j["wall_s"] == 900 and j["cpu_s"] == 880 and j["reps"] == 3 and j["front_s"] == 790
          and j["label"] == "ours (volume front 790 s, improve 90 s) (3 runs, from 2 of the joined runs)")
    three = dict(g, wall_s=13.0, wall_s_all="12 13 14", cpu_s_all="11 12 13", reps=3)
    three.pop("median_only")
    j = combine(("cube10 (~5M)", "gmsh-hxt"), [g, three])
    check("a median only is replaced by three runs", j["wall_s"] == 13 and j["reps"] == 3
          and j["label"].endswith("(replacing an earlier table's median)"))
    return back
