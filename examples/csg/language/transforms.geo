# Netgen's translate, rotate and multitranslate: a unit cube turned by
# 45 degrees about its vertical axis (rotate's third angle, in radians;
# Netgen 6.2 turns clockwise seen from +z), moved by (3, 0, 0), and
# repeated twice more 2 apart in y: three disjoint turned cubes. Volume 3.
algebraic3d
solid block = orthobrick (0, 0, 0; 1, 1, 1);
solid turned = rotate (0.5, 0.5, 0; 0, 0, 0.7853981633974483; block);
solid moved = translate (3, 0, 0; turned);
solid row = multitranslate (0, 2, 0; 2; moved);
tlo row;
