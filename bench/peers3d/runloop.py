"""One row of the table measured: every tool's runs on one input,
interleaved (ours, Netgen, Gmsh, TetGen, then again) so that load changes
hit every tool alike, each single run bounded by its timeout and by the
deadline, and the medians made into the row dicts the tables print."""

import shutil
import statistics
import subprocess
import sys
import time

from peers3d.cases import CLOSED_FORM, LABELS
from peers3d.runners import run_ours, run_tetgen, run_worker, tetgen_input
from peers3d.table import fmt_t


class Session:
    """A run's settings and clock. tool_timeout: {tool: s}; deadline: a
    time.time() value or None; single_above, peers_once_without_ours: the
    flags of the same name (0 / False: off)."""

    def __init__(self, tools, reps, mesher, have_mesher, peers_ok, timeout, tool_timeout, deadline, tmp,
                 single_above=0, peers_once_without_ours=False):
        self.tools, self.reps, self.mesher, self.have_mesher = tools, reps, mesher, have_mesher
        self.peers_ok, self.timeout, self.tool_timeout, self.deadline = peers_ok, timeout, tool_timeout, deadline
        self.tmp, self.single_above, self.peers_once_without_ours = tmp, single_above, peers_once_without_ours
        self.started = time.time()
        self._exact = {}

    def log(self, msg):
        print(f"[{time.time() - self.started:7.1f}s] {msg}", file=sys.stderr, flush=True)

    def budget(self, tool):
        """(timeout for the next run of tool, True if the deadline shortened it); None: past the deadline."""
        t = self.tool_timeout.get(tool, self.timeout)
        if self.deadline is None:
            return t, False
        left = self.deadline - time.time()
        if left <= 1:
            return None
        return (left, True) if left < t else (t, False)

    def exact_volume(self, path, h):
        if path not in self._exact:
            # closed form first: OCC's mass of affinely mapped solids (ellipsoid, elliptic
            # cylinder: BSpline surfaces, exact to 1e-15) is integrated only to ~1e-3
            r = run_worker("volume", path, h, self.tmp, self.timeout) if self.peers_ok and \
                path.stem not in CLOSED_FORM else {}
            self._exact[path] = CLOSED_FORM.get(path.stem) or r.get("exact_volume")
        return self._exact[path]

    def tetgen_surface(self, path, h):
        """(smesh path or None, label or the reason there is none)."""
        if not shutil.which("tetgen"):
            return None, "n/a: tetgen not installed"
        if not (self.have_mesher or self.peers_ok):
            return None, "n/a: no surface mesh (neither our mesher nor Netgen)"
        try:
            return tetgen_input(self.mesher if self.have_mesher else "false", path, h, self.tmp,
                                (self.budget("tetgen") or (1, 0))[0])
        except subprocess.TimeoutExpired:
            return None, "n/a: no surface mesh (timeout)"

    def run_one(self, tool, path, h, smesh=None):
        """One run of tool on path at h (TetGen: on smesh, its surface at h)."""
        b = self.budget(tool)
        if b is None:
            return {"status": "not run: deadline"}
        if tool == "ours":
            r = run_ours(self.mesher, path, h, self.tmp, b[0]) if self.have_mesher else \
                {"status": f"n/a: {self.mesher} not built"}
        elif tool == "tetgen":
            r = run_tetgen(smesh, h, b[0])
        elif not self.peers_ok:
            return {"status": "n/a: peer not installed"}
        else:
            r = run_worker(tool, path, h, self.tmp, b[0])
        if b[1] and r["status"].startswith("timeout"):
            r["status"] = "not run: deadline (cut while running)"
        return r

    def measure(self, name, path, hs, tools=None):
        """The rows (one per tool, of tools or else the session's) of input `name`: hs[tool] is the tool's h."""
        tools, reps = tools or self.tools, self.reps
        if self.budget("ours") is None:
            return [{"input": name, "h": hs[t], "tool": t, "label": LABELS[t], "status": "not run: deadline"}
                    for t in tools]
        exact = self.exact_volume(path, hs[tools[0]])
        runs = {t: [] for t in tools}
        failed, labels, fewer = {}, {t: LABELS[t] for t in tools}, {}
        smesh = None
        if "tetgen" in tools:
            smesh, lab = self.tetgen_surface(path, hs["tetgen"])
            if smesh is None:
                failed["tetgen"] = {"status": lab}
            else:
                labels["tetgen"] = lab
        for rep in range(reps):
            for tool in tools:
                if tool in failed:
                    continue
                r = self.run_one(tool, path, hs[tool], smesh)
                if r["status"].startswith("not run: deadline") and runs[tool]:
                    failed[tool], fewer[tool] = None, "deadline"  # the finished runs stay: median of fewer
                    self.log(f"{name} h={hs[tool]:g} {tool} rep {rep + 1}: deadline")
                    continue
                if r["status"] != "ok":
                    failed[tool] = r  # a failure repeats: do not spend the time again
                runs[tool].append(r)
                if r["status"] == "ok" and rep == 0 and reps > 1 and 0 < self.single_above < r["wall_s"]:
                    failed[tool], fewer[tool] = None, f"first over {self.single_above:g} s"
                if r["status"] == "ok" and rep == 0 and reps > 1 and self.peers_once_without_ours and \
                        tool != "ours" and failed.get("ours"):
                    failed[tool], fewer[tool] = None, "no mesh of ours on this row"
                self.log(f"{name} h={hs[tool]:g} {tool} rep {rep + 1}: {r['status']}"
                         + (f" {r['wall_s']:.3f}s {r['tets']} tets" if r["status"] == "ok" else ""))
        return self._rows(name, hs, tools, exact, runs, failed, labels, fewer)

    def _rows(self, name, hs, tools, exact, runs, failed, labels, fewer):
        rows, ours = [], None
        for tool in tools:
            row = {"input": name, "h": hs[tool], "tool": tool, "label": labels[tool]}
            if failed.get(tool):
                row["status"] = failed[tool]["status"]
                rows.append(row)
                continue
            rr = runs[tool]
            if len(rr) < self.reps:
                row["label"] += f" ({len(rr)} of {self.reps} runs: {fewer.get(tool, 'deadline')})"
            last = rr[-1]
            row.update({k: last.get(k) for k in ("tets", "points", "min_dihedral", "max_dihedral",
                                                  "radius_ratio_mean", "pct_below_20", "volume", "inverted")})
            row.update(status="ok", reps=len(rr), wall_s=statistics.median(r["wall_s"] for r in rr),
                       cpu_s=statistics.median(r["cpu_s"] for r in rr),
                       peak_rss_mib=max(r["peak_rss_kib"] for r in rr) / 1024,
                       rss_before_mib=(last["rss_before_kib"] / 1024) if last.get("rss_before_kib") else None,
                       wall_s_all=" ".join(f"{r['wall_s']:.4f}" for r in rr),
                       cpu_s_all=" ".join(f"{r['cpu_s']:.4f}" for r in rr), exact_volume=exact,
                       volume_error=(row["volume"] - exact) / exact if exact and row.get("volume") else None)
            if row.get("tets"):
                row["bytes_per_tet"] = row["peak_rss_mib"] * 2 ** 20 / row["tets"]
            if tool == "ours":
                ours = row
                tm = [r.get("timings") or {} for r in rr]
                if all("volume front" in t for t in tm):
                    row["front_s"] = statistics.median(t["volume front"] for t in tm)
                    row["improve_s"] = statistics.median(t.get("volume improve", 0) for t in tm)
                    row["front_s_all"] = " ".join(f"{t['volume front']:.4f}" for t in tm)
                    row["improve_s_all"] = " ".join(f"{t.get('volume improve', 0):.4f}" for t in tm)
                    row["label"] += f" (volume front {fmt_t(row['front_s'])} s, improve {fmt_t(row['improve_s'])} s)"
            elif ours:
                row["ratio"] = row["wall_s"] / ours["wall_s"]
                if ours.get("cpu_s") and row.get("cpu_s"):
                    row["cpu_ratio"] = row["cpu_s"] / ours["cpu_s"]
            if row.get("inverted"):
                row["label"] += f" ({row['inverted']} inverted tets)"
            rows.append(row)
        return rows
