# extrusion along a straight path of length 3 of a rounded rectangle 2 x 1
# (corner radius 0.25: 3-point splines of equal legs between the sides).
# Each side runs into its arcs tangentially (planes touching cylinders
# along lines: no edge to trace), so the whole closed profile is one
# smooth surface (csg/revolution_chain.h: the signed distance to the
# profile, taken in the profile's plane), cut by the two end planes. d =
# (1, 0.4, 0) turns the profile about the path (extrusion_rounded_axes.geo
# keeps its sides along the coordinate axes).
# Clockwise. Volume: area (2 - (4 - pi) / 16) times length 3.
algebraic3d

curve2d rounded = (12;
    -1, -0.25;
    -1, 0.25;
    -1, 0.5;
    -0.75, 0.5;
    0.75, 0.5;
    1, 0.5;
    1, 0.25;
    1, -0.25;
    1, -0.5;
    0.75, -0.5;
    -0.75, -0.5;
    -1, -0.5;
    8;
    2, 1, 2;
    3, 2, 3, 4;
    2, 4, 5;
    3, 5, 6, 7;
    2, 7, 8;
    3, 8, 9, 10;
    2, 10, 11;
    3, 11, 12, 1);

curve3d path = (2;
    0, 0, 0;
    0, 0, 3;
    1;
    2, 1, 2);

solid bar = extrusion (path; rounded; 1, 0.4, 0);

tlo bar;
