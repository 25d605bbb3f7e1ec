# extrusion of a profile that is not convex (a U channel) along the closed
# stadium of extrusion_stadium.geo. A polygon profile is the region of a
# formula over its sides' half planes (a binary space partition, as for
# polyhedron), each side swept along the whole path; here 7 surfaces: the
# planes z = 0, 0.2 and 0.6 and the path's offsets by x = -0.3, -0.1, 0.5
# and 0.7.
# The profile: [-0.3, 0.7] x [0, 0.6] less the channel [-0.1, 0.5] x
# [0.2, 0.6], clockwise; area 0.36, centroid x = 0.2. Pappus: 0.36 (6 +
# 4 pi) + 2 pi 0.36 0.2 = 2.16 + 1.584 pi = 7.136283.
algebraic3d

curve2d channel = (8;
    -0.3, 0;
    -0.3, 0.6;
    -0.1, 0.6;
    -0.1, 0.2;
    0.5, 0.2;
    0.5, 0.6;
    0.7, 0.6;
    0.7, 0;
    8;
    2, 1, 2;
    2, 2, 3;
    2, 3, 4;
    2, 4, 5;
    2, 5, 6;
    2, 6, 7;
    2, 7, 8;
    2, 8, 1);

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

solid gutter = extrusion (stadium; channel; 0, 0, 1);

tlo gutter;
