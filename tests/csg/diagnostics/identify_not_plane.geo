# identify periodic maps plane to plane (a translation).
# CHECK: 7:21: error: identify periodic: 'b' must be a plane
algebraic3d
solid a = plane (0, 0, 0; -1, 0, 0);
solid b = sphere (0, 0, 0; 2);
solid c = a and b;
identify periodic a b;
tlo c;
