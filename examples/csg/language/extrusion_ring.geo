# extrusion along a closed path of four quarter circles (exact circular
# splines) of radius 3 about the z axis, d = (0, 0, 1) normal to the
# circle's plane: the profile's y axis is z, its x axis points away from
# the centre (the path runs counterclockwise about d; measured on Netgen
# 6.2). Such a sweep is the profile turned about the circle's axis: its
# surfaces are the cylinder of radius 2.5 (the profile's line x = -0.5),
# the planes z = 1 and z = 0 (its lines y = 1 and y = 0) and part of the
# torus of radii 3 and sqrt(1/2) (its spline). The profile: the square
# [-0.5, 0.5] x [0, 1] and a circular segment of 90 degrees on its side
# x = 0.5 (radius sqrt(1/2) about (0, 0.5)), clockwise.
# Volume 2 pi (3 A + Mx) with A = 3/4 + pi/8, Mx = 1/12 (Pappus).
algebraic3d

curve2d dshape = (5;
    -0.5, 0;
    -0.5, 1;
    0.5, 1;
    1, 0.5;
    0.5, 0;
    4;
    2, 1, 2;
    2, 2, 3;
    3, 3, 4, 5;
    2, 5, 1);

curve3d circle = (8;
    3, 0, 0;
    3, 3, 0;
    0, 3, 0;
    -3, 3, 0;
    -3, 0, 0;
    -3, -3, 0;
    0, -3, 0;
    3, -3, 0;
    4;
    3, 1, 2, 3;
    3, 3, 4, 5;
    3, 5, 6, 7;
    3, 7, 8, 1);

solid ring = extrusion (circle; dshape; 0, 0, 1);

tlo ring;
