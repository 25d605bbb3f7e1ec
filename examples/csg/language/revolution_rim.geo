# revolution of a cylinder's outline with its top rim rounded, about the z
# axis: the disc z = 0 of radius 2 (a line across the axis, meeting the
# cylinder at a right angle: a circle edge), the cylinder r = 2 up to
# z = 2.5, a quarter circle of radius 0.5 (a 3-point spline of equal legs,
# control point (3, 2)) to (3, 1.5), the top disc z = 3 to the axis. The
# cylinder runs into the torus and the torus into the top plane
# tangentially (touching along circles: equal normals, no edge to trace):
# those three segments are one surface (csg/revolution_chain.h), which
# meets the bottom disc along the one edge. Clockwise. Volume by Pappus:
# 12 pi minus what the rounding cuts off.
algebraic3d

curve2d outline = (6;
    0, 0;
    0, 2;
    2.5, 2;
    3, 2;
    3, 1.5;
    3, 0;
    4;
    2, 1, 2;
    2, 2, 3;
    3, 3, 4, 5;
    2, 5, 6);

solid can = revolution (0, 0, 0; 0, 0, 1; outline);

tlo can;
