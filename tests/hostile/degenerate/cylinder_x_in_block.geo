# issue 19: a cylinder along x inside a block, two domains. The block's box
# [-1, 7] along x puts the missed-piece check's grid nodes (12 per axis,
# at cell centres) on the cylinder's end at x = 2: such a sample lies on
# the edge there, its side points on the end plane, where the point tests
# are undecided; the check called a face piece missed (surface/coverage.cpp).
algebraic3d
solid blk = orthobrick(-1,-2,-2; 7,2,2);
solid cyl = cylinder(0,0,0; 1,0,0; 0.5) and plane(-1,0,0; -1,0,0) and plane(2,0,0; 1,0,0);
solid rest = blk and not cyl;
tlo cyl;
tlo rest;
