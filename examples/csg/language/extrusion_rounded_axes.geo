# extrusion_rounded.geo with d = (1, 0, 0): the rounded rectangle's sides
# along the coordinate axes (the profile's x is the solid's y: 1 wide in
# x, 2 in y). Each end edge then has no isolated extremal point in any
# axis (each side is extremal along its whole length, and where it runs
# into an arc the root is not regular) and no crosspoint; its points come
# from the extremal search in a direction no side is normal to
# (csg/special_points.h, extremal_direction). Clockwise. Volume: area
# (2 - (4 - pi) / 16) times length 3.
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

solid bar = extrusion (path; rounded; 1, 0, 0);

tlo bar;
