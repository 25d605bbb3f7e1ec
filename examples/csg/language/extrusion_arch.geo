# extrusion along an open plane path with arcs of ellipses: a line up
# from (-3, -5, 0) to (-3, 0, 0), a quarter of an ellipse (semi-axes 4
# and 2) to (1, 2, 0), a general conic arc (Netgen's 3-point spline with
# legs 2 and sqrt 10 meeting at 108.4 degrees, weight 0.8018: an arc of an
# ellipse not about its axes) to (4, -1, 0), and a line on to (5, -4, 0);
# clockwise about d = (0, 0, 1), so the profile's x axis (t x d) points
# into the arch. The surfaces are sweeps in the coordinates of the nearest
# path point (csg/sweep.h); the open path is cut by the normal planes at
# its ends (the tube lies behind both).
# The profile: the rectangle x in [-0.25, 0.35], y in [0, 0.4] under a
# circular arc (a quarter circle of radius 0.3 sqrt 2 about (0.05, 0.1)):
# area A = 0.24 + 0.09 (pi/2 - 1) = 0.2913717, moment Mx = 0.012 + 0.05 x
# 0.09 (pi/2 - 1) = 0.0145686. Pappus along an open plane path: A L + Mx
# theta, theta = -(pi/2 + atan 3) the path's turning about d and L =
# 5 + 4.8442241 + 4.5006746 + sqrt 10 = 17.5071764 (the arcs' lengths by
# quadrature): 5.1011 - 0.0411 = 5.0600141.
algebraic3d

curve2d profile = (5;
    -0.25, 0;
    -0.25, 0.4;
    0.05, 0.7;
    0.35, 0.4;
    0.35, 0;
    4;
    2, 1, 2;
    3, 2, 3, 4;
    2, 4, 5;
    2, 5, 1);

curve3d arch = (7;
    -3, -5, 0;
    -3, 0, 0;
    -3, 2, 0;
    1, 2, 0;
    3, 2, 0;
    4, -1, 0;
    5, -4, 0;
    4;
    2, 1, 2;
    3, 2, 3, 4;
    3, 4, 5, 6;
    2, 6, 7);

solid arch = extrusion (arch; profile; 0, 0, 1);

tlo arch;
