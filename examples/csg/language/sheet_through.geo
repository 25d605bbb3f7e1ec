# A surface tlo, `tlo SOLID SURFACE;`: the part of SURFACE (a solid of one
# surface) inside SOLID is meshed as a surface. Here the plane x = 0.3
# cuts the whole box: inside the volume tlo it is an internal face (a
# sheet, domain 1 on both sides, the tets conforming to its triangles on
# both), its edges lie on the box's faces (edges of their mesh too).
# Volume 2 (the box's); the sheet is 1 x 2 with bc 7, named "crack".
algebraic3d
solid box = orthobrick (0, 0, 0; 1, 1, 2);
solid cut = plane (0.3, 0, 0; 1, 0, 0);
tlo box;
tlo box cut -bc=7 -bcname=crack;
