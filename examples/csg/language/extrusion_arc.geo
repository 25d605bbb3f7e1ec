# extrusion along an open path of three quarter circles of radius 3 (270
# degrees about the z axis, from (3, 0, 0) to (0, -3, 0)): the ring of
# extrusion_ring.geo cut to the path's sector by the half planes at its
# two ends (Netgen 6.2 leaves an open path's ends open; we close them).
# Volume 3/4 of the ring's: 1.5 pi (3 A + Mx), A = 3/4 + pi/8, Mx = 1/12.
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

curve3d path = (7;
    3, 0, 0;
    3, 3, 0;
    0, 3, 0;
    -3, 3, 0;
    -3, 0, 0;
    -3, -3, 0;
    0, -3, 0;
    3;
    3, 1, 2, 3;
    3, 3, 4, 5;
    3, 5, 6, 7);

solid arc = extrusion (path; dshape; 0, 0, 1);

tlo arc;
