# revolution of one spline with a tip on the axis at both ends: a lens (a
# lemon), the spline from (0, 0) over the control point (1, 1) to (2, 0),
# closed along the axis, turned about the axis from (0, 0, 0) towards
# (1, 2, 2). Its legs are equal, so it is the exact arc of the circle about
# (1, -1) of radius sqrt(2); it leaves the axis at 45 degrees at both ends.
# One surface with two singular points (tips of no cone, each meshed as a
# cone's apex: a special point, the face closing onto it by a fan), no
# edges. Clockwise. Volume pi int_0^2 r(x)^2 dx, r = sqrt(2 - (x - 1)^2) - 1:
# pi (10/3 - pi) = 0.602371.
algebraic3d

curve2d lens = (3;
    0, 0;
    1, 1;
    2, 0;
    1;
    3, 1, 2, 3);

solid l = revolution (0, 0, 0; 1, 2, 2; lens);

tlo l;
