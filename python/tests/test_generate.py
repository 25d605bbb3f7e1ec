"""generate(): the command line's options, the mesh's arrays against the
program's files, quality arrays, writing and meshio."""
import inspect
import json
import re
import threading
import time

import numpy as np
import pytest

import mesher
from mesher import csg

from conftest import EXAMPLES, run_cli

P1 = EXAMPLES / "csg" / "p1_cylsphere.geo"
LSHAPE = EXAMPLES / "in2d" / "lshape_two_materials.in2d"


@pytest.fixture(scope="module")
def p1_mesh():
    return mesher.load(P1).generate(maxh=25, quiet=True)


def test_every_command_line_option_is_a_keyword_with_its_default():
    _, help_text, _ = run_cli("--help")
    long_opts = set(re.findall(r"--([a-z][a-z0-9-]*)", help_text.split("\nreport")[0]))
    params = inspect.signature(mesher.generate).parameters
    # The program's options that are not meshing options: Mesh methods and module functions.
    elsewhere = {"output": "output", "check": "Mesh.check / mesher.read", "help": "__doc__",
                 "version": "__version__", "estimate_scale": "the run-limit tests' hook (tests/hostile)"}
    for opt in sorted(long_opts):
        name = opt.replace("-", "_")
        assert name in params or name in elsewhere, f"--{opt} has no generate() keyword"
    assert "output" in params and "progress" in params
    defaults = mesher._mesher._defaults()
    assert defaults["maxh"] == 0 and params["maxh"].default is None  # "[from the geometry]"
    for name, value in defaults.items():
        if name != "maxh":
            assert params[name].default == value, name
    # The defaults the help text prints, where it prints a number.
    for opt, shown in re.findall(r"--([a-z-]+) [A-Z.]+ .*?\[([0-9.]+)\]", help_text):
        name = opt.replace("-", "_")
        if name in defaults:
            assert float(defaults[name]) == float(shown), opt


@pytest.mark.parametrize("options,cli_args", [
    (dict(grading=2), ["--grading", "2"]),
    (dict(maxh=-1), ["-h", "-1"]),
    (dict(curvature_scope="everywhere"), ["--curvature-scope", "everywhere"]),
    (dict(stage="tets"), ["--stage", "tets"]),
    (dict(threads=0), ["--threads", "0"]),
    (dict(msh_version="3"), ["--msh-version", "3"]),
    (dict(optimize_steps=1.5), ["--optimize-steps", "1.5"]),
])
def test_bad_option_is_the_programs_message(tmp_path, options, cli_args):
    rc, _, err = run_cli(P1, *cli_args, "-o", tmp_path / "x.vol", check=False)
    assert rc == 2
    with pytest.raises(mesher.OptionError) as e:
        mesher.load(P1).generate(quiet=True, **options)
    # The program says "mesher: error: " before the same message (its -h
    # spelling aside).
    assert err.strip() == "mesher: error: " + str(e.value).replace("--maxh", "-h")
    assert isinstance(e.value, ValueError)


def test_other_bad_options(tmp_path):
    g = mesher.load(P1)
    with pytest.raises(TypeError):
        g.generate(max_h=3)
    with pytest.raises(mesher.OptionError, match="unknown format"):
        g.generate(maxh=25, output=tmp_path / "x.xyz", quiet=True)
    with pytest.raises(mesher.OptionError, match="only .vtu"):
        g.generate(maxh=25, stage="edges", output=tmp_path / "x.vol", quiet=True)
    with pytest.raises(OSError):
        g.generate(maxh=25, output="/nonexistent/dir/x.vol", quiet=True)


def test_arrays_match_the_programs_file(tmp_path, p1_mesh):
    ref = tmp_path / "cli.vol"
    run_cli(P1, "-h", 25, "-o", ref, "-q")
    cli = mesher.read(ref)
    m = p1_mesh
    assert m.points.shape == cli.points.shape and m.points.shape[1] == 3
    assert m.tets.shape == cli.tets.shape and m.tets.shape[1] == 4
    assert len(m.tets) == 2785  # the README's figure for p1 at h 25
    assert m.triangles.shape == cli.triangles.shape
    assert m.volume == pytest.approx(cli.volume, rel=1e-12)
    # The volume from the arrays themselves: every tet positive.
    p = m.points[m.tets]
    v = np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6
    assert (v > 0).all()
    assert v.sum() == pytest.approx(cli.volume, rel=1e-9)
    assert np.array_equal(m.tets, cli.tets) and np.allclose(m.points, cli.points, rtol=0, atol=1e-12)


def test_arrays_match_the_programs_file_read_by_meshio(tmp_path, p1_mesh):
    meshio = pytest.importorskip("meshio")
    ref = tmp_path / "cli.msh"
    run_cli(P1, "-h", 25, "-o", ref, "-q")
    mm = meshio.read(ref)
    tets = mm.cells_dict["tetra"]
    assert len(mm.points) == len(p1_mesh.points) and len(tets) == len(p1_mesh.tets)
    p = mm.points[tets]
    v = np.einsum("ij,ij->i", p[:, 1] - p[:, 0], np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 0])) / 6
    assert abs(v).sum() == pytest.approx(p1_mesh.volume, rel=1e-9)


def test_arrays_are_views_of_the_mesh(p1_mesh):
    m = mesher.load(P1).generate(maxh=25, quiet=True)
    tets = m.tets
    assert tets.dtype == np.int32 and not tets.flags.writeable and not tets.flags.owndata
    assert tets.ctypes.data == m.tets.ctypes.data  # the same storage, not a copy
    assert tets.strides == (20, 4)  # the Tet records (4 vertices + the domain)
    assert m.tet_domains.ctypes.data == tets.ctypes.data + 16
    with pytest.raises(ValueError):
        tets[0, 0] = 1
    pts = m.points
    before = pts.copy()
    del m
    import gc
    gc.collect()
    assert np.array_equal(pts, before) and np.array_equal(tets[:1], p1_mesh.tets[:1])


def test_numbers_per_element(p1_mesh):
    m = p1_mesh
    assert m.tets.min() >= 0 and m.tets.max() < len(m.points)
    assert set(m.tet_domains.tolist()) == {1}
    assert m.triangle_faces.min() >= 0 and m.triangle_faces.max() < len(m.faces)
    assert np.array_equal(m.triangle_bcs, m.faces[m.triangle_faces, 1])
    assert np.array_equal(m.triangle_surfaces, m.faces[m.triangle_faces, 0])
    assert np.array_equal(m.triangle_domains[:, 0], m.faces[m.triangle_faces, 2])
    # the summary's triangles per surface: 352, 352, 52, 52 (README)
    assert sorted(np.bincount(m.triangle_surfaces).tolist()) == [52, 52, 352, 352]
    assert len(m.segments) == m.report["segments"] == 88
    assert m.segment_left.max() < len(m.faces)
    assert m.bc_names == {} and m.domain_names == {}  # p1_cylsphere.geo names none


def test_quality_arrays(p1_mesh):
    m = p1_mesh
    q = m.quality()
    d = m.tet_min_dihedral()
    r = m.tet_radius_ratio()
    assert d.shape == r.shape == (len(m.tets),)
    assert d.min() == pytest.approx(q["min_dihedral"], abs=1e-9)
    assert r.min() == pytest.approx(q["radius_ratio_min"], abs=1e-12)
    assert r.mean() == pytest.approx(q["radius_ratio_mean"], rel=1e-12)
    assert q["min_dihedral"] == pytest.approx(m.report["volume"]["min_dihedral"], abs=1e-6)
    assert m.tet_volumes().sum() == pytest.approx(q["volume"], rel=1e-12)
    assert 0 < d.min() < 70.6 and 0 < r.min() <= r.max() <= 1 + 1e-12
    assert sum(q["min_dihedral_histogram"]["count"]) == len(m.tets)
    tri = m.triangle_min_angle()
    assert tri.shape == (len(m.triangles),) and 0 < tri.min() <= 60
    assert "volume mesh, 696 points, 2785 tets" in m.summary()


@pytest.mark.parametrize("ext", ["vol", "msh", "vtu", "mesh", "stl"])
def test_write_is_the_programs_file(tmp_path, p1_mesh, ext):
    ref = tmp_path / f"cli.{ext}"
    run_cli(P1, "-h", 25, "-o", ref, "-q")
    out = tmp_path / f"py.{ext}"
    p1_mesh.write(out)
    assert out.read_bytes() == ref.read_bytes()


def test_msh_22_and_output_option(tmp_path):
    ref = tmp_path / "cli.msh"
    run_cli(P1, "-h", 25, "--msh-version", "2.2", "-o", ref, "-q")
    outs = [tmp_path / "a.msh", tmp_path / "a.vol"]
    m = mesher.generate(P1, maxh=25, msh_version="2.2", output=outs, quiet=True)
    assert outs[0].read_bytes() == ref.read_bytes()
    assert mesher.read(outs[1]).tets.shape == m.tets.shape
    m.write(tmp_path / "b.msh", msh_version="2.2")
    assert (tmp_path / "b.msh").read_bytes() == ref.read_bytes()


def test_plane_mesh(tmp_path):
    ref = tmp_path / "cli.vol"
    run_cli(LSHAPE, "-o", ref, "-q")
    m = mesher.load(LSHAPE).generate(quiet=True)
    assert m.dim == 2 and len(m.tets) == 0
    assert len(m.triangles) == 544 and len(m.points) == 306 and len(m.segments) == 76  # README
    assert set(m.triangle_domains.tolist()) == {1, 2}
    assert m.volume == pytest.approx(3.0, rel=1e-12)
    m.write(tmp_path / "py.vol")
    assert (tmp_path / "py.vol").read_bytes() == ref.read_bytes()


def test_names_of_the_input(tmp_path):
    # -bcname and -material (.geo), the materials section (.in2d): the same
    # names as in the program's files.
    m = mesher.load(EXAMPLES / "csg" / "named_block.geo").generate(maxh=4, quiet=True)
    assert m.bc_names == {1: "inlet", 2: "outlet", 3: "wall", 4: "ball_surface"}
    assert m.domain_names == {1: "water", 2: "steel"}
    ref = tmp_path / "cli.vol"
    run_cli(EXAMPLES / "csg" / "named_block.geo", "-h", 4, "-o", ref, "-q")
    m.write(tmp_path / "py.vol")
    assert (tmp_path / "py.vol").read_bytes() == ref.read_bytes()
    assert mesher.load(LSHAPE).generate(quiet=True).domain_names == {1: "steel", 2: "copper"}


@pytest.mark.parametrize("geometry,h", [(P1, 25), (LSHAPE, None)])
def test_order_2_output_is_the_programs(tmp_path, geometry, h):
    ref = tmp_path / "cli.msh"
    run_cli(geometry, *(["-h", h] if h else []), "--order", 2, "-o", ref, "-q")
    out = tmp_path / "py.msh"
    m = mesher.generate(geometry, maxh=h, order=2, output=out, quiet=True)
    assert out.read_bytes() == ref.read_bytes()
    assert m.report["second_order"]["mid_nodes"] > 0
    with pytest.raises(mesher.OptionError, match="order"):
        mesher.generate(geometry, maxh=h, order=3, quiet=True)


def test_report_option_and_report_dict(tmp_path):
    path = tmp_path / "r.json"
    m = mesher.load(P1).generate(maxh=25, report=path, quiet=True)
    rep = json.loads(path.read_text())
    assert rep["ok"] is True and rep["tets"] == len(m.tets) == m.report["tets"]
    assert m.report["input"] == str(P1)


def test_surface_and_edge_stages(tmp_path):
    s = mesher.load(P1).generate(maxh=25, stage="surface", quiet=True)
    assert len(s.tets) == 0 and len(s.triangles) == 808
    vtu = tmp_path / "edges.vtu"
    assert mesher.load(P1).generate(maxh=25, stage="edges", output=vtu, quiet=True) is None
    ref = tmp_path / "cli.vtu"
    run_cli(P1, "-h", 25, "--stage", "edges", "-o", ref, "-q")
    assert vtu.read_bytes() == ref.read_bytes()


def test_meshing_failure_is_meshing_error():
    with pytest.raises(mesher.MeshingError, match="step limit"):
        mesher.load(P1).generate(maxh=25, max_front_steps=10, quiet=True)


def test_progress_callback_sees_every_stage():
    events = []
    m = mesher.load(P1).generate(maxh=25, quiet=True, progress=events.append)
    finished = [e.stage for e in events if e.finished]
    assert finished == ["size field", "surface", "surface check", "volume front", "volume improve",
                        "volume check", "write"]
    front = [e for e in events if e.stage == "volume front"]
    counts = [e.count for e in front]
    assert counts == sorted(counts) and front[-1].finished
    # the front's count: its tets before the improvement, whose splits and
    # 2-3 swaps add some and whose 3-2 swaps and edge removals take some away
    assert 0.95 * len(m.tets) < front[-1].count < 1.05 * len(m.tets)
    assert all(isinstance(e, mesher.ProgressEvent) and e.seconds >= 0 for e in events)


def test_threads_give_the_same_mesh():
    g = mesher.load(EXAMPLES / "csg" / "ball_in_block.geo")
    a = g.generate(maxh=3, quiet=True)
    b = g.generate(maxh=3, threads=2, quiet=True)
    assert np.array_equal(a.tets, b.tets) and np.array_equal(a.points, b.points)


def test_gil_is_released_while_meshing():
    g = csg.CSGeometry().add(csg.sphere((0, 0, 0), 1)).geometry()
    done = threading.Event()
    result = {}

    def work():
        result["mesh"] = g.generate(maxh=0.12, quiet=True)
        done.set()

    t = threading.Thread(target=work)
    start = time.perf_counter()
    t.start()
    ticks = 0
    while not done.is_set():
        ticks += 1          # Python code running while the other thread meshes
        time.sleep(0.001)
    t.join()
    assert len(result["mesh"].tets) > 1000
    # Held, the GIL would stop this loop for the whole run (a few ticks).
    assert ticks > 50, f"{ticks} ticks in {time.perf_counter() - start:.2f} s"


def test_to_meshio(tmp_path, p1_mesh):
    meshio = pytest.importorskip("meshio")
    mm = p1_mesh.to_meshio()
    assert isinstance(mm, meshio.Mesh)
    blocks = {c.type: len(c.data) for c in mm.cells}
    assert blocks == {"tetra": 2785, "triangle": 808, "line": 88}
    out = tmp_path / "m.vtk"  # a format our writers do not have
    meshio.write(out, mm)
    back = meshio.read(out)
    assert len(back.points) == len(p1_mesh.points) == 696
    # our own .msh, read back by meshio, has the same tets
    p1_mesh.write(tmp_path / "p.msh")
    assert len(meshio.read(tmp_path / "p.msh").cells_dict["tetra"]) == 2785


def test_closesurfaces_layer_comes_as_tets(tmp_path):
    # identify closesurfaces: the program writes prisms; the returned Mesh's
    # arrays are tets, so the layer comes split (3 tets a prism), volume kept.
    geo = EXAMPLES / "csg" / "language" / "closesurfaces.geo"
    m = mesher.load(geo).generate(maxh=0.5, quiet=True)
    rc, _, err = run_cli(geo, "-h", "0.5", "-q", "-o", tmp_path / "x.vol", "--report", tmp_path / "r.json")
    prisms = json.loads((tmp_path / "r.json").read_text())["prisms"]
    assert prisms > 0
    assert len(m.tets) == 3 * prisms
    assert abs(m.tet_volumes().sum() - 0.05) < 1e-12


def test_fineness_preset_and_explicit_keywords(tmp_path):
    box = mesher.parse("algebraic3d\nsolid b = orthobrick (0, 0, 0; 10, 10, 10);\ntlo b;\n")
    size = box.generate(maxh=20, stage="surface", fineness="fine", quiet=True).report["size"]
    assert (size["curvature_safety"], size["segments_per_edge"], size["grading"]) == (3, 2, 0.2)
    assert size["fineness"] == "fine"
    # A keyword given explicitly wins, even at the program's default value.
    size = box.generate(maxh=20, stage="surface", fineness="fine", grading=0.3, quiet=True).report["size"]
    assert (size["curvature_safety"], size["grading"]) == (3, 0.3)
    # Without a preset the keywords' defaults are the program's.
    assert box.generate(maxh=20, stage="surface", quiet=True).report["size"]["segments_per_edge"] == 0
    m = box.generate(maxh=20, stage="surface", segments_per_edge=4, quiet=True)
    assert m.report["edge_segments"] == 48
    with pytest.raises(mesher.OptionError, match="--fineness"):
        box.generate(fineness="medium", quiet=True)


def test_meshsize_file_keyword(tmp_path):
    box = mesher.parse("algebraic3d\nsolid b = orthobrick (0, 0, 0; 10, 10, 10);\ntlo b;\n")
    f = tmp_path / "top.msz"
    f.write_text("1\n5 5 10 0.4\n0\n")  # the centre of the top face

    def near(m):
        return (np.linalg.norm(m.points[m.tets].mean(axis=1) - [5, 5, 9.5], axis=1) < 1).sum()

    coarse = box.generate(maxh=2, quiet=True)
    fine = box.generate(maxh=2, meshsize_file=f, quiet=True)
    assert fine.report["size"]["meshsize_points"] == 1
    assert near(fine) > 20 * max(1, near(coarse))
    bad = tmp_path / "bad.msz"
    bad.write_text("1\n5 5 five 0.5\n")
    # An input error with its place, as a .geo file's.
    with pytest.raises(mesher.GeometryError, match=r"bad.msz:2:5: error: expected z") as e:
        box.generate(maxh=2, meshsize_file=bad, quiet=True)
    assert (e.value.line, e.value.col) == (2, 5)
