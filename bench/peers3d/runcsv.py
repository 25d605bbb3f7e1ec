"""A run's CSV: one line per (row, tool), every run's time in the "_all"
columns, so that a later join (peers3d.join) can take the runs apart."""

import csv
from pathlib import Path

# The columns of a run's CSV (read_run reads them back; "_all": every
# run's value; median_only: a row of a markdown source, its median alone).
CSV_COLS = ["input", "h", "tool", "label", "status", "reps", "wall_s", "cpu_s", "peak_rss_mib",
            "rss_before_mib", "tets", "points", "min_dihedral", "max_dihedral", "radius_ratio_mean",
            "pct_below_20", "volume", "exact_volume", "volume_error", "ratio", "cpu_ratio", "bytes_per_tet",
            "front_s", "improve_s", "inverted", "wall_s_all", "cpu_s_all", "front_s_all", "improve_s_all",
            "median_only"]
# the columns typed back on reading (the rest are strings)
NUMERIC = {"h", "wall_s", "cpu_s", "peak_rss_mib", "rss_before_mib", "min_dihedral", "max_dihedral",
           "radius_ratio_mean", "pct_below_20", "volume", "exact_volume", "volume_error", "ratio", "cpu_ratio",
           "bytes_per_tet", "front_s", "improve_s"}
INTEGER = {"reps", "tets", "points", "inverted", "median_only"}


def write_csv(path, rows, cols=CSV_COLS):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)


def read_run(d):
    """(header paragraphs, rows) of an earlier run in directory d: the rows
    from its CSV with the numbers typed back (empty cells dropped, as in a
    row built by the run loop), the header from the first paragraph of its .md (a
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
