// Closures and face-value schemes: exactness, bounds, and AD derivatives against finite differences.
#include "models/flow/ConvectionScheme.hpp"
#include "models/flow/ManufacturedSolution.hpp"
#include "models/flow/MixtureProperties.hpp"
#include "models/porous/PorousZone.hpp"
#include "models/porous/ResistanceLaw.hpp"
#include "models/vof/HricFaceValue.hpp"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <random>

using namespace holdfast;

TEST(ConvectionScheme, EverySchemeIsExactForLinearDataOnUniformSpacing) {
  // phi = 2 + 3x, cells at x = 0 and 1, face at 0.5: only UDS is not exact.
  const double d[2] = {1.0, 0.0}, g[2] = {3.0, 0.0};
  ConvectionScheme s;
  for (auto kind : {ConvectionKind::Central, ConvectionKind::Quick}) {
    s.kind = kind;
    EXPECT_NEAR(s.faceValue(2.0, 5.0, g, g, d, 2, 0.5, true), 3.5, 1e-14);
    EXPECT_NEAR(s.faceValue(2.0, 5.0, g, g, d, 2, 0.5, false), 3.5, 1e-14);
  }
  s.kind = ConvectionKind::Blended;
  s.blending = 0.7;
  EXPECT_NEAR(s.faceValue(2.0, 5.0, g, g, d, 2, 0.5, true), 2.0 + 0.7 * 1.5, 1e-14);
  s.kind = ConvectionKind::Upwind;
  EXPECT_EQ(s.faceValue(2.0, 5.0, g, g, d, 2, 0.5, false), 5.0);
}

TEST(HricFaceValue, IsBoundedBetweenDonorAndAcceptor) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u01(0, 1), ug(-3, 3), uco(0, 1);
  HricFaceValue h;
  const double d[2] = {0.1, 0.02};
  for (int i = 0; i < 20000; ++i) {
    const double cD = u01(gen), cA = u01(gen), grad[2] = {ug(gen), ug(gen)};
    const double cf = h.faceValue(cD, cA, grad, d, 2, 0.5, uco(gen));
    ASSERT_GE(cf, std::min(cD, cA) - 1e-14);
    ASSERT_LE(cf, std::max(cD, cA) + 1e-14);
  }
}

TEST(HricFaceValue, CompressesASharpInterfaceAndFallsBackToUpwindAtHighCourant) {
  HricFaceValue h;
  // donor half full, upwind empty, acceptor full, interface normal along the face direction
  const double d[2] = {1.0, 0.0}, grad[2] = {0.5, 0.0};
  // c_U = cA - 2 grad.d = 0 -> normalised donor 0.5 -> bounded downwind gives the acceptor value
  EXPECT_NEAR(h.faceValue(0.5, 1.0, grad, d, 2, 0.5, 0.1), 1.0, 1e-5);
  EXPECT_NEAR(h.faceValue(0.5, 1.0, grad, d, 2, 0.5, 0.9), 0.5, 1e-12);
}

TEST(MixtureProperties, LinearRules) {
  MixtureProperties m;
  m.twoPhase = true;
  EXPECT_DOUBLE_EQ(m.rho(1.0), 1000.0);
  EXPECT_DOUBLE_EQ(m.rho(0.0), 1.2);
  EXPECT_DOUBLE_EQ(m.mu(0.5), 0.5 * (1e-3 + 1e-5));
  EXPECT_DOUBLE_EQ(m.drhodc(0.3), 998.8);
}

TEST(ManufacturedSolution, SourceMatchesFiniteDifferencesOfTheExactFields) {
  // Independent check of the nested-AD source: rebuild it from central differences.
  ManufacturedSolution m;
  m.active = m.unsteady = true;
  m.viscosity = 0.1;
  const double x0[2] = {0.31, 0.67}, t = 0.4, h = 1e-4;
  auto vel = [&](double x, double y, double tt, int i) {
    double xx[2] = {x, y}, u[3], p;
    m.exact(xx, tt, 2, u, &p);
    return i < 2 ? u[i] : p;
  };
  auto mu = [&](double x, double y) {
    double xx[2] = {x, y};
    return m.viscosityAt(xx);
  };
  double f[3];
  m.momentumSource(x0, t, 2, f);
  for (int i = 0; i < 2; ++i) {
    const double X = x0[0], Y = x0[1];
    auto d = [&](int comp, int dir, double x, double y) {
      return dir == 0 ? (vel(x + h, y, t, comp) - vel(x - h, y, t, comp)) / (2 * h)
                      : (vel(x, y + h, t, comp) - vel(x, y - h, t, comp)) / (2 * h);
    };
    const double dudt = (vel(X, Y, t + h, i) - vel(X, Y, t - h, i)) / (2 * h);
    double conv = 0, diff = 0;
    for (int j = 0; j < 2; ++j) {
      conv += vel(X, Y, t, j) * d(i, j, X, Y) + vel(X, Y, t, i) * d(j, j, X, Y);
      // d_j [mu (d_j u_i + d_i u_j)] by central differences of the flux
      auto flux = [&](double x, double y) { return mu(x, y) * (d(i, j, x, y) + d(j, i, x, y)); };
      diff +=
          j == 0 ? (flux(X + h, Y) - flux(X - h, Y)) / (2 * h) : (flux(X, Y + h) - flux(X, Y - h)) / (2 * h);
    }
    const double expected = dudt + conv - diff + d(2, i, X, Y);
    EXPECT_NEAR(f[i], expected, 1e-5 * (1 + std::fabs(expected)));
  }
}

TEST(HricFaceValue, ADDerivativeMatchesFiniteDifferencesOnEveryBranch) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u01(0, 1), ug(-3, 3), uco(0, 1);
  HricFaceValue h;
  const double d[2] = {0.1, 0.03};
  int checked = 0;
  for (int sample = 0; sample < 2000; ++sample) {
    const double x[5] = {u01(gen), u01(gen), ug(gen), ug(gen), uco(gen)};
    ADReal v[5];
    for (int k = 0; k < 5; ++k) v[k] = ADReal(5, k, x[k]);
    const ADReal f = h.faceValue(v[0], v[1], &v[2], d, 2, 0.5, v[4]);
    for (int k = 0; k < 5; ++k) {
      double xp[5], xm[5];
      std::copy(x, x + 5, xp);
      std::copy(x, x + 5, xm);
      const double e = 1e-7;
      xp[k] += e;
      xm[k] -= e;
      const double fp = h.faceValue(xp[0], xp[1], &xp[2], d, 2, 0.5, xp[4]);
      const double fm = h.faceValue(xm[0], xm[1], &xm[2], d, 2, 0.5, xm[4]);
      const double f0 = h.faceValue(x[0], x[1], &x[2], d, 2, 0.5, x[4]);
      // skip samples that straddle a switch: one-sided differences disagree there
      if (std::fabs((fp - f0) - (f0 - fm)) > 1e-9) continue;
      ++checked;
      ASSERT_NEAR(f.dx(k), (fp - fm) / (2 * e), 1e-5 * (1 + std::fabs(f.dx(k))))
          << "sample " << sample << " input " << k;
    }
  }
  EXPECT_GT(checked, 5000);
}

// Where the donor equals the acceptor (both clipped to 1 beside an interface, say), the sharp scheme has
// a corner: its one-sided slopes in the donor value differ by the blend weight. The rounded corners of
// -vof_hric_smoothing make them agree, and keep the face value between donor and acceptor.
TEST(HricFaceValue, SmoothingRoundsTheCornersWhereDonorEqualsAcceptor) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u01(0, 1), ug(-3, 3), uco(0, 0.6);
  const double d[2] = {0.1, 0.03};
  HricFaceValue sharp, smooth;
  smooth.smoothing = 0.1;
  // difference of the one-sided slopes in the donor value at donor = acceptor = c
  auto cornerJump = [&d](const HricFaceValue &h, double c, const double *grad, double co) {
    const double e = 1e-7, f0 = h.faceValue(c, c, grad, d, 2, 0.5, co);
    return std::fabs((h.faceValue(c + e, c, grad, d, 2, 0.5, co) - f0) / e -
                     (f0 - h.faceValue(c - e, c, grad, d, 2, 0.5, co)) / e);
  };
  double worstSharp = 0, worstSmooth = 0;
  for (int sample = 0; sample < 2000; ++sample) {
    const double c = u01(gen), grad[2] = {ug(gen), ug(gen)}, co = uco(gen);
    worstSharp = std::max(worstSharp, cornerJump(sharp, c, grad, co));
    worstSmooth = std::max(worstSmooth, cornerJump(smooth, c, grad, co));
    const double cD = u01(gen), cA = u01(gen), cf = smooth.faceValue(cD, cA, grad, d, 2, 0.5, co);
    ASSERT_GE(cf, std::min(cD, cA) - 1e-14);
    ASSERT_LE(cf, std::max(cD, cA) + 1e-14);
  }
  EXPECT_GT(worstSharp, 0.5) << "the sharp corner";
  // C1: the one-sided slopes differ by e f'' only (measured 5.6e-5 with steps e = 1e-7), against a
  // corner's jump of the order of the blend weight
  EXPECT_LT(worstSmooth, 1e-4) << "rounded";
}

// Table 2.1 against the thesis' own numbers (ch. 2 digest section 1.3), nu = 1e-6 m^2/s.
TEST(ResistanceLaw, ReproducesTheThesisCoefficients) {
  ResistanceParameters engelund;
  engelund.law = ResistanceLaw::Engelund; // glass beads, Liu et al. dam break
  engelund.alpha = 1000, engelund.beta = 0.25, engelund.d50 = 3e-3;
  ResistanceCoefficients c = Resistance(engelund, 0.39, 1e-6, 9.81);
  EXPECT_NEAR(c.linear, 64.667, 1e-3);
  EXPECT_NEAR(c.quadratic, 334.210, 1e-3);
  ResistanceParameters ergun; // inclined rockfill dam: thesis A~ = 0.26, B~ = 180.93
  ergun.law = ResistanceLaw::Ergun;
  ergun.alpha = 150, ergun.beta = 1.75, ergun.d50 = 3.504e-2;
  c = Resistance(ergun, 0.4052, 1e-6, 9.81);
  EXPECT_NEAR(c.linear, 0.2632, 1e-4);
  EXPECT_NEAR(c.quadratic, 180.93, 1e-2);
  ResistanceParameters vanGent; // crushed rocks: B~ = 146.95 (the printed A~ = 12.87 is not reproducible)
  vanGent.law = ResistanceLaw::VanGent;
  vanGent.alpha = 1000, vanGent.beta = 1.1, vanGent.d50 = 1.59e-2;
  EXPECT_NEAR(Resistance(vanGent, 0.49, 1e-6, 9.81).quadratic, 146.95, 1e-2);
  ResistanceParameters permeameter; // CEDEX permeameter: A~ = n g A*, B~ = n g B*
  permeameter.law = ResistanceLaw::HydraulicGradient;
  permeameter.hydraulicA = 0.2729, permeameter.hydraulicB = 29.766;
  c = Resistance(permeameter, 0.4133, 1e-6, 9.81);
  EXPECT_NEAR(c.linear, 1.10647, 1e-5);
  EXPECT_NEAR(c.quadratic, 120.685, 1e-3);
  EXPECT_FALSE(CheckResistance(ergun).size());
  ergun.d50 = 0;
  EXPECT_TRUE(CheckResistance(ergun).size()) << "a grain law without D50 must be refused";
}

TEST(PorousZone, SignedDistanceOfBoxAndPolygon) {
  PorousZone box;
  const double b[4] = {0.3, 0.59, 0, 0.58};
  std::copy(b, b + 4, box.box);
  const double in[2] = {0.35, 0.2}, out[2] = {0.2, 0.2}, corner[2] = {0.2, 0.7};
  EXPECT_NEAR(box.signedDistance(in, 2), 0.05, 1e-14);
  EXPECT_NEAR(box.signedDistance(out, 2), -0.1, 1e-14);
  EXPECT_NEAR(box.signedDistance(corner, 2), -std::hypot(0.1, 0.12), 1e-14);
  PorousZone trapezoid; // clockwise on purpose: orientation must not matter
  trapezoid.shape = PorousZone::Polygon;
  trapezoid.vertices = {0, 0, 0.5, 1, 1.5, 1, 2, 0};
  const double mid[2] = {1, 0.5}, above[2] = {1, 1.2};
  EXPECT_NEAR(trapezoid.signedDistance(mid, 2), 0.5, 1e-14);
  EXPECT_NEAR(trapezoid.signedDistance(above, 2), -0.2, 1e-14);
}
