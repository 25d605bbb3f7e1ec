# extrusion along a closed stadium (two lines of length 2, two half
# circles of radius 1, counterclockwise about d = (0, 0, 1)) of a rounded
# rectangle whose sides run into its corner arcs tangentially: the whole
# closed profile is one smooth surface along the whole path (the signed
# distance to the profile, csg/revolution_chain.h, taken in the path's
# coordinates, csg/sweep.h), in a Path node whose point test is the
# profile's (csg/revolution.h): no edges at all.
# The profile: x in [-0.3, 0.5] (outwards of the enclosed region), y in
# [0, 0.6], corners of radius 0.2, clockwise. Area A = 0.48 - (4 - pi)
# 0.04 = 0.445664, centroid x = 0.1 (the profile is symmetric about it).
# Pappus: A L + 2 pi A x = A (4 + 2 pi + 0.2 pi) = 4.862861.
algebraic3d

curve2d rounded = (12;
    -0.3, 0.2;
    -0.3, 0.4;
    -0.3, 0.6;
    -0.1, 0.6;
    0.3, 0.6;
    0.5, 0.6;
    0.5, 0.4;
    0.5, 0.2;
    0.5, 0;
    0.3, 0;
    -0.1, 0;
    -0.3, 0;
    8;
    2, 1, 2;
    3, 2, 3, 4;
    2, 4, 5;
    3, 5, 6, 7;
    2, 7, 8;
    3, 8, 9, 10;
    2, 10, 11;
    3, 11, 12, 1);

curve3d stadium = (10;
    -1, -1, 0;
    1, -1, 0;
    2, -1, 0;
    2, 0, 0;
    2, 1, 0;
    1, 1, 0;
    -1, 1, 0;
    -2, 1, 0;
    -2, 0, 0;
    -2, -1, 0;
    6;
    2, 1, 2;
    3, 2, 3, 4;
    3, 4, 5, 6;
    2, 6, 7;
    3, 7, 8, 9;
    3, 9, 10, 1);

solid track = extrusion (stadium; rounded; 0, 0, 1);

tlo track;
