// CEDEX permeameter (thesis 2.3.1): a cylinder of diameter 0.388 m and length 2 m along x, an
// unstructured quad cross-section extruded in layers (hexahedra). n: cross-section cells scale,
// the thesis' meshes are n = 56 (coarse, L/41), 224 (medium, L/82), 1012 (fine, L/164), with the
// cross-section size sqrt(2 pi / n) R.
If (!Exists(n))
  n = 56;
EndIf
R = 0.194; L = 2.0;
h = Sqrt(2 * Pi / n) * R;
layers = Round(41 * Sqrt(n / 56));
Point(1) = {0, 0, 0, h}; Point(2) = {0, R, 0, h}; Point(3) = {0, 0, R, h}; Point(4) = {0, -R, 0, h};
Point(5) = {0, 0, -R, h};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Recombine Surface{1};
Mesh.RecombinationAlgorithm = 1;
out[] = Extrude {L, 0, 0} { Surface{1}; Layers{layers}; Recombine; };
Physical Surface("inlet") = {1};
Physical Surface("outlet") = {out[0]};
Physical Surface("mantle") = {out[2], out[3], out[4], out[5]};
Physical Volume("porous") = {out[1]};
