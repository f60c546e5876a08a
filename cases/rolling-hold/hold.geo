// The 2D cargo hold of thesis Fig. 6.2 (ch. 6 digest 2.1), as reconstructed from its dimension labels:
// width 32.26 m, height 13.71 m = hopper 3.03 + side wall 6.30 + topside tank 4.38; the hoppers reach
// 6.35 m in from the sides, the topside tanks 4.45 m, and the hold is open between them at the top.
// Three structured blocks (hoppers, sides, topside tanks) with the same nx columns and horizontal rows of
// height h, 2 h in the topside block: every row's cells have their centroids at one height, so a cargo with
// a flat surface has a discrete hydrostatic state at rest (on unstructured quads the smeared interface
// drives air currents of m/s within 10 ms). Cells are trapezoids that lean with the hopper and topside
// walls. E.g. gmsh -2 -setnumber h 0.12 hold.geo (L/270; the default h is L/68).
If (!Exists(h))
  h = 32.26 / 68;
EndIf
W = 32.26; H = 13.71; hopperW = 6.35; hopperH = 3.03; sideH = 6.30; topsideW = 4.45;
Point(1) = {hopperW, 0, 0};
Point(2) = {W - hopperW, 0, 0};
Point(3) = {W, hopperH, 0};
Point(4) = {W, hopperH + sideH, 0};
Point(5) = {W - topsideW, H, 0};
Point(6) = {topsideW, H, 0};
Point(7) = {0, hopperH + sideH, 0};
Point(8) = {0, hopperH, 0};
For k In {1:8}
  Line(k) = {k, k % 8 + 1};
EndFor
Line(9) = {8, 3};
Line(10) = {7, 4};
Curve Loop(1) = {1, 2, -9, 8}; Plane Surface(1) = {1};
Curve Loop(2) = {9, 3, -10, 7}; Plane Surface(2) = {2};
Curve Loop(3) = {10, 4, 5, 6}; Plane Surface(3) = {3};
nx = Ceil(W / h);
Transfinite Curve{1, 9, 10, 5} = nx + 1;
Transfinite Curve{2, 8} = Ceil(hopperH / h) + 1;
Transfinite Curve{3, 7} = Ceil(sideH / h) + 1;
Transfinite Curve{4, 6} = Ceil((H - hopperH - sideH) / (2 * h)) + 1;
Transfinite Surface{1, 2, 3};
Recombine Surface{1, 2, 3};
Physical Curve("bottom") = {1};
Physical Curve("hopper_right") = {2};
Physical Curve("side_right") = {3};
Physical Curve("topside_right") = {4};
Physical Curve("top") = {5};
Physical Curve("topside_left") = {6};
Physical Curve("side_left") = {7};
Physical Curve("hopper_left") = {8};
Physical Surface("hold") = {1, 2, 3};
