algebraic3d
# two disjoint balls intersected: nothing
solid s = sphere(0, 0, 0; 1) and sphere(5, 0, 0; 1);
tlo s;
