// The 2D cargo hold of thesis Fig. 6.2 (ch. 6 digest 2.1), as reconstructed from its dimension labels:
// width 32.26 m, height 13.71 m = hopper 3.03 + side wall 6.30 + topside tank 4.38; the hoppers reach
// 6.35 m in from the sides, the topside tanks 4.45 m, and the hold is open between them at the top.
// Structured blocks (hoppers, sides, topside tanks) with the same nx columns and horizontal rows: every
// row's cells have their centroids at one height, so a cargo with a flat surface has a discrete
// hydrostatic state at rest (on unstructured quads the smeared interface drives air currents of m/s within
// 10 ms). Cells are trapezoids that lean with the hopper and topside walls.
// Rows are about h high up to the height fine [m] (raised to the top of a row of the uniform mesh, so that
// the rows below it are the same); above it, in the side block, each row is grow times the one below, and
// the topside block's rows are as high as the last (2 h at least). The thesis' mesh likewise
// coarsens towards the top (194 252 cells at L/1075 where the cargo is, against 412 800 for a uniform one).
// The defaults, fine at the top of the side walls, give rows of h there and 2 h in the topside block.
// E.g. gmsh -2 -setnumber h 0.12 hold.geo (L/270; the default h is L/68);
//      gmsh -2 -setnumber h 0.12 -setnumber fine 7 hold.geo (fine to 7 m, rows growing by 1.2 above).
If (!Exists(h))
  h = 32.26 / 68;
EndIf
If (!Exists(grow))
  grow = 1.2;
EndIf
W = 32.26; H = 13.71; hopperW = 6.35; hopperH = 3.03; sideH = 6.30; topsideW = 4.45;
If (!Exists(fine))
  fine = hopperH + sideH;
EndIf
If (fine <= hopperH || fine > hopperH + sideH || grow < 1)
  Error("hold.geo: fine = %g m must lie in (%g, %g] (the side walls), grow = %g >= 1", fine, hopperH,
        hopperH + sideH, grow);
  Abort;
EndIf
Point(1) = {hopperW, 0, 0};
Point(2) = {W - hopperW, 0, 0};
Point(3) = {W, hopperH, 0};
Point(4) = {W, hopperH + sideH, 0};
Point(5) = {W - topsideW, H, 0};
Point(6) = {topsideW, H, 0};
Point(7) = {0, hopperH + sideH, 0};
Point(8) = {0, hopperH, 0};
walls[] = {1, 2, 4, 5, 6, 8}; // the side walls, 3 and 7, below
For i In {0 : #walls[] - 1}
  Line(walls[i]) = {walls[i], walls[i] % 8 + 1};
EndFor
Line(9) = {8, 3};
Line(10) = {7, 4};
nx = Ceil(W / h);
rowH = sideH / Ceil(sideH / h); // the side block's rows of a uniform mesh
fineRows = Ceil((fine - hopperH) / rowH - 1e-9); // fine raised to the top of a row, so that the rows below
fineY = hopperH + fineRows * rowH;             // it are the uniform mesh's
graded = hopperH + sideH - fineY; // the side walls' length above them
If (graded > 1e-9 * h)
  // The side block split at fineY: the uniform mesh's rows below (curves 3, 7 from points 3 and 8 up to 9
  // and 10), rows growing by grow above (curves 11, 12 on to 4 and 7): n rows of rowH grow, rowH grow^2, ...
  Point(9) = {W, fineY, 0};
  Point(10) = {0, fineY, 0};
  Line(3) = {3, 9};
  Line(7) = {10, 8};
  Line(11) = {9, 4};
  Line(12) = {7, 10};
  Line(13) = {10, 9};
  If (grow > 1) // (gmsh evaluates both sides of a ?:)
    n = Ceil(Log(1 + graded * (grow - 1) / (rowH * grow)) / Log(grow));
    top = graded * grow^(n - 1) * (grow - 1) / (grow^n - 1); // the last row's height
  Else
    n = Ceil(graded / rowH - 1e-9);
    top = graded / n;
  EndIf
  Curve Loop(2) = {9, 3, -13, 7}; Plane Surface(2) = {2};
  Curve Loop(4) = {13, 11, -10, 12}; Plane Surface(4) = {4};
  Transfinite Curve{13} = nx + 1;
  Transfinite Curve{3, 7} = fineRows + 1;
  Transfinite Curve{11} = n + 1 Using Progression grow;
  Transfinite Curve{12} = n + 1 Using Progression 1 / grow;
  sides = {2, 4};
  rightSide = {3, 11};
  leftSide = {7, 12};
Else
  Line(3) = {3, 4};
  Line(7) = {7, 8};
  Curve Loop(2) = {9, 3, -10, 7}; Plane Surface(2) = {2};
  Transfinite Curve{3, 7} = Ceil(sideH / h) + 1;
  top = h;
  sides = {2};
  rightSide = {3};
  leftSide = {7};
EndIf
Curve Loop(1) = {1, 2, -9, 8}; Plane Surface(1) = {1};
Curve Loop(3) = {10, 4, 5, 6}; Plane Surface(3) = {3};
Transfinite Curve{1, 9, 10, 5} = nx + 1;
Transfinite Curve{2, 8} = Ceil(hopperH / h) + 1;
Transfinite Curve{4, 6} = Ceil((H - hopperH - sideH) / (top > 2 * h ? top : 2 * h)) + 1;
Transfinite Surface{1, 3, sides[]};
Recombine Surface{1, 3, sides[]};
Physical Curve("bottom") = {1};
Physical Curve("hopper_right") = {2};
Physical Curve("side_right") = {rightSide[]};
Physical Curve("topside_right") = {4};
Physical Curve("top") = {5};
Physical Curve("topside_left") = {6};
Physical Curve("side_left") = {leftSide[]};
Physical Curve("hopper_left") = {8};
Physical Surface("hold") = {1, 3, sides[]};
