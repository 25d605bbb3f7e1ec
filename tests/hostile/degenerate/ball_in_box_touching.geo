algebraic3d
# a ball inside a box touching its top face, two domains (ball and the rest)
solid ball = sphere(0, 0, 0.5; 0.5);
solid box = orthobrick(-1, -1, -1; 1, 1, 1) and not ball;
tlo ball;
tlo box;
