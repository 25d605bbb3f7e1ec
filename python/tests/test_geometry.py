"""Geometry from files, text and the CSG builder; errors as the program prints them."""
import pytest

import mesher
from mesher import csg

from conftest import EXAMPLES, run_cli


def test_load_csg_and_plane_files():
    g = mesher.load(EXAMPLES / "csg" / "ball_in_block.geo")
    assert g.kind == "csg" and g.num_tlos == 2
    p = mesher.load(EXAMPLES / "in2d" / "lshape_two_materials.in2d")
    assert p.kind == "plane"


def test_parse_detects_kind_by_content_then_name():
    text = (EXAMPLES / "csg" / "cube.geo").read_text()
    assert mesher.parse(text).kind == "csg"
    assert mesher.parse(text, name="x.txt").kind == "csg"
    two_d = (EXAMPLES / "in2d" / "lshape_two_materials.in2d").read_text()
    assert mesher.parse(two_d).kind == "plane"
    with pytest.raises(mesher.GeometryError, match="not a CSG"):
        mesher.parse("hello", name="x.txt")


@pytest.mark.parametrize("text", [
    "algebraic3d\nsolid a = sphere (0, 0, 0; 1) and ;\ntlo a;\n",            # syntax error
    "algebraic3d\nsolid a = sphere (0, 0, 0; 1);\ntlo b;\n",                 # undefined name
    "algebraic3d\nsolid a = sphere (0, 0, 0; 1) -maxh=0;\ntlo a;\n",         # bad flag value
    "algebraic3d\nsolid a = plane (0, 0, 0; 0, 0, 1);\ntlo a;\n",            # unbounded
    "algebraic3d\nsolid a = sphere (0, 0, 0; 1) and not sphere (0, 0, 0; 1);\ntlo a;\n",  # empty tlo
])
def test_csg_errors_carry_the_programs_message_and_place(tmp_path, text):
    path = tmp_path / "bad.geo"
    path.write_text(text)
    rc, _, err = run_cli(path, "-h", "0.5", "-o", tmp_path / "x.vol", check=False)
    assert rc == 2
    printed = err.strip().splitlines()[-1]
    with pytest.raises(mesher.GeometryError) as e:
        mesher.load(path).generate(maxh=0.5, quiet=True)
    assert str(e.value) == printed
    assert e.value.file == str(path)
    file_line_col = f"{e.value.file}:{e.value.line}:{e.value.col}: error: {e.value.message}"
    assert file_line_col == printed
    # The same text parsed from memory names the name given.
    with pytest.raises(mesher.GeometryError) as e2:
        mesher.parse(text, name="mem.geo").generate(maxh=0.5, quiet=True)
    assert str(e2.value) == printed.replace(str(path), "mem.geo")
    assert isinstance(e2.value, ValueError)


def test_in2d_error_has_file_line_col(tmp_path):
    path = tmp_path / "bad.in2d"
    path.write_text("splinecurves2dv2\n5\npoints\n1 0 0\n2 1 0 x\n")
    rc, _, err = run_cli(path, "-o", tmp_path / "x.vol", check=False)
    assert rc == 2
    with pytest.raises(mesher.GeometryError) as e:
        mesher.load(path)
    assert str(e.value) == err.strip().splitlines()[-1]
    assert e.value.line is not None and e.value.line >= 1


def test_missing_file():
    with pytest.raises((mesher.GeometryError, OSError)):
        mesher.load("/nonexistent/file.geo")


# -- the builder against the same geometry in a file

def p1():
    cyl = csg.cylinder((100, 0, 0), (0, 0, 0), 50)
    ball = csg.sphere((0, 0, 0), 70.71)
    body = (cyl | ball) & csg.plane((100, 0, 0), (1, 0, 0)) & csg.plane((-100, 0, 0), (-1, 0, 0))
    return csg.CSGeometry().add(body)


def p3():
    cube = (csg.plane((0, 0, 0), (0, 0, -1)) & csg.plane((0, 0, 0), (0, -1, 0))
            & csg.plane((0, 0, 0), (-1, 0, 0)) & csg.plane((100, 100, 100), (0, 0, 1))
            & csg.plane((100, 100, 100), (0, 1, 0)) & csg.plane((100, 100, 100), (1, 0, 0)))
    return csg.CSGeometry().add(cube & csg.sphere((50, 50, 50), 75) & ~csg.sphere((50, 50, 50), 60))


def ball_in_block():
    block = csg.orthobrick((-10, -10, -10), (10, 10, 10))
    ball = csg.sphere((0, 0, 0), 5).maxh(1)
    return csg.CSGeometry().add(block - ball, transparent=True).add(ball, col=(0, 0, 1))


def cube():
    return csg.CSGeometry().add(csg.orthobrick((0, 0, 0), (10, 10, 10)).maxh(2))


def cone():
    c = (csg.cone((0, 0, 0), 10, (0, 0, 12), 4) & csg.plane((0, 0, 0), (0, 0, -1))
         & csg.plane((0, 0, 12), (0, 0, 1)))
    return csg.CSGeometry().add(c, col=(1, 0, 0))


def elliptic_cylinder():
    ec = (csg.ellipticcylinder((0, 0, 0), (6, 0, 0), (0, 3, 0)) & csg.plane((0, 0, -4), (0, 0, -1))
          & csg.plane((0, 0, 4), (0, 0, 1)))
    return csg.CSGeometry().add(ec)


def torus_cut():
    return csg.CSGeometry().add(csg.torus((0, 0, 0), (0, 0, 1), 10, 3) & csg.plane((0, 0, 0), (0, -1, 0)))


@pytest.mark.parametrize("build,example,h", [
    (cube, "cube", 2), (p1, "p1_cylsphere", 25), (p3, "p3_cubespheres", 8),
    (ball_in_block, "ball_in_block", 3), (cone, "cone", 3), (elliptic_cylinder, "elliptic_cylinder", 2),
    (torus_cut, "torus_cut", 3),
])
def test_builder_makes_the_files_mesh(tmp_path, build, example, h):
    """The builder's tree meshes to the same bytes as the example file through the program."""
    ref = tmp_path / "cli.vol"
    run_cli(EXAMPLES / "csg" / f"{example}.geo", "-h", h, "-o", ref, "-q")
    mesh = build().generate(maxh=h, quiet=True)
    out = tmp_path / "py.vol"
    mesh.write(out)
    assert out.read_bytes() == ref.read_bytes()
    assert len(mesh.tets) > 0


def test_builder_text_shares_subtrees_and_keeps_flags():
    a = csg.sphere((0, 0, 0), 1)
    shared = a | csg.sphere((1, 0, 0), 1)
    geo = csg.CSGeometry().add((shared - csg.sphere((0.5, 0, 0), 0.2)).bc(4), name="outer", maxh=0.3)
    geo.add(shared & csg.orthobrick((-5, -5, -5), (5, 5, 0.1)))
    text = geo.to_geo()
    assert text.count("sphere (0.0, 0.0, 0.0; 1.0) or sphere (1.0, 0.0, 0.0; 1.0)") == 1  # declared once
    assert "-bc=4;" in text and "tlo outer -maxh=0.3;" in text
    assert text.startswith("algebraic3d\n")


def test_several_tlos_and_bc_numbers():
    block = csg.orthobrick((0, 0, 0), (4, 4, 4)).bc(3)
    ball = csg.sphere((2, 2, 2), 1).bc(7)
    mesh = csg.CSGeometry().add(block - ball).add(ball).generate(maxh=1, quiet=True)
    assert set(mesh.tet_domains.tolist()) == {1, 2}
    assert set(mesh.triangle_bcs.tolist()) == {3, 7}
    # the ball's surface lies between domain 1 (outside it) and 2
    ball_tris = mesh.triangle_bcs == 7
    assert set(map(tuple, mesh.triangle_domains[ball_tris].tolist())) <= {(1, 2), (2, 1)}


def test_builder_names_reach_the_mesh():
    # -bcname on a solid (its surfaces), -material on a top-level object.
    ball = csg.sphere((0, 0, 0), 1).bc(3).flags(bcname="wall")
    mesh = csg.CSGeometry().add(ball, material="steel").generate(maxh=0.5, quiet=True)
    assert mesh.bc_names == {3: "wall"} and mesh.domain_names == {1: "steel"}
    assert set(mesh.triangle_bcs.tolist()) == {3}


def test_builder_errors_are_located_in_its_text():
    empty = csg.sphere((0, 0, 0), 1) & csg.sphere((5, 0, 0), 1)
    geo = csg.CSGeometry().add(empty, name="gone")
    with pytest.raises(mesher.GeometryError) as e:
        geo.generate(maxh=0.5, quiet=True)
    lines = geo.to_geo().splitlines()
    assert e.value.file == "<csg>" and "tlo 'gone' is empty" in e.value.message
    assert lines[e.value.line - 1][e.value.col - 1:].startswith("gone")
    # Flags reach the language's parser, which names the ones it does not
    # know and the bad values of those it does.
    with pytest.raises(mesher.GeometryError, match=r"^<csg>:2:\d+: error: unknown flag '-frobnicate'"):
        csg.CSGeometry().add(csg.sphere((0, 0, 0), 1).flags(frobnicate=5)).geometry()
    with pytest.raises(mesher.GeometryError, match=r"^<csg>:2:\d+: error: flag '-bcname' needs a name"):
        csg.CSGeometry().add(csg.sphere((0, 0, 0), 1).flags(bcname=5)).geometry()
    with pytest.raises(ValueError, match="3 coordinates"):
        csg.sphere((0, 0), 1)
    with pytest.raises(ValueError, match="finite"):
        csg.sphere((0, 0, float("nan")), 1)
    with pytest.raises(ValueError, match="not a solid name"):
        csg.sphere((0, 0, 0), 1).named("and")
    with pytest.raises(TypeError):
        csg.sphere((0, 0, 0), 1) & 3
    with pytest.raises(ValueError, match="no top-level object"):
        csg.CSGeometry().to_geo()


def test_every_primitive_parses():
    prims = [csg.sphere((0, 0, 0), 1), csg.orthobrick((0, 0, 0), (1, 1, 1)),
             csg.cylinder((0, 0, 0), (0, 0, 1), 1) & csg.orthobrick((-2, -2, 0), (2, 2, 1)),
             csg.cone((0, 0, 0), 2, (0, 0, 3), 1) & csg.plane((0, 0, 0), (0, 0, -1)) & csg.plane((0, 0, 3), (0, 0, 1)),
             csg.torus((0, 0, 0), (0, 0, 1), 3, 1), csg.ellipsoid((0, 0, 0), (2, 0, 0), (0, 1, 0), (0, 0, 1)),
             csg.ellipticcylinder((0, 0, 0), (2, 0, 0), (0, 1, 0)) & csg.orthobrick((-3, -3, 0), (3, 3, 1))]
    geo = csg.CSGeometry()
    for i, p in enumerate(prims):
        geo.add(p, name=f"p{i}")
    g = geo.geometry()
    assert g.num_tlos == len(prims)
