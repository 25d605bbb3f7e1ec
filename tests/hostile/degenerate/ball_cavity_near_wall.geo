algebraic3d
# a ball with a spherical cavity 0.017 from its skin (1/75 of h 1.28):
# the volume front was stuck at the gap (random_csg seed 21, issue 19)
solid s = sphere(0, 0, 0; 4.2) and not sphere(0, 0, -1.69; 2.49);
tlo s;
