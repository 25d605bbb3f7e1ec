# extrusion along a closed oval of four arcs of four circles (no lines):
# arcs of radius 1 about (+-2, 0) and of radius 3.5 about (0, -+1.5),
# tangent where they meet at (+-2.8, +-0.6), each one exact circular spline
# (its control point where the tangents at its ends cross), counterclockwise
# about d = (0, 0, 1). The profile is the trapezoid of extrusion_stadium.geo
# (area 3/4, centroid 1/4 outwards); the path's length is L = 14 atan(4/3)
# + 4 atan(3/4) = 15.556137, so Pappus gives 0.75 L + (3/8) pi = 12.845200.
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

curve3d oval = (8;
    2.8, -0.6, 0;
    3.25, 0, 0;
    2.8, 0.6, 0;
    0, 4.333333333333333, 0;
    -2.8, 0.6, 0;
    -3.25, 0, 0;
    -2.8, -0.6, 0;
    0, -4.333333333333333, 0;
    4;
    3, 1, 2, 3;
    3, 3, 4, 5;
    3, 5, 6, 7;
    3, 7, 8, 1);

solid ring = extrusion (oval; trapezoid; 0, 0, 1);

tlo ring;
