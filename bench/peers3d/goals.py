"""Issue 8's goals, judged plainly from a table's rows."""


def goals(rows, scaled_names):
    """Issue 8's goals, judged plainly from the rows: a row where our mesher
    failed, timed out or was not run counts as not met."""
    by = {}
    for r in rows:
        by.setdefault((r["input"], r["h"]), {})[r["tool"]] = r
    ok = lambda c, t: t in c and c[t]["status"] == "ok"  # noqa: E731
    verdict = lambda yes: "**met**" if yes else "**not met**"  # noqa: E731
    out = []
    ours_all = [c for c in by.values() if "ours" in c]
    ours_bad = [c["ours"] for c in ours_all if not ok(c, "ours")]
    if ours_bad:
        kinds = {}
        for r in ours_bad:
            st = r["status"]
            k = ("timeout" if st.startswith("timeout") else "not run (deadline)" if st.startswith("not run")
                 else "error")
            kinds[k] = kinds.get(k, 0) + 1
        out.append(f"* Our mesher gave no mesh on {len(ours_bad)} of {len(ours_all)} rows ("
                   + ", ".join(f"{v} {k}" for k, v in sorted(kinds.items())) + "); those rows meet no goal.")
    ng = [(c["ours"], c["netgen"]) for c in by.values() if ok(c, "ours") and ok(c, "netgen")]
    ng_rows = [c for c in by.values() if "netgen" in c and "ours" in c]
    peers_ng = [c["netgen"] for c in by.values() if ok(c, "netgen")]
    if not ng:
        out.append("* At least 10x Netgen 6.2's end-to-end time on every 3D row, at equal or better minimum dihedral "
                   "angle and mean radius ratio: **not met** (no row has both our mesh and Netgen's).")
    else:
        ratios = [n["wall_s"] / o["wall_s"] for o, n in ng]
        cpu = [n["cpu_s"] / o["cpu_s"] for o, n in ng if n.get("cpu_s") and o.get("cpu_s")]
        both = sum(n["wall_s"] >= 10 * o["wall_s"] and o["min_dihedral"] >= n["min_dihedral"]
                   and o["radius_ratio_mean"] >= n["radius_ratio_mean"] for o, n in ng)
        dih = sum(o["min_dihedral"] >= n["min_dihedral"] for o, n in ng)
        rr = sum(o["radius_ratio_mean"] >= n["radius_ratio_mean"] for o, n in ng)
        out.append(f"* At least 10x Netgen 6.2's end-to-end time on every 3D row at equal or better minimum dihedral "
                   f"and mean radius ratio: {verdict(both == len(ng_rows))}: speed and quality together on {both} of "
                   f"{len(ng_rows)} rows. Netgen's time / ours: {min(ratios):.2f}x to {max(ratios):.2f}x wall"
                   + (f", {min(cpu):.2f}x to {max(cpu):.2f}x CPU" if cpu else "") +
                   f" on the {len(ng)} rows where both meshed ({sum(x >= 10 for x in ratios)} at 10x or more); "
                   f"minimum dihedral no worse than Netgen's on {dih}, mean radius ratio no worse on {rr} of them.")
    if peers_ng:
        out.append(f"* Netgen 6.2 on these rows: minimum dihedral {min(n['min_dihedral'] for n in peers_ng):.1f} to "
                   f"{max(n['min_dihedral'] for n in peers_ng):.1f} degrees, mean radius ratio "
                   f"{min(n['radius_ratio_mean'] for n in peers_ng):.3f} to "
                   f"{max(n['radius_ratio_mean'] for n in peers_ng):.3f} (the bar to meet).")
    big = [c for (name, h), c in by.items() if any(name.startswith(s) and ("100k" in name or "1M" in name)
                                                   for s in scaled_names)]
    gm = [(c["ours"], c["gmsh-delaunay"]) for c in big if ok(c, "ours") and ok(c, "gmsh-delaunay")]
    has_1m = any("1M" in name and ok(c, "ours") for (name, h), c in by.items())
    if not big:
        out.append("* Faster than Gmsh 4.8's Delaunay end to end on the 100k and 1M rows with a better minimum "
                   "dihedral angle: **not measured** (no such rows in this run).")
    else:
        won = sum(g["wall_s"] > o["wall_s"] and o["min_dihedral"] > g["min_dihedral"] for o, g in gm)
        out.append(f"* Faster than Gmsh 4.8's Delaunay end to end on the 100k and 1M rows with a better minimum "
                   f"dihedral angle: {verdict(won == len(big) and has_1m)}: both on {won} of {len(big)} rows"
                   + (f" (faster on {sum(g['wall_s'] > o['wall_s'] for o, g in gm)}, better minimum dihedral on "
                      f"{sum(o['min_dihedral'] > g['min_dihedral'] for o, g in gm)} of the {len(gm)} with both meshes)"
                      if gm else " (no such row has both meshes)")
                   + ("" if has_1m else "; the 1M rows have no mesh of ours in this run") + ".")
    flat_any = False
    for s in scaled_names:
        series = sorted((c["ours"] for (name, h), c in by.items() if name.startswith(s + " (") and ok(c, "ours")),
                        key=lambda o: o["tets"])
        if len(series) >= 2:
            flat_any = True
            per = [o["wall_s"] / o["tets"] * 1e6 for o in series]
            pcpu = [o["cpu_s"] / o["tets"] * 1e6 for o in series]
            mem = series[-1]["peak_rss_mib"] * 2 ** 20 / series[-1]["tets"]
            out.append(f"* {s}: our time per tet {' -> '.join(f'{p:.1f}' for p in per)} us wall, "
                       f"{' -> '.join(f'{p:.1f}' for p in pcpu)} us CPU, from {series[0]['tets']} to "
                       f"{series[-1]['tets']} tets ({max(pcpu) / min(pcpu):.2f}x spread in CPU; goal within 1.5x "
                       f"from 10k to 5M); peak memory {mem:.0f} bytes per tet at {series[-1]['tets']} tets "
                       f"(goal: at most 300 at 5M).")
    # Judged on the series that reach 5M: CPU per tet of the whole process,
    # smallest to largest row, and peak RSS per tet at the 5M row.
    spreads, mems, missing = [], [], []
    for s in scaled_names:
        series = sorted((c["ours"] for (name, h), c in by.items() if name.startswith(s + " (") and ok(c, "ours")),
                        key=lambda o: o["tets"])
        five = [c["ours"] for (name, h), c in by.items() if name == f"{s} (~5M)" and ok(c, "ours")]
        if not five or len(series) < 2:
            missing.append(s)
            continue
        pcpu = [o["cpu_s"] / o["tets"] for o in series]
        spreads.append((s, max(pcpu) / min(pcpu)))
        mems.append((s, five[0]["peak_rss_mib"] * 2 ** 20 / five[0]["tets"], five[0]["tets"]))
    if not spreads:
        out.append("* Time per tet flat within 1.5x from 10k to 5M tets and at most 300 bytes per tet at 5M: "
                   "**not met** (not measured to 5M: no 5M row has a mesh of ours in this run"
                   + ("" if flat_any else "; no scaling series of ours either") + ").")
    else:
        flat = all(x <= 1.5 for _, x in spreads) and not missing
        small = all(b <= 300 for _, b, _ in mems) and not missing
        out.append("* Time per tet flat within 1.5x from 10k to 5M tets: " + verdict(flat) + ": CPU per tet spread "
                   + ", ".join(f"{s} {x:.2f}x" for s, x in spreads)
                   + (f"; no 5M row of ours for {', '.join(missing)}" if missing else "") + ".")
        out.append("* At most 300 bytes per tet at 5M tets: " + verdict(small) + ": "
                   + ", ".join(f"{s} {b:.0f} bytes per tet at {n} tets" for s, b, n in mems)
                   + (f"; no 5M row of ours for {', '.join(missing)}" if missing else "") + ".")
    return "\n".join(out)
