# extrusion along an open path of lines and arcs: a hairpin, a line of
# length 3, a half circle of radius 2 (two quarter-circle splines) and a
# line back, in the plane z = 0, d = (0, 0, 1). The same surfaces along
# the whole path as for a closed one (extrusion_stadium.geo), cut by the
# normal planes at the path's ends, here both the plane x = -1.5 (the tube
# lies behind both: a path turning back across an end plane is an error).
# The trapezoid of extrusion_stadium.geo (area 3/4, centroid 1/4 outwards
# of the bend). Pappus along an open path: A L + Mx theta, L = 6 + 2 pi,
# theta = pi: 0.75 (6 + 2 pi) + 0.1875 pi = 4.5 + 1.6875 pi = 9.801438.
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

solid pin = extrusion (hairpin; trapezoid; 0, 0, 1);

tlo pin;
