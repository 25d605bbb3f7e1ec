algebraic3d
# two unit spheres touching at (1, 0, 0), one domain each
solid a = sphere(0, 0, 0; 1);
solid b = sphere(2, 0, 0; 1);
tlo a;
tlo b;
