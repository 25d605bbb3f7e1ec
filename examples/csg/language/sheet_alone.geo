# A surface tlo alone (no volume tlo): just a surface mesh, the part of the
# sphere of radius 1 inside the box z >= 0.2 (a cap, area 2 pi (1 - 0.2)),
# with the circle z = 0.2 as its free boundary. The volume stage has
# nothing to fill.
algebraic3d
solid region = orthobrick (-2, -2, 0.2; 2, 2, 2);
solid ball = sphere (0, 0, 0; 1);
tlo region ball -bc=8 -bcname=cap;
