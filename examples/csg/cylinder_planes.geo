# finite cylinder: infinite cylinder cut by two planes; two circles, no crosspoints
algebraic3d
solid cyl = cylinder (0, 0, -1; 0, 0, 1; 5)
        and plane (0, 0, 0; 0, 0, -1)
        and plane (0, 0, 20; 0, 0, 1) -bc=2;
tlo cyl;
