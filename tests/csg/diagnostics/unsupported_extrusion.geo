# A Netgen extrusion of a 2D curve along a path.
# CHECK: 4:11: error: `extrusion` is not supported yet
algebraic3d
solid a = extrusion (0, 0, 0; 0, 0, 1; 1, 0, 0; prof) and orthobrick (-5, -5, -5; 5, 5, 5);
tlo a;
