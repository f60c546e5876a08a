#pragma once
// Viscosity at a face from the two cells': arithmetic (1 - lambda) mu_L + lambda mu_R, or harmonic
// 1/((1 - lambda)/mu_L + lambda/mu_R). Between a nearly rigid soil (mu ~ 1e9 Pa s) and air (1e-5 Pa s)
// the arithmetic mean glues the air to the soil through a face of 5e8 Pa s; the harmonic mean keeps the
// shear stress continuous across the face, as a series of two layers does.
namespace holdfast {

// FaceState: not a mean, the stress model at the face's own state (StressModel).
enum class FaceViscosityKind { Arithmetic, Harmonic, FaceState };
inline const char *const kFaceViscosityNames[] = {"arithmetic", "harmonic", "face"};

struct FaceViscosity {
  FaceViscosityKind kind = FaceViscosityKind::Arithmetic;

  template <class S> S average(const S &muL, const S &muR, double lambda) const {
    // (a state outside 0 <= c <= 1, which no Newton iterate has, could make a viscosity non-positive)
    if (kind == FaceViscosityKind::Arithmetic || value(muL) <= 0 || value(muR) <= 0)
      return (1.0 - lambda) * muL + lambda * muR;
    return 1.0 / ((1.0 - lambda) / muL + lambda / muR);
  }
};

} // namespace holdfast
