# identify closesurfaces between two coaxial cylinders: a tube wall 0.05
# thick (radii 1 and 1.05, length 1) becomes a layer of prisms, one over
# each triangle of the inner cylinder, its top the radial image of its base
# on the outer one (Netgen's close-surface map: the nearest point of the
# outer cylinder along the inner one's normal). The two end annuli are
# strips of quads. Volume: pi (1.05^2 - 1) = 0.32201.
algebraic3d
solid inner = cylinder (0, 0, 0; 0, 0, 1; 1);
solid outer = cylinder (0, 0, 0; 0, 0, 1; 1.05);
solid wall = outer and not inner and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 1; 0, 0, 1);
identify closesurfaces inner outer;
tlo wall;
