algebraic3d
# a box split by one plane used with both normals: two domains sharing the face z = 0
solid lo = orthobrick(0, 0, -1; 1, 1, 1) and plane(0, 0, 0; 0, 0, 1);
solid hi = orthobrick(0, 0, -1; 1, 1, 1) and plane(0, 0, 0; 0, 0, -1);
tlo lo;
tlo hi;
