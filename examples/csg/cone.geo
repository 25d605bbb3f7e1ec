# truncated cone between two planes: radius 10 at z=0, 4 at z=12
algebraic3d
solid c = cone (0, 0, 0; 10; 0, 0, 12; 4)
      and plain (0, 0, 0; 0, 0, -1)
      and plain (0, 0, 12; 0, 0, 1);
tlo c -col=[1, 0, 0];
