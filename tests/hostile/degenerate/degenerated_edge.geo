# issue 20: the Netgen manual's degenerated edge: a sphere of radius 0.5 on
# the end of a cylinder of radius 0.5, tangent to it along the circle
# x = 1. Cylinder and sphere have colinear normals all along it and the
# plane x = 1 is no face there: no edge was found on it, the cylinder's
# face ran on along the infinite cylinder (10^6 triangles after minutes).
# Now the edge stage follows the circle as the curve of cylinder and plane
# and tells, at a distance along each half, which of the tangent surfaces
# carries the face (section 3.3): the edge between the cylinder's face and
# the sphere's. Netgen 6.2: 0.4 s.
algebraic3d
solid cyl = cylinder(0,0,0; 1,0,0; 0.5) and plane(0,0,0; -1,0,0) and plane(1,0,0; 1,0,0);
solid main = cyl or sphere(1,0,0; 0.5);
tlo main;
