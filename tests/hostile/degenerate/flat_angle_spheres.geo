algebraic3d
# two unit spheres 0.1 apart intersected: a lens whose rim angle is about 174 degrees
solid s = sphere(0, 0, 0; 1) and sphere(0.1, 0, 0; 1);
tlo s;
