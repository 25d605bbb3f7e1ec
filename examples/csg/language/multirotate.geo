# Netgen's multirotate: a bar 4 x 0.5 x 0.5 and its two copies turned by
# 60 and 120 degrees (1.047... = pi/3 radians) about the z axis, united into a six-armed star.
# Volume (inclusion-exclusion over the three bars, height 0.5):
# (3 * 2 - 3 * 0.25 / sin 60 + 2 sqrt(3) 0.25^2) * 0.5 = 2.675240...
algebraic3d
solid star = multirotate (0, 0, 0; 0, 0, 1.0471975511965976; 3; orthobrick (-2, -0.25, 0; 2, 0.25, 0.5));
tlo star;
