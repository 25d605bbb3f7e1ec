# issue 19: Netgen's trafo.geo reduced: a core box inside a box, two
# domains. The outer box's y range [-8, 8] puts grid nodes of the
# missed-piece check at y = -6, the core's edge (x = -8, y = -6): the check
# called the face x = -8 missed; at y +-9 it meshed.
algebraic3d
solid core = orthobrick(-8,-6,-1; 8,6,1);
solid outer = orthobrick(-12,-8,-5; 12,8,5) and not core;
tlo core;
tlo outer;
