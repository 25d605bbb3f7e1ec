"""CSG geometry built in Python, as the algebraic3d language builds it.

    from mesher import csg
    cube = csg.orthobrick((0, 0, 0), (1, 1, 1)).bc(1)
    hole = csg.sphere((0.5, 0.5, 0.5), 0.3)
    geo = csg.CSGeometry()
    geo.add(cube - hole, maxh=0.2)
    mesh = geo.generate(maxh=0.25)

A Solid is an immutable tree: primitives (sphere, orthobrick, brick, plane,
cylinder, cone, ellipticcone, torus, ellipsoid, ellipticcylinder,
polyhedron, revolution of a Curve2d, extrusion of a Curve2d along a
Curve3d), copies moved by translate, rotate,
multitranslate and multirotate, combined by ``&``
(and), ``|`` (or), ``-`` (a and not b) and ``~`` (not). ``solid.maxh(h)``,
``.bc(n)``, ``.col(r, g, b)``, ``.transparent()`` and ``.flags(name=value)``
(any ``-name=value`` flag of the language, for flags this module does not
know yet) return a *named* copy: it becomes a ``solid NAME = ... flags;``
declaration, as in a file. A subtree used more than once is declared once
and referred to by name. The statements about solids are methods of
CSGeometry: point, singular_edge, singular_face, singular_point,
identify_periodic, identify_closesurfaces, identify_closeedges,
boundingbox; add_surface adds a surface tlo (``tlo SOLID SURFACE``: the
part of a surface inside a solid, meshed as a sheet). (The language's
``define constant`` has no builder: Python's own variables and arithmetic
are the constants here.)

The builder writes algebraic3d text (``to_geo()``) and the program's own
parser reads it, so a tree means exactly what the same text in a file
means, and every error (an empty tlo, an unbounded solid, a bad flag) comes
from the same checks, located in that text.
"""

import math
import re

__all__ = ["Solid", "CSGeometry", "Curve2d", "Curve3d", "sphere", "orthobrick", "brick", "plane", "cylinder", "cone",
           "ellipticcone", "torus", "ellipsoid", "ellipticcylinder", "polyhedron", "revolution",
           "extrusion", "translate", "rotate", "multitranslate", "multirotate"]

_KEYWORDS = {"algebraic3d", "solid", "tlo", "and", "or", "not", "plane", "plain", "sphere",
             "cylinder", "cone", "orthobrick", "ellipsoid", "ellipticcylinder", "torus",
             "ellipticcone", "polyhedron", "revolution", "translate", "rotate", "multitranslate",
             "multirotate", "brick", "define", "constant", "boundingbox", "point", "singular",
             "curve2d", "curve3d", "identify", "boundarycondition", "boundaryconditionname",
             "extrusion", "tube", "gencyl"}
_NAME = re.compile(r"[A-Za-z][A-Za-z_0-9]*\Z")


def _number(x):
    v = float(x)
    if not math.isfinite(v):
        raise ValueError(f"not a finite number: {x!r}")
    return repr(v)


def _vector(v, what):
    vals = [float(c) for c in v]
    if len(vals) != 3:
        raise ValueError(f"{what} needs 3 coordinates, not {len(vals)}")
    return ", ".join(_number(c) for c in vals)


class Solid:
    """A node of a solid tree (use the primitive functions and operators)."""

    __slots__ = ("_op", "_args", "_children", "_name", "_flags", "_curve", "_path")

    def __init__(self, op, args=None, children=(), name=None, flags=(), curve=None, path=None):
        self._op = op                  # primitive or move keyword, "and", "or", "not", "named"
        self._args = args              # primitive, move: its argument text (a move's before its solid)
        self._children = tuple(children)
        self._name = name
        self._flags = tuple(flags)     # (("-maxh", "0.5"), ...)
        self._curve = curve            # revolution, extrusion: its Curve2d
        self._path = path              # extrusion: its Curve3d

    # -- operators
    def __and__(self, other):
        return Solid("and", children=(self, _solid(other)))

    def __or__(self, other):
        return Solid("or", children=(self, _solid(other)))

    def __sub__(self, other):
        return Solid("and", children=(self, Solid("not", children=(_solid(other),))))

    def __invert__(self):
        return Solid("not", children=(self,))

    # -- flags: a named copy
    def flags(self, **flags):
        """A named copy with the language's flags ``-name=value`` added (True: ``-name``)."""
        base = self if self._op == "named" else None
        old = list(base._flags) if base else []
        for key, value in flags.items():
            key = "-" + key
            old = [(k, v) for k, v in old if k != key]
            if value is False or value is None:
                continue
            old.append((key, None if value is True else _flag_value(value)))
        child = base._children[0] if base else self
        return Solid("named", children=(child,), name=base._name if base else None, flags=old)

    def maxh(self, h):
        return self.flags(maxh=h)

    def bc(self, n):
        if int(n) != n or n < 0:
            raise ValueError(f"bc needs a non-negative integer, not {n!r}")
        return self.flags(bc=int(n))

    def col(self, r, g, b):
        return self.flags(col=(r, g, b))

    def transparent(self):
        return self.flags(transparent=True)

    def named(self, name):
        """A copy declared under this name in the text (for messages and tlo names)."""
        _check_name(name)
        if self._op == "named":
            return Solid("named", children=self._children, name=name, flags=self._flags)
        return Solid("named", children=(self,), name=name)

    def __repr__(self):
        return f"<Solid {self._op}{' ' + self._name if self._name else ''}>"


def _flag_value(v):
    if isinstance(v, (tuple, list)):
        return "[" + ", ".join(_number(c) for c in v) + "]"
    if isinstance(v, bool):
        raise ValueError("a boolean flag takes True or False")
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return _number(v)
    s = str(v)
    if not re.fullmatch(r"[A-Za-z_0-9.+\-]+", s):
        raise ValueError(f"flag value {s!r} is not a number or a name")
    return s


def _check_name(name):
    if not _NAME.match(name) or name in _KEYWORDS:
        raise ValueError(f"{name!r} is not a solid name (letters, digits, _; not a keyword)")


def _solid(x):
    if not isinstance(x, Solid):
        raise TypeError(f"expected a Solid, not {type(x).__name__}")
    return x


def _prim(keyword, *groups):
    return Solid(keyword, args="; ".join(groups))


def sphere(center, radius):
    return _prim("sphere", _vector(center, "center"), _number(radius))


def orthobrick(lo, hi):
    return _prim("orthobrick", _vector(lo, "lo"), _vector(hi, "hi"))


def plane(point, normal):
    """The half-space behind the plane through point with outward normal."""
    return _prim("plane", _vector(point, "point"), _vector(normal, "normal"))


def cylinder(a, b, radius):
    """The infinite cylinder through the axis points a and b."""
    return _prim("cylinder", _vector(a, "a"), _vector(b, "b"), _number(radius))


def cone(a, ra, b, rb):
    return _prim("cone", _vector(a, "a"), _number(ra), _vector(b, "b"), _number(rb))


def torus(center, axis, big_radius, small_radius):
    return _prim("torus", _vector(center, "center"), _vector(axis, "axis"), _number(big_radius),
                 _number(small_radius))


def ellipsoid(center, v1, v2, v3):
    return _prim("ellipsoid", _vector(center, "center"), _vector(v1, "v1"), _vector(v2, "v2"),
                 _vector(v3, "v3"))


def ellipticcylinder(a, v1, v2):
    return _prim("ellipticcylinder", _vector(a, "a"), _vector(v1, "v1"), _vector(v2, "v2"))


def brick(p1, p2, p3, p4):
    """The parallelepiped of corner p1 and its three neighbours p2, p3, p4 (either handedness)."""
    return _prim("brick", _vector(p1, "p1"), _vector(p2, "p2"), _vector(p3, "p3"), _vector(p4, "p4"))


def ellipticcone(a, vl, vs, h, r):
    """The elliptic cone of semi-axes vl, vs at a, r times as wide at height h along vl x vs."""
    return _prim("ellipticcone", _vector(a, "a"), _vector(vl, "vl"), _vector(vs, "vs"), _number(h), _number(r))


def polyhedron(points, triangles):
    """A closed polyhedron: corner points, triangles by 0-based corner indices, normals
    (b - a) x (c - a) outwards (the file's indices are these plus 1)."""
    pts = [_vector(p, f"point {i}") for i, p in enumerate(points)]
    tris = []
    for t in triangles:
        idx = [int(i) for i in t]
        if len(idx) != 3 or any(i != j for i, j in zip(idx, t)):
            raise ValueError(f"a triangle needs 3 integer corner indices, not {t!r}")
        if any(i < 0 or i >= len(pts) for i in idx):
            raise ValueError(f"triangle {t!r} names a corner that does not exist (0 to {len(pts) - 1})")
        tris.append(", ".join(str(i + 1) for i in idx))
    if len(pts) < 4 or len(tris) < 4:
        raise ValueError("a polyhedron needs at least 4 points and 4 triangles")
    return Solid("polyhedron", args="; ".join(pts) + ";; " + "; ".join(tris))


class Curve2d:
    """A plane curve of points and segments (Netgen's curve2d): a segment is
    (i, j), a line, or (i, j, k), a rational quadratic spline from i to k
    with control point j; indices 0-based. For revolution."""

    __slots__ = ("points", "segments", "_text")

    def __init__(self, points, segments):
        self.points = [tuple(float(c) for c in p) for p in points]
        for p in self.points:
            if len(p) != 2:
                raise ValueError(f"a curve2d point needs 2 coordinates, not {len(p)}")
        self.segments = [tuple(int(i) for i in seg) for seg in segments]
        for seg in self.segments:
            if len(seg) not in (2, 3) or any(i < 0 or i >= len(self.points) for i in seg):
                raise ValueError(f"segment {seg!r}: 2 or 3 indices of points 0 to {len(self.points) - 1}")
        groups = [str(len(self.points))] + [f"{_number(x)}, {_number(y)}" for x, y in self.points]
        groups.append(str(len(self.segments)))
        groups += [", ".join([str(len(seg))] + [str(i + 1) for i in seg]) for seg in self.segments]
        self._text = "; ".join(groups)


def revolution(p1, p2, curve):
    """The region of curve turned about the axis from p1 to p2 (x along the axis from p1, y the radius)."""
    if not isinstance(curve, Curve2d):
        raise TypeError(f"expected a Curve2d, not {type(curve).__name__}")
    return Solid("revolution", args=f"{_vector(p1, 'p1')}; {_vector(p2, 'p2')}", curve=curve)


class Curve3d:
    """A space curve of points and segments (Netgen's curve3d), as Curve2d
    with 3 coordinates a point: the path of an extrusion."""

    __slots__ = ("points", "segments", "_text")

    def __init__(self, points, segments):
        self.points = [tuple(float(c) for c in p) for p in points]
        for p in self.points:
            if len(p) != 3:
                raise ValueError(f"a curve3d point needs 3 coordinates, not {len(p)}")
        self.segments = [tuple(int(i) for i in seg) for seg in segments]
        for seg in self.segments:
            if len(seg) not in (2, 3) or any(i < 0 or i >= len(self.points) for i in seg):
                raise ValueError(f"segment {seg!r}: 2 or 3 indices of points 0 to {len(self.points) - 1}")
        groups = [str(len(self.points))] + [_vector(p, "point") for p in self.points]
        groups.append(str(len(self.segments)))
        groups += [", ".join([str(len(seg))] + [str(i + 1) for i in seg]) for seg in self.segments]
        self._text = "; ".join(groups)


def extrusion(path, profile, d):
    """The region of the closed Curve2d profile swept along the Curve3d path, the profile's y
    axis d made normal to the path (Netgen's frame, README "CSG language")."""
    if not isinstance(path, Curve3d):
        raise TypeError(f"expected a Curve3d path, not {type(path).__name__}")
    if not isinstance(profile, Curve2d):
        raise TypeError(f"expected a Curve2d profile, not {type(profile).__name__}")
    return Solid("extrusion", args=_vector(d, "d"), curve=profile, path=path)


_MOVES = ("translate", "rotate", "multitranslate", "multirotate")


def _count(n):
    if int(n) != n or n < 0:
        raise ValueError(f"the number of copies needs a non-negative integer, not {n!r}")
    return str(int(n))


def translate(v, solid):
    return Solid("translate", args=_vector(v, "v"), children=(_solid(solid),))


def rotate(center, angles, solid):
    """Netgen 6.2's rotate: x -> c + Rz(-g) Rx(-b) Rz(-a) (x - c), angles (a, b, g) in radians."""
    return Solid("rotate", args=f"{_vector(center, 'center')}; {_vector(angles, 'angles')}",
                 children=(_solid(solid),))


def multitranslate(v, n, solid):
    """solid, solid + v, ..., solid + n v united."""
    return Solid("multitranslate", args=f"{_vector(v, 'v')}; {_count(n)}", children=(_solid(solid),))


def multirotate(center, angles, n, solid):
    """solid, R solid, ..., R^(n-1) solid united (R as in rotate)."""
    return Solid("multirotate", args=f"{_vector(center, 'center')}; {_vector(angles, 'angles')}; {_count(n)}",
                 children=(_solid(solid),))


def _statement_flags(**flags):
    return "".join(f" -{k}={_flag_value(v)}" for k, v in flags.items() if v is not None)


class CSGeometry:
    """Top-level objects (one domain each), in the order added, and the
    statements about solids (points, singular entities, identifications)."""

    def __init__(self):
        self._tlos = []
        self._sheets = []       # surface tlos: (solid, surface, flags)
        self._statements = []   # (kind, solids, text parts): written after the tlos
        self._box = None

    def _tlo_number(self, tlo):
        if tlo is None:
            return None
        if isinstance(tlo, Solid):
            for k, (s, _, _) in enumerate(self._tlos):
                if s is tlo:
                    return k + 1
            raise ValueError("tlo: the solid is not a top-level object of this geometry (add it first)")
        if int(tlo) != tlo or tlo < 1:
            raise ValueError(f"tlo needs a tlo number from 1 or a solid added, not {tlo!r}")
        return int(tlo)

    def point(self, p):
        """A point the mesh must have as a vertex (inside a tlo or on its boundary)."""
        self._statements.append(("text", (), f"point ({_vector(p, 'point')});"))
        return self

    def _singular(self, kind, solids, factor, levels, maxh, tlo):
        flags = _statement_flags(factor=factor, levels=levels, maxh=maxh, tlo=self._tlo_number(tlo))
        self._statements.append(("singular " + kind, tuple(_solid(s) for s in solids), flags))
        return self

    def singular_edge(self, s1, s2, *, factor=None, levels=None, maxh=None, tlo=None):
        """Refinement towards the edges between a surface of s1 and one of s2 (of tlo only: a solid
        added or its 1-based number)."""
        return self._singular("edge", (s1, s2), factor, levels, maxh, tlo)

    def singular_face(self, s, *, factor=None, levels=None, maxh=None, tlo=None):
        """Refinement towards the faces on s's surfaces (of tlo only)."""
        return self._singular("face", (s,), factor, levels, maxh, tlo)

    def singular_point(self, s1, s2, s3, *, factor=None, levels=None, maxh=None, tlo=None):
        """Refinement towards the vertices on a surface of each of s1, s2, s3."""
        return self._singular("point", (s1, s2, s3), factor, levels, maxh, tlo)

    def identify_periodic(self, s1, s2):
        """Matching surface meshes on the parallel planes s1 and s2 (solids of one plane each)."""
        self._statements.append(("identify periodic", (_solid(s1), _solid(s2)), ""))
        return self

    def identify_closesurfaces(self, s1, s2):
        """Elements across the gap between the parallel planes s1 and s2."""
        self._statements.append(("identify closesurfaces", (_solid(s1), _solid(s2)), ""))
        return self

    def identify_closeedges(self, facet, s1, s2):
        """The edges of facet with s1 and with s2 are close: matched points, one layer across the strip."""
        self._statements.append(("identify closeedges", (_solid(facet), _solid(s1), _solid(s2)), ""))
        return self

    def boundingbox(self, lo, hi):
        """The box in which tlos that interval rules cannot bound are examined."""
        self._box = f"boundingbox ({_vector(lo, 'lo')}; {_vector(hi, 'hi')});"
        return self

    def add(self, solid, *, name=None, **flags):
        """Adds ``tlo NAME flags;`` for solid; flags as Solid.flags (maxh=, col=, transparent=)."""
        _solid(solid)
        if name is not None:
            _check_name(name)
        values = []
        for key, value in flags.items():
            if value is False or value is None:
                continue
            values.append(("-" + key, None if value is True else _flag_value(value)))
        self._tlos.append((solid, name, values))
        return self

    def add_surface(self, solid, surface, **flags):
        """Adds ``tlo SOLID SURFACE flags;``: the part of surface (a solid of one surface, such
        as a plane) inside solid, meshed as a sheet (bc=, bcname=, col=, maxh=)."""
        _solid(solid)
        _solid(surface)
        values = []
        for key, value in flags.items():
            if value is False or value is None:
                continue
            values.append(("-" + key, None if value is True else _flag_value(value)))
        self._sheets.append((solid, surface, values))
        return self

    def to_geo(self):
        """The algebraic3d text of this geometry."""
        used = {}      # id -> how many parents and tlos refer to the node
        nodes = {}
        stack = [s for s, _, _ in self._tlos] + [x for s, f, _ in self._sheets for x in (s, f)]
        for s in stack:
            used[id(s)] = used.get(id(s), 0) + 1
        seen = set()
        while stack:
            s = stack.pop()
            if id(s) in seen:
                continue
            seen.add(id(s))
            nodes[id(s)] = s
            for c in s._children:
                used[id(c)] = used.get(id(c), 0) + 1
                stack.append(c)
        taken = {n for _, n, _ in self._tlos if n} | {s._name for s in nodes.values() if s._name}
        names = {}     # id -> declared name
        lines = ["algebraic3d"]
        counter = [0]

        def fresh():
            while True:
                counter[0] += 1
                n = f"s{counter[0]}"
                if n not in taken:
                    taken.add(n)
                    return n

        def declare(s, name=None):
            if id(s) in names:
                return names[id(s)]
            body = s._children[0] if s._op == "named" else s
            text = expr(body, top=True)
            n = name or s._name or fresh()
            flags = "".join(f" {k}" if v is None else f" {k}={v}" for k, v in s._flags)
            if n in names.values():
                raise ValueError(f"two different solids are named {n!r}")
            lines.append(f"solid {n} = {text}{flags};")
            names[id(s)] = n
            return n

        def declared_here(s, top=False):
            return s._op == "named" or (not top and used.get(id(s), 0) > 1 and s._op in ("and", "or", "not"))

        def pending(s):
            # Would writing s's text first write a declaration line?
            if id(s) in names:
                return False
            return declared_here(s) or any(pending(c) for c in s._children)

        def expr(s, top=False):
            if not top and id(s) in names:
                return names[id(s)]
            if declared_here(s, top):
                return declare(s)
            if s._op in ("and", "or"):
                a, b = s._children
                # The parser numbers surfaces in the order it reads them: if b's
                # text needs a declaration line, a goes into one before it, so
                # the text keeps the tree's left-to-right order.
                if id(a) not in names and pending(b) and a._op != "named":
                    left = declare(Solid("named", children=(a,)))
                    names[id(a)] = left
                return f" {s._op} ".join(_paren(expr(c), c) for c in s._children)
            if s._op == "not":
                c = s._children[0]
                return "not " + _paren(expr(c), c)
            if s._op in _MOVES:
                c = s._children[0]
                return f"{s._op} ({s._args}; {expr(c)})"
            if s._op == "revolution":
                return f"revolution ({s._args}; {curve_name(s._curve)})"
            if s._op == "extrusion":
                return f"extrusion ({curve_name(s._path, 'curve3d')}; {curve_name(s._curve)}; {s._args})"
            return f"{s._op} ({s._args})"

        def _paren(text, child):
            # "not" binds tighter than "and" and "or": only those need parentheses.
            return text if names.get(id(child)) == text or child._op not in ("and", "or") else f"({text})"

        curves = {}    # id(Curve2d or Curve3d) -> its name, declared before the solids

        def curve_name(c, kind="curve2d"):
            if id(c) not in curves:
                n = fresh_curve()
                curves[id(c)] = n
                lines.insert(1 + len(curves) - 1, f"{kind} {n} = ({c._text});")
            return curves[id(c)]

        def fresh_curve():
            k = len(curves)
            while True:
                k += 1
                n = f"c{k}"
                if n not in taken:
                    taken.add(n)
                    return n

        if not self._tlos and not self._sheets:
            raise ValueError("the geometry has no top-level object (use add)")
        for s, name, flags in self._tlos:
            if name and s._op == "named" and s._name and s._name != name:
                raise ValueError(f"solid named {s._name!r} added as tlo {name!r}")
            n = names.get(id(s)) or declare(s, name)
            if name and n != name:
                raise ValueError(f"solid {n!r} is added as tlo {name!r} too")
            tflags = "".join(f" {k}" if v is None else f" {k}={v}" for k, v in flags)
            lines.append(f"tlo {n}{tflags};")
        for s, f, flags in self._sheets:
            n = names.get(id(s)) or declare(s)
            fn = names.get(id(f)) or declare(f)
            tflags = "".join(f" {k}" if v is None else f" {k}={v}" for k, v in flags)
            lines.append(f"tlo {n} {fn}{tflags};")
        if self._box:
            lines.append(self._box)
        for kind, solids, text in self._statements:
            if kind == "text":
                lines.append(text)
                continue
            # The solids named here are declared (a line each, before this one).
            named = [names.get(id(s)) or declare(s) for s in solids]
            lines.append(f"{kind} {' '.join(named)}{text};")
        return "\n".join(lines) + "\n"

    def geometry(self, name="<csg>"):
        """The parsed geometry (mesher.Geometry); errors locate in to_geo()'s text."""
        from . import parse
        return parse(self.to_geo(), name=name, kind="csg")

    def generate(self, **options):
        """geometry().generate(**options): see mesher.generate."""
        return self.geometry().generate(**options)
