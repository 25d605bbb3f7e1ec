# identify closesurfaces between two concentric spheres: a spherical shell
# 0.05 thick (radii 1 and 1.05) becomes a layer of prisms, one over each
# triangle of the inner sphere, its top the radial image of its base on the
# outer sphere. No edges, no walls: the two surface meshes match point for
# point. Volume: 4/3 pi (1.05^3 - 1) = 0.66026.
algebraic3d
solid inner = sphere (0, 0, 0; 1);
solid outer = sphere (0, 0, 0; 1.05);
solid shell = outer and not inner;
identify closesurfaces inner outer;
tlo shell;
