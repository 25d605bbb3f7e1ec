"""mesher: the advancing-front mesh generator of Schöberl's paper, from Python.

    import mesher
    geo = mesher.load("examples/csg/p1_cylsphere.geo")    # .geo or .in2d
    mesh = geo.generate(maxh=25)                          # the program's options
    print(mesh.quality()["min_dihedral"], mesh.tets.shape)
    mesh.write("p1.vol")                                  # .vol .msh .vtu .mesh .stl
    m2 = geo.generate(maxh=25, order=2)                   # + mid-edge nodes: m2.tets10
    dm = m2.to_dolfinx()                                  # DOLFINx mesh and meshtags

Geometry comes from a file (load), from text (parse) or from the CSG
builder (mesher.csg). generate() takes every option of ``mesher --help``
under the same name (dashes become underscores) with the same default,
plus ``output`` (-o, a path or a list), ``progress`` (a callback taking a
ProgressEvent) and runs the same pipeline as the program, checks included;
the GIL is released while it meshes, and Ctrl-C (KeyboardInterrupt) stops
it. Errors: GeometryError (a bad geometry or mesh file, with file, line,
col, message), OptionError, MeshingError; OSError for files.
"""

import json
from collections import namedtuple

from . import _mesher
from ._mesher import GeometryError, MeshingError, OptionError, __version__

__all__ = ["Geometry", "Mesh", "ProgressEvent", "GeometryError", "OptionError", "MeshingError",
           "load", "parse", "generate", "read", "csg", "dolfinx_order", "__version__"]

ProgressEvent = namedtuple("ProgressEvent", "stage unit count seconds finished")
ProgressEvent.__doc__ = """One progress report: the stage ("surface", "volume front", ...), its unit
("triangles", "tets", ...), the count so far, the seconds since the stage
began, and whether the stage is finished (its last report)."""

_DEFAULTS = _mesher._defaults()


class _Unset(float):
    """A keyword's default that --fineness may replace: equal to the
    program's default, but not passed on, so that a preset sets it (an
    explicit value, even the same number, is passed and wins)."""


_PRESET = ("grading", "curvature_safety", "segments_per_edge")
for _k in _PRESET:
    _DEFAULTS[_k] = _Unset(_DEFAULTS[_k])


class Geometry:
    """A parsed CSG (.geo) or plane (.in2d) geometry."""

    def __init__(self, native, text=None):
        self._g = native
        self.text = text  # the source text when it was given as text

    @property
    def kind(self):
        """'csg' or 'plane'."""
        return self._g.kind

    @property
    def name(self):
        """The file, or the name given to the text: messages use it."""
        return self._g.name

    @property
    def num_tlos(self):
        return self._g.num_tlos

    def generate(self, **options):
        """The mesh: see mesher.generate."""
        return generate(self, **options)

    def __repr__(self):
        return f"<mesher.Geometry {self.kind} {self.name!r}>"


def load(path):
    """Reads a .geo or .in2d file (by content, then extension, as the program)."""
    return Geometry(_mesher._load(str(path)))


def parse(text, name="<string>", kind=None):
    """Parses geometry text; kind 'csg' or 'plane' (default: by content, then name)."""
    return Geometry(_mesher._parse(text, name, kind or ""), text)


def read(path):
    """Reads a mesh file (.vol .msh .vtu .mesh, as mesher --check does)."""
    return Mesh(_mesher._read(str(path)))


def _args(options):
    """--name=value strings for the program's own option parser."""
    args = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        flag = "--" + key.replace("_", "-")
        if key == "output":
            outputs = [value] if isinstance(value, (str, bytes)) or hasattr(value, "__fspath__") else value
            args += ["--output=" + str(o) for o in outputs]
        elif value is True:
            args.append(flag)
        else:
            text = repr(value) if isinstance(value, float) else str(value)
            if text == "":
                raise OptionError(f"option '{flag}' needs a value")
            args.append(f"{flag}={text}")
    return args


def generate(geometry, *, maxh=None, grading=_DEFAULTS["grading"],
             curvature_safety=_DEFAULTS["curvature_safety"], chordal_error=_DEFAULTS["chordal_error"],
             torus_factor=_DEFAULTS["torus_factor"],
             curvature_scope=_DEFAULTS["curvature_scope"], segments_per_edge=_DEFAULTS["segments_per_edge"],
             fineness=None, meshsize_file=None, optimize_steps=_DEFAULTS["optimize_steps"],
             stage=_DEFAULTS["stage"], output=(), report=None, msh_version=_DEFAULTS["msh_version"],
             order=_DEFAULTS["order"], threads=_DEFAULTS["threads"], regions=_DEFAULTS["regions"],
             core=_DEFAULTS["core"], core_repairs=_DEFAULTS["core_repairs"], prisms=_DEFAULTS["prisms"], max_front_steps=_DEFAULTS["max_front_steps"], max_elements=_DEFAULTS["max_elements"],
             force=_DEFAULTS["force"], interpret=_DEFAULTS["interpret"], quiet=_DEFAULTS["quiet"],
             verbose=_DEFAULTS["verbose"], progress=None):
    """Meshes geometry (a Geometry, a mesher.csg.CSGeometry or a file path).

    The options are the program's (``mesher --help``), with the same
    defaults: maxh (-h; None: from the geometry), grading, curvature_safety,
    chordal_error, torus_factor (a torus's radius rule h <= r / (curvature_safety
    * torus_factor); 1: as any surface), curvature_scope ('surface' or 'point'),
    segments_per_edge,
    fineness (None, or Netgen's preset 'very-coarse' ... 'very-fine': it sets
    grading, curvature_safety and segments_per_edge where they are not
    given), meshsize_file (Netgen's mesh-size file: local h at points and
    along segments; a bad file raises GeometryError with its place),
    optimize_steps,
    stage ('volume', 'surface'; 'points' and 'edges' only write the .vtu
    outputs and return None), output (-o: a path or a list of them, written
    as the program writes them), report (--report FILE.json), msh_version,
    order (2: curved second-order elements, in the output files and in
    the returned Mesh: see Mesh.order), threads, regions, core ('auto', 'on', 'off'), core_repairs, prisms ('keep',
    'split': identify closesurfaces' prism layers; the returned Mesh and the
    files it writes have the layer as tets either way, its arrays being of
    tets and triangles), max_front_steps,
    max_elements, force, interpret, quiet, verbose (the progress lines and the summary on stderr, as the
    program prints them; quiet=True silences them). progress: called with
    a ProgressEvent about 20 times a second while a stage runs and once at
    its end; an exception from it stops the run and is raised here.

    Returns a Mesh. Raises OptionError for a bad option, GeometryError for
    bad geometry (as the program's exit status 2), MeshingError when a stage
    fails (exit status 1; the message names the stage and the place).
    """
    if not isinstance(geometry, Geometry):
        if hasattr(geometry, "geometry"):
            geometry = geometry.geometry()
        else:
            geometry = load(geometry)
    options = dict(maxh=maxh, grading=grading, curvature_safety=curvature_safety,
                   chordal_error=chordal_error, torus_factor=torus_factor, curvature_scope=curvature_scope,
                   segments_per_edge=segments_per_edge, fineness=fineness,
                   meshsize_file=None if meshsize_file is None else str(meshsize_file),
                   optimize_steps=optimize_steps, stage=stage, output=output, report=report,
                   msh_version=msh_version, order=order, threads=threads, regions=regions,
                   core=core, core_repairs=core_repairs, prisms=prisms, max_front_steps=max_front_steps, max_elements=max_elements, force=force,
                   interpret=interpret, quiet=quiet, verbose=verbose)
    for key in _PRESET:
        if type(options[key]) is _Unset:
            options[key] = None  # the program's default, or the preset's
    callback = None
    if progress is not None:
        def callback(stage, unit, count, seconds, finished):
            progress(ProgressEvent(stage, unit, count, seconds, finished))
    rc, native, report_json = _mesher._generate(geometry._g, _args(options), callback)
    if rc != 0:
        rep = json.loads(report_json)
        if rc == 2:
            raise OptionError(rep.get("error", "bad usage"))
        raise MeshingError(rep.get("error", "meshing failed"))
    return Mesh(native) if native is not None else None


class Mesh:
    """A checked mesh. Its arrays are read-only numpy views of the mesh's own
    storage (no copy; they keep the mesh alive), indices 0-based:

    points (n, 3) float64; tets (n, 4) int32 (positively oriented) with
    tet_domains; triangles (n, 3) int32: the surface triangles of a 3D mesh
    (normal from domain_in to domain_out) with triangle_faces (the face
    descriptor, a row of faces) and, computed, triangle_bcs,
    triangle_surfaces, triangle_domains (n, 2: in, out); of a 2D mesh the
    elements, counterclockwise, with triangle_domains (n,); segments (n, 2)
    with segment_index (3D: edge number, 2D: boundary condition),
    segment_left / segment_right (3D: face descriptors, 2D: domains);
    faces (n, 4): surface, bc, domain_in, domain_out per face descriptor.

    Second order (generate(order=2), or read() of a second-order file):
    order is 2 and every edge of the mesh has one mid node (mesh.order 1:
    none, the arrays below are empty). points stay the corners (the linear
    mesh, whose checks and quality figures are those above); mid_nodes
    (k, 3) are the mid nodes, on the surfaces and edges of the geometry,
    node id len(points) + k; nodes (len(points) + k, 3) is both (a new
    array). tets10 (n, 10): the tet's 4 corners, then the nodes of its
    edges 01 12 02 03 13 23 (VTK's order); triangles6 (n, 6): corners, then
    01 12 02; segments3 (n, 3): ends, then the middle. The raw pieces
    (views): tet_edge_nodes (n, 6), triangle_edge_nodes (n, 3),
    segment_mid_nodes (n,), mid_node_ends (k, 2) (each mid node's edge).
    dolfinx_order() permutes these rows to DOLFINx's (basix's) order and
    to_dolfinx() makes a DOLFINx mesh with cell and facet tags.
    """

    def __init__(self, native):
        self._m = native
        self._report = None

    dim = property(lambda self: self._m.dim)
    points = property(lambda self: self._m.points)
    tets = property(lambda self: self._m.tets)
    tet_domains = property(lambda self: self._m.tet_domains)
    triangles = property(lambda self: self._m.triangles)
    triangle_faces = property(lambda self: self._m.triangle_faces)
    triangle_bcs = property(lambda self: self._m.triangle_bcs)
    triangle_surfaces = property(lambda self: self._m.triangle_surfaces)
    segments = property(lambda self: self._m.segments)
    segment_index = property(lambda self: self._m.segment_index)
    segment_left = property(lambda self: self._m.segment_left)
    segment_right = property(lambda self: self._m.segment_right)
    faces = property(lambda self: self._m.faces)
    order = property(lambda self: self._m.order, doc="1, or 2 with mid-edge nodes (see the class doc)")
    mid_nodes = property(lambda self: self._m.mid_nodes)
    mid_node_ends = property(lambda self: self._m.mid_node_ends)
    tet_edge_nodes = property(lambda self: self._m.tet_edge_nodes)
    triangle_edge_nodes = property(lambda self: self._m.triangle_edge_nodes)
    segment_mid_nodes = property(lambda self: self._m.segment_mid_nodes)
    domain_names = property(lambda self: self._m.domain_names, doc="{domain number: name} where the input names them")
    bc_names = property(lambda self: self._m.bc_names, doc="{bc number: name} where the input names them")

    @property
    def triangle_domains(self):
        if self.dim == 2:
            return self._m.triangle_domains_2d
        import numpy
        return numpy.stack([self._m.triangle_domains_in, self._m.triangle_domains_out], axis=1)

    @property
    def nodes(self):
        """Corners then mid nodes, (len(points) + len(mid_nodes), 3); at order 1 points."""
        if self.order == 1:
            return self.points
        import numpy
        return numpy.concatenate([self.points, self.mid_nodes])

    def _second(self, corners, edges, what):
        if self.order != 2:
            raise ValueError(f"{what} needs a second-order mesh: generate(..., order=2)")
        import numpy
        edges = edges if edges.ndim == 2 else edges[:, None]
        return numpy.hstack([corners, edges])

    @property
    def tets10(self):
        """(n, 10) int32: corners, then the nodes of edges 01 12 02 03 13 23 (VTK's order)."""
        return self._second(self.tets, self.tet_edge_nodes, "tets10")

    @property
    def triangles6(self):
        """(n, 6) int32: corners, then the nodes of edges 01 12 02 (VTK's order)."""
        return self._second(self.triangles, self.triangle_edge_nodes, "triangles6")

    @property
    def segments3(self):
        """(n, 3) int32: the two ends, then the middle node."""
        return self._second(self.segments, self.segment_mid_nodes, "segments3")

    def to_dolfinx(self, comm=None, degree=None):
        """The mesh for DOLFINx (0.5): a DolfinxMesh(mesh, cell_tags,
        facet_tags, domains, bcs) with the cells tagged by their domain, the
        boundary facets (3D: the surface triangles, 2D: the segments) by
        their bc, and domains / bcs the {name: number} of the names the input
        gives. degree: of the coordinate element, 1 (straight) or 2 (curved;
        needs order 2); default self.order. comm: MPI.COMM_WORLD by default;
        rank 0 hands the whole mesh to DOLFINx, which distributes it."""
        from .dolfinx_io import to_dolfinx
        return to_dolfinx(self, comm, degree)

    @property
    def report(self):
        """The run's --report object as a dict (empty for a mesh read from a file)."""
        if self._report is None:
            self._report = json.loads(self._m.report_json)
        return self._report

    @property
    def volume(self):
        """Sum of the tet volumes (2D: of the triangle areas)."""
        q = self.quality()
        return q["volume"] if "volume" in q else q["area"]

    def tet_min_dihedral(self):
        """Per tet, its smallest dihedral angle in degrees (a new array)."""
        return self._m.tet_min_dihedral()

    def tet_radius_ratio(self):
        """Per tet, 3 r_in / R_circ (1 for the regular tet)."""
        return self._m.tet_radius_ratio()

    def tet_volumes(self):
        return self._m.tet_volumes()

    def triangle_min_angle(self):
        """Per triangle, its smallest angle in degrees."""
        return self._m.triangle_min_angle()

    def triangle_quality(self):
        """Per triangle, 4 sqrt(3) A / sum of squared sides (1: equilateral)."""
        return self._m.triangle_quality()

    def quality(self):
        """The summary's figures: tets (or, without tets, triangles), min and
        max dihedral (angle), radius ratio (quality) min and mean, the
        percentage below 20 degrees and the ten-bin histogram."""
        return self._m.quality()

    def summary(self):
        """The program's summary text (counts, times, quality, histogram)."""
        return self._m.summary()

    def check(self):
        """The program's own check (mesher --check): (ok, problems text)."""
        return self._m.check()

    def write(self, path, msh_version=_DEFAULTS["msh_version"]):
        """Writes the mesh as the program does, the format by the extension:
        .vol (Netgen) .msh (Gmsh; msh_version '4.1' or '2.2') .vtu (ParaView)
        .mesh (Medit) .stl (surface only)."""
        v = str(msh_version)
        if v not in ("4.1", "4", "2.2", "2"):
            raise OptionError(f"option '--msh-version' takes 4.1 or 2.2, not '{v}'")
        self._m.write(str(path), 22 if v.startswith("2") else 41)

    def to_meshio(self):
        """A meshio.Mesh (needs meshio): tetra, triangle and line cells (at
        order 2 tetra10, triangle6 and line3 on nodes, VTK's order as
        meshio's), each with cell data "ref": tets their domain, triangles
        their bc (2D: domain), lines their edge number (2D: bc)."""
        import meshio
        two = self.order == 2
        pts = self.nodes if self.dim == 3 else self.nodes[:, :2]
        cells, ref = [], []
        if len(self.tets):
            cells.append(("tetra10", self.tets10) if two else ("tetra", self.tets))
            ref.append(self.tet_domains)
        if len(self.triangles):
            cells.append(("triangle6", self.triangles6) if two else ("triangle", self.triangles))
            ref.append(self.triangle_bcs if self.dim == 3 else self.triangle_domains)
        if len(self.segments):
            cells.append(("line3", self.segments3) if two else ("line", self.segments))
            ref.append(self.segment_index)
        return meshio.Mesh(pts, cells, cell_data={"ref": ref})

    def __repr__(self):
        return (f"<mesher.Mesh dim {self.dim}: {len(self.points)} points, {len(self.tets)} tets, "
                f"{len(self.triangles)} triangles, {len(self.segments)} segments>")


from . import csg  # noqa: E402  (needs parse above)
from .dolfinx_io import dolfinx_order  # noqa: E402  (numpy only; dolfinx when called)
