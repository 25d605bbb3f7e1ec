# torus with major radius 10 and minor radius 3; smooth, no special points
algebraic3d
solid t = torus (0, 0, 0; 0, 0, 1; 10; 3);
tlo t;
