algebraic3d
# z <= 0 and z >= 0 inside a box: coincident planes with opposite normals, zero volume
solid s = orthobrick(0, 0, -1; 1, 1, 1) and plane(0, 0, 0; 0, 0, 1) and plane(0, 0, 0; 0, 0, -1);
tlo s;
