# extrusion (path; profile; d): a curve2d region swept along a curve3d.
# Here the path is one straight line from (0, 0, 0) to (1, 2, 2), length 3;
# the profile's y axis is d made normal to the path, its x axis the path's
# direction cross y (Netgen 6.2's frame, measured). The profile: the unit
# square and a circular segment of 90 degrees on its side x = 1 (an exact
# circular spline of radius sqrt(1/2) about (0.5, 0.5)), clockwise as
# Netgen 6.2 needs (we take either orientation). Netgen does
# not close an open path's ends (cut it with planes there); we close them
# by the planes normal to the path at its two ends.
# Volume 3 (3/4 + pi/8): area times length.
algebraic3d

curve2d dshape = (5;
    0, 0;
    0, 1;
    1, 1;
    1.5, 0.5;
    1, 0;
    4;
    2, 1, 2;
    2, 2, 3;
    3, 3, 4, 5;
    2, 5, 1);

curve3d line = (2;
    0, 0, 0;
    1, 2, 2;
    1;
    2, 1, 2);

solid bar = extrusion (line; dshape; 0, 0, 1);

tlo bar;
