# CHECK: 3:33: error: unknown operator `adn`; did you mean `and`?
algebraic3d
solid a = sphere (0, 0, 0; 1)   adn not sphere (0, 0, 0; 0.5);
tlo a;
