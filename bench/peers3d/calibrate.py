"""Equal-count mode's search for h: the h at which a tool makes about a
target number of tets, by a few untimed runs, and the cache of the h found.

The counts of all tools agree within AGREE (15 %: largest / smallest at
most 1.15) when each is within sqrt(1 + AGREE) of the target, so that is
the band a tool is calibrated to (-6.7 % .. +7.2 %)."""

import json
import math
from pathlib import Path

AGREE = 0.15
TRIES = 8  # a count that jumps with h needs a few bisections to show it
JUMP = math.log(1.01)  # a bracket of the target narrower than 1 % in h with both ends outside the band: a jump
MAX_STEP = math.log(2)  # at most a factor 2 in h per try (8x in tets): a wild secant must not ask for a huge mesh


def band(agree=AGREE):
    return math.sqrt(1 + agree)


def within(n, target, agree=AGREE):
    return n is not None and target / band(agree) <= n <= target * band(agree)


def next_h(points, target):
    """The next h to try from the (h, tets) measured so far, in log h: the
    model tets ~ h^-3 from one point; from two or more the secant through the
    two closest to the target (slope -3 if theirs is flat or rising, which
    noise or a plateau gives), kept inside the tightest bracket of the target
    (bisection when the secant leaves it) and within a factor 2 of the last h."""
    y_t = math.log(target)
    pts = [(math.log(h), math.log(n)) for h, n in points]
    x_last = pts[-1][0]
    near = sorted(pts, key=lambda p: abs(p[1] - y_t))
    (x1, y1) = near[0]
    slope = -3.0
    if len(near) > 1:
        (x2, y2) = near[1]
        if x2 != x1:
            s = (y2 - y1) / (x2 - x1)
            slope = s if math.isfinite(s) and s < -0.3 else -3.0
    x = x1 + (y_t - y1) / slope
    br = _bracket(pts, y_t)
    if br:
        (lo, y_lo), (hi, y_hi) = br
        inner = 0.05 * (hi - lo)
        # bisect where the secant leaves the bracket, and where the count falls more than twice as
        # steeply as the model across it (a jump, on which secant steps stagnate)
        if not lo + inner < x < hi - inner or (y_hi - y_lo) / (hi - lo) < -6:
            x = (lo + hi) / 2
    x = min(max(x, x_last - MAX_STEP), x_last + MAX_STEP)
    if any(abs(x - p[0]) < 1e-9 for p in pts):  # a repeat measures nothing new: 1 % toward the target
        x += -0.01 if near[0][1] < y_t else 0.01
    return math.exp(x)


def _bracket(pts, y_t):
    """The tightest ((log h, log n) too many tets, (log h, log n) too few) around the target, or None."""
    above = [p for p in pts if p[1] > y_t]  # h too small: too many tets
    below = [p for p in pts if p[1] < y_t]
    if not above or not below:
        return None
    a, b = max(above), min(below)
    return (a, b) if a[0] < b[0] else None  # else the count is not monotone here: no bracket


def calibrate(count, target, h0, agree=AGREE, tries=TRIES):
    """Searches h with count(h) (tets, or None for a failed run) within the
    band of target. Returns {"h", "tets", "ok", "tries", "points", "why"}:
    ok False after `tries` runs without a count in the band (h, tets: the
    closest one), when the count jumps over the band, or when a run fails
    (why says which)."""
    points = []
    h = h0
    for k in range(tries):
        n = count(h)
        if n is None or n <= 0:
            best = _best(points, target)
            return dict(best, ok=False, tries=k + 1, points=points,
                        why=f"a calibration run failed at h {h:.4g}")
        points.append((h, n))
        if within(n, target, agree):
            return {"h": h, "tets": n, "ok": True, "tries": k + 1, "points": points, "why": ""}
        br = _bracket([(math.log(x), math.log(m)) for x, m in points], math.log(target))
        if br and br[1][0] - br[0][0] < JUMP:
            (x_a, y_a), (x_b, y_b) = br
            return dict(_best(points, target), ok=False, tries=k + 1, points=points,
                        why=f"the count jumps from {math.exp(y_a):.0f} at h {math.exp(x_a):.4g} to "
                            f"{math.exp(y_b):.0f} at h {math.exp(x_b):.4g}, over the band")
        h = next_h(points, target)
    best = _best(points, target)
    return dict(best, ok=False, tries=tries, points=points,
                why=f"not within a factor {band(agree):.3f} of the target after {tries} runs")


def _best(points, target):
    if not points:
        return {"h": None, "tets": None}
    h, n = min(points, key=lambda p: abs(math.log(p[1] / target)))
    return {"h": h, "tets": n}


def first_h(target, known):
    """A first h for target from known (h, tets) pairs by tets ~ h^-3,
    from the pair whose count is nearest to the target."""
    h, n = min(known, key=lambda p: abs(math.log(p[1] / target)))
    return h * (n / target) ** (1 / 3)


class Cache:
    """{case|target|tool: calibration result} in a JSON file, so that a
    repeated run times at the h found before instead of searching again."""

    def __init__(self, path):
        self.path = Path(path)
        self.entries = json.loads(self.path.read_text()).get("entries", {}) if self.path.exists() else {}

    @staticmethod
    def key(case, target, tool):
        return f"{case}|{target}|{tool}"

    def get(self, case, target, tool):
        return self.entries.get(self.key(case, target, tool))

    def known(self, case, tool):
        """(h, tets) of every cached result of tool on case (for a first guess at another target)."""
        return [(e["h"], e["tets"]) for k, e in self.entries.items()
                if k.startswith(f"{case}|") and k.endswith(f"|{tool}") and e.get("h") and e.get("tets")]

    def put(self, case, target, tool, result):
        self.entries[self.key(case, target, tool)] = {k: result.get(k) for k in ("h", "tets", "ok", "tries", "points",
                                                                                 "why", "agree")}
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.path.write_text(json.dumps({"entries": self.entries}, indent=1, sort_keys=True) + "\n")
