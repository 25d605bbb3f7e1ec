algebraic3d
# a cube of edge 8 hollowed to a wall 0.04 thick on top (1/37 of h 1.5):
# the volume front was stuck on the wall (random_csg seed 1, issue 19);
# only flat tets span it, made by the front's flat step
solid s = orthobrick(0, 0, 0; 8, 8, 8) and not orthobrick(2, 1.5, 3; 7, 6.5, 7.96);
tlo s;
