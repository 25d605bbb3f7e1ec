# -material names a domain: a surface tlo has none.
# CHECK: 6:5: error: -material is a flag of a volume tlo, not of surface tlo 'box'
algebraic3d
solid box = orthobrick (0, 0, 0; 1, 1, 1);
solid mid = plane (0, 0, 0.5; 0, 0, 1);
tlo box mid -material=steel;
