#pragma once
// Factors on the momentum terms per unit volume: 1 in clear fluid; a porous formulation (thesis ch. 2,
// F1) divides the transient by n, the convection by n^2 and the diffusion by n.
namespace holdfast {

struct MomentumScales {
  double transient = 1, convection = 1, diffusion = 1;
};

} // namespace holdfast
