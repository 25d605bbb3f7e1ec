# revolution with two caps that are not symmetric about the axis: a
# spline leaves the axis at (0, 0) at a right angle (control point (0,
# 1.2)) and reaches (1, 2); a cylinder of radius 2 to (3, 2); a spline from
# there (control point (4, 1.4)) reaches the axis at (4, 0), again at a
# right angle. Neither conic is symmetric about the axis (their surfaces
# of revolution are smooth caps at the axis, not quadrics: csg/
# revolution_cap.h); the joints at (1, 2) and (3, 2) are kinks (circle
# edges). Turned about the z axis. Clockwise. Volume: pi |closed integral
# of y^2 dx| along the exact curve (Pappus).
algebraic3d

curve2d top = (6;
    0, 0;
    0, 1.2;
    1, 2;
    3, 2;
    4, 1.4;
    4, 0;
    3;
    3, 1, 2, 3;
    2, 3, 4;
    3, 4, 5, 6);

solid spindle = revolution (0, 0, 0; 0, 0, 1; top);

tlo spindle;
