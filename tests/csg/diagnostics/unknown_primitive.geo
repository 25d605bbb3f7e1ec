# No word of the language is close to this one.
# CHECK: 4:11: error: unknown primitive `blob`
algebraic3d
solid a = blob (0, 0, 0; 1);
tlo a;
