# identify closesurfaces with -reflevels=2 (2^2 = 4 layers of prisms, as
# Netgen's z-refinement bisects the layer twice) and -tlo= naming the
# layer: a disc 0.1 thick across a cylinder of tets. The disc's side is a
# cylinder along the gap, so its quads stand on the circle's segments; its
# top and bottom are interfaces with the tets, face to face.
algebraic3d
solid bottom = plane (0, 0, 0.45; 0, 0, -1);
solid top = plane (0, 0, 0.55; 0, 0, 1);
solid rod = cylinder (0, 0, -1; 0, 0, 2; 0.5) and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);
solid disc = rod and bottom and top;
solid rest = rod and not disc;
tlo disc -col=[1,0,0];
tlo rest;
identify closesurfaces bottom top -reflevels=2 -tlo=disc;
