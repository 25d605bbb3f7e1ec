# revolution with a curved tip on the axis: an ogive (a bullet's nose), a
# spline from the axis at (0, 0) with control point (0.5, 1) to (2, 1.25),
# then the cylinder of radius 1.25 (the line to (4, 1.25)) and the plane
# disc at x = 4. The spline leaves the axis at atan(1 / 0.5) = 63.4
# degrees: a tip of no cone, whose tangent cone is the circular cone of
# that half angle, a singular point meshed as a cone's apex (it meets the
# cylinder at an angle: an edge). Clockwise. Volume: pi |closed integral
# of y^2 dx| along the exact curve (the spline's weight w = |P0 P2| /
# sqrt(2 (|P0 P1|^2 + |P1 P2|^2))): 14.9927.
algebraic3d

curve2d ogive = (5;
    0, 0;
    0.5, 1;
    2, 1.25;
    4, 1.25;
    4, 0;
    3;
    3, 1, 2, 3;
    2, 3, 4;
    2, 4, 5);

solid bullet = revolution (0, 0, 0; 0, 0, 1; ogive);

tlo bullet;
