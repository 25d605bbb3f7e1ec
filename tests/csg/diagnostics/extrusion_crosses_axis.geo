# Swept along a circle of radius 1, a profile reaching 2 towards its
# centre would overlap itself there.
# CHECK: 8:28: error: extrusion: curve2d 'prof': point 1 lies 2 from the path towards the centre of its circle of radius 1: the sweep would cross itself
algebraic3d
curve2d prof = (3; -2, 0; 0, 0; 0, 1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);
curve3d path = (7; 1, 0, 0; 1, 1, 0; 0, 1, 0; -1, 1, 0; -1, 0, 0; -1, -1, 0; 0, -1, 0;
  3; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7);
solid a = extrusion (path; prof; 0, 0, 1);
tlo a;
