# issue 19: a cylinder along y inside a block, two domains. The block's box
# [-1, 7] along y puts the missed-piece check's grid nodes (12 per axis,
# at cell centres) on the cylinder's end at y = 2: such a sample lies on
# the edge there, its side points on the end plane, where the point tests
# are undecided; the check called a face piece missed (surface/coverage.cpp).
algebraic3d
solid blk = orthobrick(-2,-1,-2; 2,7,2);
solid cyl = cylinder(0,0,0; 0,1,0; 0.5) and plane(0,-1,0; 0,-1,0) and plane(0,2,0; 0,1,0);
solid rest = blk and not cyl;
tlo cyl;
tlo rest;
