# Netgen's "define constant": a square plate with a round hole, its sizes
# given once as constants and used in the primitives and in a flag.
# Volume w^2 t - pi r^2 t = 16 - pi.
algebraic3d
define constant w = 4;
define constant t = 1;
define constant r = w/4;
define constant half = w/2;
solid plate = orthobrick (-half, -half, 0; half, half, t)
          and not cylinder (0, 0, -1; 0, 0, t+1; r) -maxh=t/2;
tlo plate;
