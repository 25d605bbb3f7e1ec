# issue 20: a cylinder of radius 0.5 ending at x = 1 united with a sphere of
# the same radius centred 4.7e-3 beyond the end: the end plane's face is an
# annulus 2.2e-5 wide; its close edges refined without end (the surface was
# still growing at 28k triangles after 2 minutes). With the close-edge h at
# least h / 200 the surface front gives up on the annulus in seconds, naming
# the face (a clear error; Netgen meshes the surface but gives 0 tets).
algebraic3d
solid cyl = cylinder(0,0,0; 1,0,0; 0.5) and plane(0,0,0; -1,0,0) and plane(1,0,0; 1,0,0);
solid main = cyl or sphere(1.0047,0,0; 0.5);
tlo main;
