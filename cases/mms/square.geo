// Unit square of triangles for the manufactured-solution study; h is the cell size,
// e.g. gmsh -2 -setnumber h 0.05 square.geo -o square.msh
If (!Exists(h))
  h = 0.0625;
EndIf
Point(1) = {0, 0, 0, h};
Point(2) = {1, 0, 0, h};
Point(3) = {1, 1, 0, h};
Point(4) = {0, 1, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve("wall") = {1, 2, 3, 4};
Physical Surface("fluid") = {1};
