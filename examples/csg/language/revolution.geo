# revolution (p1; p2; curve): a ring turned about the z axis from a closed
# curve2d of lines and a spline: x is the length along the axis from p1,
# y the distance from it. Its segments: a cone (1-5), a rational
# quadratic spline with unequal legs (5-4-3), a plane (3-2, across the
# axis) and a cylinder (2-1, along it); the four corners are circle edges. Clockwise
# in (x, y), as Netgen 6.2 needs (it meshes nothing for the other
# orientation; we take the region either way).
# Volume 2 pi times the moment of the region about the axis (Pappus).
algebraic3d

curve2d profile = (5;
    0, 1;
    2, 1;
    2, 1.6;
    1.8, 2.6;
    0.6, 2.4;
    4;
    2, 1, 5;
    3, 5, 4, 3;
    2, 3, 2;
    2, 2, 1);

solid ring = revolution (0, 0, 0; 0, 0, 1; profile);

tlo ring;
