// Channel of the inclined rockfill dam (thesis 2.3.4): 4.0 m long, 1.05 m high, with a 0.05 m high
// inflow orifice at the bottom of the left wall. Two transfinite strips give a structured quad mesh;
// h is the cell size [m], e.g. gmsh -2 -setnumber h 0.02 channel.geo.
If (!Exists(h))
  h = 0.04;
EndIf
L = 4.0; H = 1.05; o = 0.05;
Point(1) = {0, 0, 0}; Point(2) = {L, 0, 0}; Point(3) = {L, o, 0}; Point(4) = {0, o, 0};
Point(5) = {L, H, 0}; Point(6) = {0, H, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {3, 5}; Line(6) = {5, 6}; Line(7) = {6, 4};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {-3, 5, 6, 7}; Plane Surface(2) = {2};
nx = Ceil(L / h);
Transfinite Curve{1, 3, 6} = nx + 1;
Transfinite Curve{2, 4} = Ceil(o / h) + 1;
Transfinite Curve{5, 7} = Ceil((H - o) / h) + 1;
Transfinite Surface{1, 2};
Recombine Surface{1, 2};
Physical Curve("inlet") = {4};
Physical Curve("wall") = {7};
Physical Curve("bottom") = {1};
Physical Curve("outlet") = {2, 5};
Physical Curve("top") = {6};
Physical Surface("fluid") = {1, 2};
