# elliptic cylinder with semi-axes 6 and 3 along z, cut by two planes
algebraic3d
solid ec = ellipticcylinder (0, 0, 0; 6, 0, 0; 0, 3, 0)
       and plane (0, 0, -2*2; 0, 0, -1)
       and plane (0, 0, 8/2; 0, 0, 1);
tlo ec;
