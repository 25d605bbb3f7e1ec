# extrusion along the stadium of extrusion_stadium.geo (two lines of
# length 3, two half circles of radius 2 in the plane z = 0) with d =
# (0, 0.3, 1), not normal to the path's plane: Netgen's frame (the
# profile's y axis d made normal to the tangent t) turns the profile about
# t along the half circles, where d.t is not 0, so the sweep twists
# (csg/sweep3d.h) though the path is plane. The trapezoid of
# extrusion_stadium.geo (area A = 3/4, first moment Mu = 3/16 along the
# profile's x): the volume is the integral of the tube map's Jacobian,
# A L - Mu int kX - Mv int kY with L = 6 + 4 pi; on the half circles
# kX = -kappa d_z / sqrt(1 - (d.t)^2) and int kY = 0 (the stadium's
# symmetry), so int kX = -4 d_z K(d_y) (d unit, K the complete elliptic
# integral of the first kind of modulus d_y) = -6.148552: 15.077631.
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

solid track = extrusion (stadium; trapezoid; 0, 0.3, 1);

tlo track;
