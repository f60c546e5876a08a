#pragma once
// A region of rigid porous material, a box or a convex polygon in the (x, vertical) plane (extruded
// along y in 3D, where z is vertical) or the cells of a named Gmsh volume region, with its porosity
// and resistance coefficients. The signed distance to a shape's boundary (positive inside) lets the
// medium blend a zone into its surroundings over a smoothing width; a region's edge is sharp.
#include <vector>

namespace holdfast {

struct PorousZone {
  enum Shape { Box, Polygon, Region } shape = Box;
  int region = -1;                    // index into Mesh::regions (shape Region)
  double box[6] = {0, 0, 0, 0, 0, 0}; // xmin,xmax,ymin,ymax[,zmin,zmax] [m]
  std::vector<double> vertices;       // x0,y0,x1,y1,... of a convex polygon [m]
  double porosity = 1;                // [-]
  double linear = 0, quadratic = 0;   // A~ [1/s], B~ [1/m]
  double addedMass = 0;               // C~ [-]

  // Exact inside; outside exact for boxes, the largest edge-line distance for polygons [m]. Not for
  // regions.
  double signedDistance(const double *x, int dim) const;
};

} // namespace holdfast
