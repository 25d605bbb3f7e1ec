algebraic3d
# two unit spheres 1.95 apart intersected: a thin lens with a rim angle of about 26 degrees
solid s = sphere(0, 0, 0; 1) and sphere(1.95, 0, 0; 1);
tlo s;
