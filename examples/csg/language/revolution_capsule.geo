# revolution of a capsule's half outline, about the z axis: a quarter
# circle (a 3-point spline of equal legs) from the axis at (0, 0), centre
# (1, 0), to (1, 1), the line to (3, 1), a quarter circle to the axis at
# (4, 0). The line runs into both arcs tangentially: a cylinder of radius
# 1 meeting two unit spheres along circles, where they touch (equal
# normals: no edge to trace). The three segments are one smooth surface
# (csg/revolution_chain.h: the signed distance to the curve, turned),
# closed, with no edges. Clockwise. Volume 2 pi + 4 pi / 3 = 10 pi / 3.
algebraic3d

curve2d half = (6;
    0, 0;
    0, 1;
    1, 1;
    3, 1;
    4, 1;
    4, 0;
    3;
    3, 1, 2, 3;
    2, 3, 4;
    3, 4, 5, 6);

solid capsule = revolution (0, 0, 0; 0, 0, 1; half);

tlo capsule;
