# extrusion along a closed stadium: two lines of length 3 and two half
# circles of radius 2 (each two exact quarter-circle splines) in the plane
# z = 0, counterclockwise about d = (0, 0, 1). The profile's y axis is z,
# its x axis points away from the enclosed region all along the path (X =
# t x d). One surface per profile segment along the whole path: the bottom
# and top lines are the planes z = 0 and z = 1, the two slanted sides
# surfaces of one piece each (planes along the lines, cones along the half
# circles, tangent at the joints).
# The profile: a trapezoid, bottom x in [-0.25, 0.75], top x in [0, 0.5],
# clockwise; area A = 3/4, centroid x = 1/4. Pappus: volume A L + 2 pi A x
# = (3/4)(6 + 4 pi) + (3/8) pi = 4.5 + 3.375 pi = 15.10287.
algebraic3d

curve2d trapezoid = (4;
    -0.25, 0;
    0, 1;
    0.5, 1;
    0.75, 0;
    4;
    2, 1, 2;
    2, 2, 3;
    2, 3, 4;
    2, 4, 1);

curve3d stadium = (10;
    -1.5, -2, 0;
    1.5, -2, 0;
    3.5, -2, 0;
    3.5, 0, 0;
    3.5, 2, 0;
    1.5, 2, 0;
    -1.5, 2, 0;
    -3.5, 2, 0;
    -3.5, 0, 0;
    -3.5, -2, 0;
    6;
    2, 1, 2;
    3, 2, 3, 4;
    3, 4, 5, 6;
    2, 6, 7;
    3, 7, 8, 9;
    3, 9, 10, 1);

solid track = extrusion (stadium; trapezoid; 0, 0, 1);

tlo track;
