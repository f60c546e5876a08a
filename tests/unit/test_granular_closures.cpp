// Closures of the rigid-perfectly-plastic soil (thesis ch. 3) against the tables of the ch. 3 digest
// (sections 1.3 and 1.8, computed there from the thesis' formulas), and their AD derivatives against
// central differences. Criterion of the digest section 5.1: 1e-6 on the tables.
#include "models/flow/MixtureProperties.hpp"
#include "models/granular/GranularRheology.hpp"
#include <gtest/gtest.h>
#include <cmath>

using namespace holdfast;

TEST(DruckerPragerYield, PressureCoefficientsOfTheDigestTable) {
  struct Row {
    double phi, alpha, tanPhi, sinPhi;
  };
  const Row rows[] = {{19.8, 0.110813, 0.360022, 0.338738},
                      {25, 0.136858, 0.466308, 0.422618},
                      {30, 0.160128, 0.577350, 0.500000},
                      {45, 0.218218, 1.000000, 0.707107},
                      {65, 0.267673, 2.144507, 0.906308}};
  DruckerPragerYield y;
  for (const Row &r : rows) {
    y.frictionAngle = r.phi;
    y.criterion = YieldCriterion::DruckerPrager;
    EXPECT_NEAR(y.pressureCoefficient(), 3 * r.alpha, 3e-6) << r.phi; // the table rounds alpha to 1e-6
    y.criterion = YieldCriterion::Larese;
    EXPECT_NEAR(y.pressureCoefficient(), r.tanPhi, 1e-6) << r.phi;
    y.criterion = YieldCriterion::Ulrich;
    EXPECT_NEAR(y.pressureCoefficient(), r.sinPhi, 1e-6) << r.phi;
  }
  // the cohesive case, phi = 25 degrees, C = 5 kPa: k_c = 4402.38 Pa, C cos(phi) = 4531.54 Pa
  y.frictionAngle = 25;
  y.cohesion = 5000;
  y.criterion = YieldCriterion::DruckerPrager;
  EXPECT_NEAR(y.cohesionTerm(), 4402.38, 5e-3);
  y.criterion = YieldCriterion::Ulrich;
  EXPECT_NEAR(y.cohesionTerm(), 4531.54, 5e-3);
}

TEST(DruckerPragerYield, SmoothClipAtZeroPressure) {
  DruckerPragerYield y;
  y.frictionAngle = 25;
  y.clipWidth = 1;
  const double a = y.pressureCoefficient();
  EXPECT_NEAR(y.yieldStress(1e4), a * 1e4, 1e-9);        // far above the clip: exact
  EXPECT_NEAR(y.yieldStress(-1e4), 0.0, 1e-300);         // suction: no negative yield stress
  EXPECT_NEAR(y.yieldStress(0.0), std::log(2.0), 1e-15); // w log 2 at the kink
  y.clipWidth = 0;
  EXPECT_EQ(y.yieldStress(-5.0), 0.0);
}

TEST(RegularisedViscosity, PapanastasiouLimitsAndStressIdentity) {
  RegularisedViscosity r;
  r.mc = 1e5;
  r.viscosityMin = 1e-3;
  const double tau = 864.23; // base yield stress of the Bui collapse [Pa]
  // lambda_dot -> 0: mu -> mu_min + m_c tau_y
  EXPECT_NEAR(r.viscosity(tau, 0.0), 1e-3 + 1e5 * tau, 1e-6 * 1e5 * tau);
  // sqrt(J2) = mu lambda_dot = mu_min lambda_dot + tau_y (1 - exp(-m_c lambda_dot)), on both sides of
  // the series switch at m_c lambda_dot = 1e-3
  for (double ld : {1e-11, 5e-10, 9.99e-9, 1.001e-8, 1e-7, 1e-5, 1e-2, 10.0}) {
    const double stress = r.viscosity(tau, ld) * ld;
    const double exact = 1e-3 * ld + tau * (-std::expm1(-1e5 * ld));
    EXPECT_NEAR(stress, exact, 1e-9 * std::max(exact, 1e-12)) << ld;
  }
  r.form = Regularisation::Clipping;
  r.viscosityMax = 1e6;
  EXPECT_EQ(r.viscosity(tau, 0.0), 1e6);
  EXPECT_NEAR(r.viscosity(tau, 1.0), tau, 1e-12);
  EXPECT_EQ(r.viscosity(tau, 1e9), 1e-3);
}

TEST(PropertyInterpolation, ArctanRuleOfTheDigestTable) {
  const double c[8] = {0.01, 0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99};
  struct Row {
    double N, M, h[8];
  };
  const Row rows[] = {
      {25, -0.45, {0.037505, 0.296632, 0.593264, 0.779433, 0.871089, 0.938182, 0.975609, 0.997576}},
      {25, 0, {0.001025, 0.005350, 0.011397, 0.037796, 0.500000, 0.962204, 0.988603, 0.998975}},
      {5, 0, {0.004656, 0.024118, 0.050688, 0.154217, 0.500000, 0.845783, 0.949312, 0.995344}},
      {100, -0.45, {0.015808, 0.440476, 0.880952, 0.937811, 0.963186, 0.982258, 0.992988, 0.999303}}};
  PropertyInterpolation h;
  h.kind = InterpolationKind::Arctan;
  for (const Row &r : rows) {
    h.steepness = r.N;
    h.shift = r.M;
    EXPECT_NEAR(h.weight(0.0), 0.0, 1e-15);
    EXPECT_NEAR(h.weight(1.0), 1.0, 1e-15);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(h.weight(c[i]), r.h[i], 1e-6) << "N " << r.N << " M " << r.M;
  }
}

TEST(GranularRheology, AdDerivativesMatchCentralDifferences) {
  // mu(p, grad v) of the soil and rho(c), mu(c) of the arctan mixture: the AD derivatives the Jacobian
  // uses against central differences, at a flowing and at a nearly rigid state.
  GranularRheology g;
  g.yield.frictionAngle = 19.8;
  g.regularisation.mc = 1e5;
  MixtureProperties mix;
  mix.twoPhase = true;
  mix.densityHeavy = 2650;
  mix.interpolation.kind = InterpolationKind::Arctan;
  mix.interpolation.steepness = 25;
  mix.interpolation.shift = -0.45;
  for (double scale : {1.0, 1e-7}) { // strain rates ~1/s and ~1e-7/s (m_c lambda_dot ~ 1e-2)
    const double x[6] = {800.0, 0.6, scale * 0.3, scale * -0.7, scale * 0.2, scale * -0.3}; // p, c, grad v
    ADReal v[6];
    for (int k = 0; k < 6; ++k) v[k] = ADReal(6, k, x[k]);
    auto mu = [&](const auto *s) -> std::decay_t<decltype(s[0])> { // a value, not an expression template
      return mix.mu(s[1], g.viscosity(s[0], &s[2], 2));
    };
    const ADReal f = mu(v);
    for (int k = 0; k < 6; ++k) {
      double xp[6], xm[6];
      std::copy(x, x + 6, xp);
      std::copy(x, x + 6, xm);
      const double e = 1e-6 * std::max(std::fabs(x[k]), 1e-3 * scale);
      xp[k] += e;
      xm[k] -= e;
      const double fd = (mu(xp) - mu(xm)) / (2 * e);
      EXPECT_NEAR(f.dx(k), fd, 1e-6 * std::fabs(f.dx(k)) + 1e-12 * std::fabs(f.val()) / e)
          << "scale " << scale << " derivative " << k;
    }
    const ADReal cAD(1, 0, 0.6), rho = mix.rho(cAD);
    EXPECT_NEAR(rho.dx(0), mix.drhodc(0.6), 1e-9 * std::fabs(rho.dx(0)));
  }
}
