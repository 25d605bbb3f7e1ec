# revolution with a tilted cap bulging into the solid (a dimple): a spline
# leaves the axis at (0.5, 0) at a right angle (control point (0.5, 1))
# and reaches (0, 2), leaning back over its apex; then the cylinder of
# radius 2 to (3, 2) and the plane disc at 3. The spline's conic is not
# symmetric about the axis (a cap, not a quadric: csg/revolution_cap.h),
# its kink with the cylinder a circle edge. Turned about the y axis.
# Clockwise. Volume: pi |closed integral of y^2 dx| along the exact curve
# (Pappus): 34.56954.
algebraic3d

curve2d dimple = (5;
    0.5, 0;
    0.5, 1;
    0, 2;
    3, 2;
    3, 0;
    3;
    3, 1, 2, 3;
    2, 3, 4;
    2, 4, 5);

solid cup = revolution (0, 0, 0; 0, 1, 0; dimple);

tlo cup;
