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

import re
import shlex
import statistics
import sys
from pathlib import Path

from peers3d.cases import CASES, SCALED, SIZES, TOOLS
from peers3d.goals import goals
from peers3d.runcsv import read_run, write_csv
from peers3d.table import RE_FEWER, RE_STAGES, fmt_t, markdown, parse_table


def _rows_named(paragraph):
    """The row names a joined table's run paragraph lists: "(a, b; only ...): Measured ..."."""
    paragraph = re.sub(r"^(\(from the table in `[^`]*`, medians only\) |\[[^\]]*\] )+", "", paragraph)
    m = re.search(r"\(([^:]*?)\): ", paragraph)
    return m.group(1).split("; only")[0].split(", ") if m else []


def row_order(name):
    """Examples first (CASES order), then the scaled rows by geometry and size."""
    for i, n in enumerate(CASES):
        if name == n:
            return (0, i, 0)
    for i, n in enumerate(SCALED):
        for j, sz in enumerate(SIZES):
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
        [f"{n} (~{sz})" for n in SCALED for sz in SIZES if f"{n} (~{sz})" not in names]
    lines += [("Rows in none of the joined runs: " + ", ".join(absent) + ".") if absent else
              "Every row (the shipped examples and every scaled size) is in one of the joined runs; a run's "
              "\"not selected\" line refers to that run alone.", ""]
    md = "\n".join(lines + [markdown(joined), "", "Goals of issue 8, computed from the rows above:", "",
                            goals(joined, list(SCALED)), ""])
    outdir.mkdir(parents=True, exist_ok=True)
    (outdir / "compare_peers_3d.md").write_text(md)
    write_csv(outdir / "compare_peers_3d.csv", joined)
    return md
