// The rolling hold's body force (thesis 6.8-6.11, ch. 6 digest scene S0): the literal form against the
// printed closed form, the non-inertial form and the Coriolis term against the acceleration of a material
// point of the rolling hold, differentiated in time from its trajectory in the fixed frame.
#include "models/frame/CoriolisTerm.hpp"
#include "models/frame/RollingFrameForce.hpp"
#include "models/frame/RollingFramePotential.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <random>

using namespace holdfast;

namespace {

constexpr double kG = 9.81, kDeg = M_PI / 180;

RollingFrameForce Hold(FrameForm form) {
  RollingFrameForce f;
  f.form = form;
  f.gravity = kG;
  f.centre[0] = 16.13; // the thesis' rotation centre (ship's centre of gravity) [m]
  f.centre[1] = 7.6;
  return f;
}

// (6.11) as printed, with (6.8)-(6.10).
void ThesisForce(double A, double T, double t, const double *x, double *b) {
  const double a = A * std::sin(2 * M_PI * t / T), w = 2 * M_PI / T * A * std::cos(2 * M_PI * t / T),
               wd = -std::pow(2 * M_PI / T, 2) * A * std::sin(2 * M_PI * t / T);
  const double r1 = x[0] - 16.13, r2 = x[1] - 7.6;
  b[0] = std::cos(a) * (wd * r2 + w * w * r1) + std::sin(a) * (kG + wd * r1 - w * w * r2);
  b[1] = std::sin(a) * (wd * r2 + w * w * r1) + std::cos(a) * (-kG - wd * r1 + w * w * r2);
}

double RelativeError(const double *b, const double *ref) {
  return std::hypot(b[0] - ref[0], b[1] - ref[1]) / std::hypot(ref[0], ref[1]);
}

} // namespace

TEST(RollingFrame, LiteralFormIsThePrintedClosedFormAtRandomPointsAndTimes) {
  const RollingFrameForce f = Hold(FrameForm::Literal);
  std::mt19937 gen(61);
  std::uniform_real_distribution<double> ux(0, 32.26), uy(0, 13.71), ut(0, 100);
  const double cases[][2] = {{2, 10}, {5, 10}, {10, 15}, {20, 18}}; // the thesis' A_R [deg], T_R [s]
  double worst = 0;
  for (const auto &c : cases) {
    const PrescribedRoll roll{c[0] * kDeg, c[1]};
    for (int i = 0; i < 2000; ++i) {
      const double x[2] = {ux(gen), uy(gen)}, t = ut(gen);
      double b[2], ref[2];
      f.at(x, roll.at(t), b);
      ThesisForce(c[0] * kDeg, c[1], t, x, ref);
      worst = std::max(worst, RelativeError(b, ref));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(RollingFrame, LiteralFormAtZeroAndAQuarterPeriod) {
  const RollingFrameForce f = Hold(FrameForm::Literal);
  const double A = 10 * kDeg, T = 15, w0 = 2 * M_PI * A / T, x[2] = {30.0, 1.0}, r1 = 30 - 16.13,
               r2 = 1 - 7.6;
  const PrescribedRoll roll{A, T};
  double b[2];
  f.at(x, roll.at(0.0), b); // alpha = 0, omega = w0, omegadot = 0
  EXPECT_NEAR(b[0], w0 * w0 * r1, 1e-14);
  EXPECT_NEAR(b[1], -kG + w0 * w0 * r2, 1e-13);
  f.at(x, roll.at(T / 4), b); // alpha = A, omega = 0, omegadot = -(2 pi / T)^2 A
  const double wd = -std::pow(2 * M_PI / T, 2) * A;
  EXPECT_NEAR(b[0], std::cos(A) * wd * r2 + std::sin(A) * (kG + wd * r1), 1e-13);
  EXPECT_NEAR(b[1], std::sin(A) * wd * r2 + std::cos(A) * (-kG - wd * r1), 1e-13);
}

// A point at rest in the hold at r from the centre is at X(t) = x_c + R(theta(t)) r in the fixed frame.
// Its acceleration there is the force per unit mass g - (its inertial acceleration) away from gravity; seen
// from the hold, R(-theta)(g - X''), which the non-inertial form must give (second differences in time).
TEST(RollingFrame, NonInertialFormIsTheApparentForceOnAPointAtRestInTheHold) {
  const RollingFrameForce f = Hold(FrameForm::NonInertial);
  const PrescribedRoll roll{10 * kDeg, 15};
  std::mt19937 gen(62);
  std::uniform_real_distribution<double> ux(0, 32.26), uy(0, 13.71), ut(0, 60);
  auto position = [&](double t, const double *r, double *X) {
    const double th = roll.at(t).angle;
    X[0] = std::cos(th) * r[0] - std::sin(th) * r[1];
    X[1] = std::sin(th) * r[0] + std::cos(th) * r[1];
  };
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const double x[2] = {ux(gen), uy(gen)}, r[2] = {x[0] - 16.13, x[1] - 7.6}, t = ut(gen), h = 1e-3;
    double Xm[2], X0[2], Xp[2];
    position(t - h, r, Xm);
    position(t, r, X0);
    position(t + h, r, Xp);
    const double a[2] = {(Xp[0] - 2 * X0[0] + Xm[0]) / (h * h), (Xp[1] - 2 * X0[1] + Xm[1]) / (h * h)};
    const double s[2] = {-a[0], -kG - a[1]}, th = roll.at(t).angle; // g - X'' in the fixed frame
    const double ref[2] = {std::cos(th) * s[0] + std::sin(th) * s[1],
                           -std::sin(th) * s[0] + std::cos(th) * s[1]};
    double b[2];
    f.at(x, roll.at(t), b);
    worst = std::max(worst, RelativeError(b, ref));
  }
  EXPECT_LT(worst, 1e-7); // the second difference's truncation, O(h^2) of the roll's fourth derivative
}

// A point moving with velocity v relative to the hold: its relative acceleration is the apparent force
// plus the Coriolis part -2 omega e3 x v, which CoriolisTerm puts into the momentum rows as -rho times it.
TEST(RollingFrame, CoriolisTermIsMinusRhoTimesTheCoriolisAccelerationOfAMovingPoint) {
  const PrescribedRoll roll{5 * kDeg, 10};
  Layout layout;
  layout.add("velocity", 2, FieldRole::Velocity);
  layout.add("pressure", 1, FieldRole::Pressure);
  const auto term = CoriolisTerm::create(layout, RollSource{roll});
  const RollingFrameForce f = Hold(FrameForm::NonInertial);
  std::mt19937 gen(63);
  std::uniform_real_distribution<double> uv(-2, 2), ut(0, 30), ux(0, 30);
  for (int i = 0; i < 100; ++i) {
    const double t = ut(gen), v[2] = {uv(gen), uv(gen)}, x0[2] = {ux(gen), ux(gen) / 2}, rho = 2050;
    // relative trajectory x(s) = x0 + v s: its fixed-frame acceleration at s = t, from second differences
    auto fixed = [&](double s, double *X) {
      const double th = roll.at(s).angle,
                   x[2] = {x0[0] + v[0] * (s - t) - 16.13, x0[1] + v[1] * (s - t) - 7.6};
      X[0] = std::cos(th) * x[0] - std::sin(th) * x[1];
      X[1] = std::sin(th) * x[0] + std::cos(th) * x[1];
    };
    const double h = 1e-3;
    double Xm[2], X0[2], Xp[2];
    fixed(t - h, Xm);
    fixed(t, X0);
    fixed(t + h, Xp);
    const double a[2] = {(Xp[0] - 2 * X0[0] + Xm[0]) / (h * h), (Xp[1] - 2 * X0[1] + Xm[1]) / (h * h)};
    const double th = roll.at(t).angle, s[2] = {-a[0], -kG - a[1]};
    // the relative acceleration needed for no force beyond gravity: the whole apparent force, in the hold
    const double apparent[2] = {std::cos(th) * s[0] + std::sin(th) * s[1],
                                -std::sin(th) * s[0] + std::cos(th) * s[1]};
    double b[2];
    f.at(x0, roll.at(t), b);
    const double coriolis[2] = {apparent[0] - b[0], apparent[1] - b[1]};
    const double U[3] = {v[0], v[1], 0}, zero[3] = {0, 0, 0};
    CellGeom c;
    PorousMaterial m;
    StepContext ctx;
    ctx.time = t;
    double force[2] = {0, 0};
    const FlowCell<double> cell{c, U, zero, nullptr, nullptr, nullptr, nullptr, 0.0, 0.0, rho, m, ctx, force};
    term->cellResidual(cell, nullptr);
    const double scale = 2 * std::fabs(roll.at(t).rate) * std::hypot(v[0], v[1]) + 1e-3;
    EXPECT_NEAR(force[0], -rho * coriolis[0], 1e-5 * rho * scale) << "t " << t;
    EXPECT_NEAR(force[1], -rho * coriolis[1], 1e-5 * rho * scale) << "t " << t;
  }
}

// The potential's difference is the work of b - g along the face segment: against Simpson's rule over it.
TEST(RollingFrame, PotentialDifferenceIsTheWorkAlongTheSegment) {
  for (FrameForm form : {FrameForm::Literal, FrameForm::NonInertial}) {
    const RollingFrameForce f = Hold(form);
    const PrescribedRoll roll{10 * kDeg, 15};
    const RollingFramePotential phi(f, RollSource{roll});
    std::mt19937 gen(64);
    std::uniform_real_distribution<double> ux(0, 32.26), ud(-0.5, 0.5), ut(0, 30);
    for (int i = 0; i < 200; ++i) {
      const double x[2] = {ux(gen), ux(gen) / 2}, d[2] = {ud(gen), ud(gen)};
      StepContext ctx;
      ctx.time = ut(gen);
      double work = 0;
      const int n = 8;
      for (int k = 0; k <= n; ++k) {
        const double s = (double)k / n, p[2] = {x[0] + s * d[0], x[1] + s * d[1]};
        double b[2];
        f.at(p, roll.at(ctx.time), b);
        const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        work += w / (3.0 * n) * (b[0] * d[0] + (b[1] + kG) * d[1]);
      }
      EXPECT_NEAR(phi.difference(x, d, (const double *)nullptr, ctx), -work, 1e-13 * (1 + std::fabs(work)));
    }
  }
}
