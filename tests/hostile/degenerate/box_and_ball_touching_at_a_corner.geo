algebraic3d
# a ball touching the box corner (1, 1, 1) from outside, tangent plane x + y + z = 3
solid s = orthobrick(0, 0, 0; 1, 1, 1) or sphere(1.5, 1.5, 1.5; 0.8660254037844386);
tlo s;
