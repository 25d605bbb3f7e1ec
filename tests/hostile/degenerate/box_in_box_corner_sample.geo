# issue 19, a sibling of trafo_core_in_box: with the outer box at z +-4 a
# grid node of the missed-piece check falls on the core's corner
# (-6, -6, -1), on three surfaces at once (moved off two edges in turn).
algebraic3d
solid core = orthobrick(-6,-6,-1; 6,6,1);
solid outer = orthobrick(-12,-8,-4; 12,8,4) and not core;
tlo core;
tlo outer;
