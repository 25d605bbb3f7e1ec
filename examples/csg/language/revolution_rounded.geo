# revolution of a rounded rectangle, about the z axis: the ring 1 <= r <= 3,
# 0 <= z <= 4 with its four corners rounded by quarter circles of radius
# 0.5 (3-point splines of equal legs, control points at the corners). Each
# side runs into its arcs tangentially: two planes and two cylinders
# meeting four tori along circles, where they touch (equal normals: no
# edge to trace). The whole closed curve is one smooth surface (csg/
# revolution_chain.h: the signed distance to the curve, turned), with no
# edges. Clockwise. Volume by Pappus: 2 pi times the region's moment
# about the axis.
algebraic3d

curve2d rounded = (12;
    0, 1.5;
    0, 2.5;
    0, 3;
    0.5, 3;
    3.5, 3;
    4, 3;
    4, 2.5;
    4, 1.5;
    4, 1;
    3.5, 1;
    0.5, 1;
    0, 1;
    8;
    2, 1, 2;
    3, 2, 3, 4;
    2, 4, 5;
    3, 5, 6, 7;
    2, 7, 8;
    3, 8, 9, 10;
    2, 10, 11;
    3, 11, 12, 1);

solid ring = revolution (0, 0, 0; 0, 0, 1; rounded);

tlo ring;
