# extrusion along a closed ellipse of semi-axes 3 and 2 in the plane
# z = 0, counterclockwise about d = (0, 0, 1): four of Netgen's 3-point
# splines with unequal legs (2 and 3; weight 1 / sqrt 2, each an exact
# quarter of the ellipse). A conic arc is no circle, so its surfaces are
# sweeps in the coordinates of the nearest path point (csg/sweep.h, found
# by Newton's method on the arc's parameter): the profile's x the signed
# distance from the ellipse in its plane (outwards), its y the height.
# The profile: the rectangle x in [-0.2, 0.4], y in [0, 0.6] (the
# ellipse's smallest radius of curvature is 4/3). Area A = 0.36, moment
# Mx = 0.036; Pappus (the path's plane normal to d, turning 2 pi):
# A L + 2 pi Mx, L = 15.8654395892906 the ellipse's perimeter:
# 5.7115583 + 0.2261947 = 5.9377529.
algebraic3d

curve2d rect = (4;
    -0.2, 0;
    -0.2, 0.6;
    0.4, 0.6;
    0.4, 0;
    4;
    2, 1, 2;
    2, 2, 3;
    2, 3, 4;
    2, 4, 1);

curve3d ellipse = (8;
    3, 0, 0;
    3, 2, 0;
    0, 2, 0;
    -3, 2, 0;
    -3, 0, 0;
    -3, -2, 0;
    0, -2, 0;
    3, -2, 0;
    4;
    3, 1, 2, 3;
    3, 3, 4, 5;
    3, 5, 6, 7;
    3, 7, 8, 1);

solid ring = extrusion (ellipse; rect; 0, 0, 1);

tlo ring;
