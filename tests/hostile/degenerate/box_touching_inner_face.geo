# issue 19, a sibling: a box inside a box touching its face x = 0 (two
# domains); grid nodes of the missed-piece check at x = 1 lie on the core's
# end face and its edges there.
algebraic3d
solid core = orthobrick(0,-2,-2; 1,2,2);
solid outer = orthobrick(0,-4,-4; 8,4,4) and not core;
tlo core;
tlo outer;
