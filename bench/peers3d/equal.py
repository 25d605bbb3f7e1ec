"""Equal-count mode (`--equal-count 50k,300k`): for each case and target
tet count, each tool's h is searched by untimed runs (peers3d.calibrate;
the h found is cached), then the tools are timed at their own h as in the
default mode (interleaved, medians of --reps, CPU and wall). The table
gives each tool's h, tets and throughput, and says whether the counts agree."""

import math

from peers3d.calibrate import AGREE, TRIES, band, calibrate, first_h, within
from peers3d.cases import CASES, LABELS, SCALED, SIZES
from peers3d.runcsv import CSV_COLS
from peers3d.table import fmt_rate, fmt_t

DEFAULT_CASES = ["p3_cubespheres", "cube10", "sphere_r10"]  # issue 18's rows
CSV_COLS_EQUAL = CSV_COLS + ["case", "target", "tets_per_cpu_s", "tets_per_wall_s", "our_x_cpu", "our_x_wall",
                             "calib_ok", "calib_from", "calib_why", "calib_points"]
# tets at the same h relative to ours, for a first guess only (TetGen's volume bound is
# the regular tet of edge h: 3-5x the others' counts; Gmsh has no curvature sizing)
PRIOR = {"tetgen": 4.0}


def parse_targets(text):
    """[(label, tets)] from "50k,300k,1M,20000"."""
    out = []
    for w in filter(None, (x.strip() for x in text.split(","))):
        mult = {"k": 1e3, "M": 1e6}.get(w[-1], 1)
        try:
            n = int(round(float(w[:-1] if mult != 1 else w) * mult))
        except ValueError:
            raise ValueError(f"--equal-count: not a tet count: {w!r} (e.g. 50k, 300k, 1M)")
        if n < 100:
            raise ValueError(f"--equal-count: {w!r} is too few tets to calibrate")
        out.append((w, n))
    return out


def nominal(case, tool):
    """(h, tets) pairs known for case without a run: the scaled rows' h at their
    nominal sizes, an example's listed h at a few thousand tets."""
    scale = PRIOR.get(tool, 1.0)
    if case in SCALED:
        return [(h, scale * float(s[:-1]) * (1e3 if s.endswith("k") else 1e6)) for s, h in SCALED[case].items()
                if s in SIZES]
    return [(CASES[case], scale * 5000)]


def calibrate_tool(s, cache, case, path, target, tool, fresh=False, tries=TRIES, agree=AGREE):
    """The calibration of tool on case for target: the cached one unless fresh,
    else a new search, cached. Adds "from": how h was found."""
    if not fresh:
        got = cache.get(case, target, tool)
        if got and got.get("agree") == agree:  # searched for another band: search again
            return dict(got, **{"from": "cached"})
    failed = {}

    def count(h):
        smesh = None
        if tool == "tetgen":
            smesh, lab = s.tetgen_surface(path, h)
            if smesh is None:
                failed["status"] = lab
                return None
        r = s.run_one(tool, path, h, smesh)
        s.log(f"calibrating {case} ~{target} {tool}: h={h:.4g} {r['status']}"
              + (f" {r['tets']} tets" if r["status"] == "ok" else ""))
        if r["status"] != "ok":
            failed["status"] = r["status"]
            return None
        return r["tets"]
    known = cache.known(case, tool) or nominal(case, tool)
    res = calibrate(count, target, first_h(target, known), agree, tries)
    if failed:
        res["why"] += f" ({failed['status']})"
    if not failed:  # a failed run (timeout, deadline, error) may go another way next time: not cached
        cache.put(case, target, tool, dict(res, agree=agree))
    return dict(res, **{"from": f"search stopped after {len(res['points'])} runs" if failed else
                        f"{res['tries']} run" + ("s" if res["tries"] > 1 else "")})


def run_case(s, cache, case, path, label, target, fresh=False, tries=TRIES, agree=AGREE):
    """The rows of one case at one target: calibration per tool, then the timed runs."""
    name = f"{case} (~{label} equal)"
    cal = {t: calibrate_tool(s, cache, case, path, target, t, fresh, tries, agree) for t in s.tools}
    timed = [t for t in s.tools if cal[t]["h"]]
    rows = s.measure(name, path, {t: cal[t]["h"] for t in timed}, timed) if timed else []
    by = {r["tool"]: r for r in rows}
    out = []
    for t in s.tools:
        c = cal[t]
        r = by.get(t) or {"input": name, "h": c["h"], "tool": t, "label": LABELS[t],
                          "status": "not run: deadline" if "(not run: deadline" in c["why"] else "n/a: no h found"}
        r.update(case=case, target=target, target_label=label, calib_ok=int(bool(c["ok"])),
                 calib_from=c["from"], calib_why=c["why"],
                 calib_points=" ".join(f"{h:.4g}:{n}" for h, n in c.get("points", [])))
        if r["status"] == "ok":
            r["tets_per_cpu_s"] = r["tets"] / r["cpu_s"] if r.get("cpu_s") else None
            r["tets_per_wall_s"] = r["tets"] / r["wall_s"]
        out.append(r)
    ours = by.get("ours") if by.get("ours", {}).get("status") == "ok" else None
    for r in out:
        if ours and r["status"] == "ok":
            if r.get("tets_per_cpu_s") and ours.get("tets_per_cpu_s"):
                r["our_x_cpu"] = ours["tets_per_cpu_s"] / r["tets_per_cpu_s"]
            r["our_x_wall"] = ours["tets_per_wall_s"] / r["tets_per_wall_s"]
    return out


def markdown(rows, agree=AGREE):
    head = ["case", "target tets", "tool", "h", "tets", "vs target", "wall s (median)", "CPU s", "tets per CPU s",
            "tets per wall s", "ours / tool per CPU s", "ours / tool per wall s", "min dihedral",
            "mean radius ratio", "% tets < 20°", "peak RSS MiB", "h from"]
    out = ["| " + " | ".join(head) + " |", "| --- | ---: | --- | " + " | ".join(["---:"] * (len(head) - 3)) + " |"]
    for r in rows:
        h = "—" if r.get("h") is None else f"{r['h']:.4g}"
        how = r["calib_from"] + ("" if r["calib_ok"] else f"; {r['calib_why']}")
        if r["status"] != "ok":
            cells = [r["case"], str(r["target"]), r["label"], h, r["status"]] + [""] * (len(head) - 6) + [how]
            out.append("| " + " | ".join(cells) + " |")
            continue
        dev = r["tets"] / r["target"] - 1
        mark = "" if within(r["tets"], r["target"], agree) else " (outside)"
        x = (lambda k: "1" if r["tool"] == "ours" else (f"{r[k]:.2f}x" if r.get(k) else "—"))  # noqa: E731
        cells = [r["case"], str(r["target"]), r["label"], h, str(r["tets"]), f"{100 * dev:+.1f} %{mark}",
                 fmt_t(r["wall_s"]), fmt_t(r.get("cpu_s")), fmt_rate(r["tets"], r.get("cpu_s")),
                 fmt_rate(r["tets"], r["wall_s"]), x("our_x_cpu"), x("our_x_wall"), f"{r['min_dihedral']:.1f}",
                 f"{r['radius_ratio_mean']:.3f}", f"{r['pct_below_20']:.2f}", f"{r['peak_rss_mib']:.0f}", how]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def groups(rows):
    g = {}
    for r in rows:
        g.setdefault((r["case"], r["target"], r["target_label"]), []).append(r)
    return g


def _agree(a, b, agree):
    return max(a, b) <= (1 + agree + 1e-12) * min(a, b)


def agreement(rows, agree=AGREE):
    """One line per case and target: do the tools' tet counts (of the timed
    runs) agree within agree, all of them, and each peer's with ours?"""
    out = []
    for (case, target, label), rr in groups(rows).items():
        ok = [r for r in rr if r["status"] == "ok"]
        missing = [r["label"] for r in rr if r["status"] != "ok"]
        if len(ok) < 2:
            out.append(f"* {case} ~{label}: fewer than two tools meshed: **no counts to compare**.")
            continue
        lo, hi = min(ok, key=lambda r: r["tets"]), max(ok, key=lambda r: r["tets"])
        q = hi["tets"] / lo["tets"]
        ours = next((r for r in ok if r["tool"] == "ours"), None)
        pairs = "" if not ours or _agree(lo["tets"], hi["tets"], agree) else \
            "; with ours (" + str(ours["tets"]) + "): " + ", ".join(
                f"{r['label']} {r['tets'] / ours['tets']:.3f} " + ("agrees" if _agree(r["tets"], ours["tets"], agree)
                                                                    else "does not")
                for r in ok if r is not ours)
        out.append(f"* {case} ~{label}: {lo['tets']} ({lo['label']}) to {hi['tets']} ({hi['label']}) tets, largest / "
                   f"smallest {q:.3f}: counts " + (f"**agree within {100 * agree:g} %**" if q <= 1 + agree + 1e-12
                                                    else f"**do not agree within {100 * agree:g} %**") + pairs
                   + (f"; no mesh from {', '.join(missing)}" if missing else "")
                   + "".join(f"; {r['label']} is outside the band at its cached h (--recalibrate searches again)"
                             for r in ok if r["calib_from"] == "cached" and r["calib_ok"]
                             and not within(r["tets"], target, agree))
                   + ".")
    return "\n".join(out)


def goals(rows, agree=AGREE):
    """Issue 18's throughput goals at equal counts, per CPU second: ours
    against a peer where their two counts agree (other pairs are not judged)."""
    pairs = {}  # tool: [(case, target label, ours / its throughput per CPU s)]
    skipped = {}
    for (case, target, label), rr in groups(rows).items():
        ok = {r["tool"]: r for r in rr if r["status"] == "ok"}
        o = ok.get("ours")
        for t, r in ok.items():
            if o and t != "ours" and r.get("our_x_cpu"):
                if _agree(o["tets"], r["tets"], agree):
                    pairs.setdefault(t, []).append((case, target, label, r["our_x_cpu"]))
                else:
                    skipped.setdefault(t, []).append(f"{case} ~{label}")
    out = []
    for tool, need, what in (("netgen", 10, "at least 10x Netgen 6.2"),
                             ("gmsh-delaunay", 1, "at least Gmsh 4.8 Delaunay (one thread)")):
        xs = pairs.get(tool, [])
        skip = (f"; not judged where the counts differ by more than {100 * agree:g} %: "
                + ", ".join(skipped[tool])) if skipped.get(tool) else ""
        if not xs:
            out.append(f"* Our throughput per CPU second {what}: **not measured** (no case with both meshes and "
                       f"agreeing counts){skip}.")
            continue
        met = all(x >= need for *_, x in xs)
        out.append(f"* Our throughput per CPU second {what}: " + ("**met**" if met else "**not met**") + ": "
                   + ", ".join(f"{c} ~{lab} {x:.2f}x" for c, _, lab, x in xs) + skip + ".")
    floor_cases = ("p3_cubespheres", "sphere_r10")
    floor = {c: x for c, target, _, x in pairs.get("gmsh-delaunay", [])
             if c in floor_cases and abs(math.log(target / 3e5)) < 0.01}
    missing = [c for c in floor_cases if c not in floor]
    verdict = "**not met**" if any(x < 1 for x in floor.values()) else "**met**" if not missing else \
        "**not judged**"
    out.append("* The floor (at least Gmsh 4.8 Delaunay per CPU second on p3 and the sphere at ~300k): " + verdict
               + "".join(f", {c} {x:.2f}x" for c, x in floor.items())
               + (f"; not measured at 300k with agreeing counts: {', '.join(missing)}" if missing else "") + ".")
    return "\n".join(out)


def describe(agree=AGREE, tries=TRIES):
    return (f"Equal tet counts: each tool's h was searched (untimed runs; tets ~ h^-3 first, then secant or "
            f"bisection in log h) until its count was within a factor sqrt({1 + agree:g}) of the target "
            f"({100 * (1 / band(agree) - 1):+.1f} % to {100 * (band(agree) - 1):+.1f} %, so that any two tools agree "
            f"within {100 * agree:g} %), at most {tries} runs; \"h from\" says how "
            "many runs found it or that it was cached. Throughput: tets / median time. Ours is the whole "
            "process; Netgen and Gmsh the meshing call; TetGen its process on our surface (volume stage only).")
