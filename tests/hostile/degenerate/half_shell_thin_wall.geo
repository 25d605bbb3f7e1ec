algebraic3d
# issue 19, random_csg seed 57 (thin, half_shell_0.0030): a spherical shell
# 0.03 thick (radius 3.4, a hundredth of it) cut in half by a plane through
# its centre. At -h 0.268 the fronts of the outer sphere met along a circle
# of latitude and left holes whose points lie almost on it: their own
# triangles stand across the sphere, and the face front gave up. Now the
# triangle behind such a hole's longest side is swapped into it
# (surface/face_mesher.cpp, flip_sliver_hole).
solid m = sphere (0, 0, 0; 3.399838) and not sphere (0, 0, 0; 3.369543)
  and plane (0, 0, 0; 0.505163, -0.799040, 0.326108);
tlo m;
