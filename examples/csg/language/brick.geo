# brick (p1; p2; p3; p4): the parallelepiped of corner p1 and its three
# neighbours p2, p3, p4 (p1 + a (p2 - p1) + b (p3 - p1) + c (p4 - p1), a, b,
# c in [0, 1]). A sheared one (right-handed corners), a unit cube given in
# a left-handed order (the same solid), and a brick turned about z by
# rotate. Volumes |det (p2 - p1, p3 - p1, p4 - p1)|: 2 + 1 + 0.75 = 3.75.
algebraic3d
solid sheared = brick (0, 0, 0; 2, 0, 0; 0.5, 1, 0; 0.3, 0.2, 1);
solid lefthanded = brick (3, 0, 0; 3, 1, 0; 4, 0, 0; 3, 0, 1);
solid turned = rotate (5.5, 0.5, 0; 0, 0, 0.5; brick (5, 0, 0; 6, 0, 0; 5, 1.5, 0; 5, 0, 0.5));
tlo sheared;
tlo lefthanded;
tlo turned;
