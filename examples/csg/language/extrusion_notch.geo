# extrusion along the open hairpin of extrusion_hairpin.geo (a line of
# length 3, a half circle of radius 2, a line back; d = (0, 0, 1)) of a
# profile that is not convex and not a polygon: a rectangle 0.8 x 0.6
# whose top is a circular notch bulging inward (a 3-point spline of equal
# legs through (0.4, 0.6), (0, 0.2), (-0.4, 0.6): a quarter of the circle
# of radius 0.4 sqrt 2 about (0, 1)). One Path node (csg/revolution.h):
# the profile's point test in the path's coordinates, a surface per
# segment along the whole path, cut by the normal planes at its ends
# (both x = -1.5).
# Area A = 0.48 - 0.16 (pi / 2 - 1) = 0.388673, centroid x = 0 (symmetric):
# Pappus along an open path, A L + Mx theta = A (6 + 2 pi) = 4.77409.
algebraic3d

curve2d notch = (5;
    -0.4, 0;
    0.4, 0;
    0.4, 0.6;
    0, 0.2;
    -0.4, 0.6;
    4;
    2, 1, 2;
    2, 2, 3;
    3, 3, 4, 5;
    2, 5, 1);

curve3d hairpin = (7;
    -1.5, -2, 0;
    1.5, -2, 0;
    3.5, -2, 0;
    3.5, 0, 0;
    3.5, 2, 0;
    1.5, 2, 0;
    -1.5, 2, 0;
    4;
    2, 1, 2;
    3, 2, 3, 4;
    3, 4, 5, 6;
    2, 6, 7);

solid pin = extrusion (hairpin; notch; 0, 0, 1);

tlo pin;
