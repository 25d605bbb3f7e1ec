# revolution of a bullet: a plane disc at x = 0, the cylinder of radius 1
# to x = 2, then a tangent ogive nose (a spline of unequal legs from (2, 1)
# over (3.5, 1) to the tip (4, 0)). The cylinder runs into the spline
# tangentially, a joint of different conics: one surface for both (csg/
# revolution_chain.h), whose end reaches the axis at atan(1 / 0.5) = 63.4
# degrees: a tip, the surface's apex, meshed as a cone's apex. Clockwise.
# Volume: pi |closed integral of y^2 dx| along the exact curve: 10.11030
# (2 pi for the cylinder, the nose by quadrature).
algebraic3d

curve2d prof = (5;
    0, 0;
    0, 1;
    2, 1;
    3.5, 1;
    4, 0;
    3;
    2, 1, 2;
    2, 2, 3;
    3, 3, 4, 5);

solid bullet = revolution (0, 0, 0; 1, 0, 0; prof);

tlo bullet;
