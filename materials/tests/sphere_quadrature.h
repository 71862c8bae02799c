// Test support: deterministic random numbers, spherical cells and adaptive quadrature over them.
// Cells are rectangles in (z = cos theta, phi) (equal-area binning: the solid angle is
// dz dphi). The cubature itself runs in (theta, phi) with the Jacobian sin theta: a smooth
// function on the sphere is smooth in theta, whereas in z it has a sqrt(1 - z) singularity at
// the poles that defeats polynomial rules.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace tessera::mat::test {

inline constexpr double kPiD = 3.14159265358979323846;

// Fixed-seed uniform numbers in [0, 1).
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  float uniform() {
    // 24 random bits -> exactly representable float in [0, 1).
    return static_cast<float>(engine_() >> 40) * (1.0f / 16777216.0f);
  }
  glm::vec2 uniform2() {
    const float a = uniform();
    return {a, uniform()};
  }

 private:
  std::mt19937_64 engine_;
};

inline glm::vec3 directionFromZPhi(double z, double phi) {
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return glm::vec3(static_cast<float>(s * std::cos(phi)), static_cast<float>(s * std::sin(phi)),
                   static_cast<float>(z));
}

// A uniformly distributed unit direction (two of rng's numbers: z, then the azimuth).
inline glm::vec3 uniformSphere(Rng& rng) {
  const double z = 1.0 - 2.0 * rng.uniform();
  return directionFromZPhi(z, 2.0 * kPiD * rng.uniform());
}

inline glm::vec3 directionFromTheta(double thetaDegrees) {
  const double t = thetaDegrees * kPiD / 180.0;
  return glm::vec3(static_cast<float>(std::sin(t)), 0.0f, static_cast<float>(std::cos(t)));
}

// Adaptive cubature over a (z, phi) rectangle: a 4x4 Gauss-Legendre product rule in
// (theta, phi), refined into 2x2 sub-rectangles until the refined estimate agrees with the
// parent's to `tol` (absolute), each child getting half the tolerance. errorBound
// accumulates |refined - parent| of the accepted rectangles, an (over-)estimate of the
// remaining error of the returned value.
template <class F>
class CellIntegrator {
 public:
  // minDepth forced subdivisions keep a sharp peak from slipping between the nodes of a coarse
  // rule (which would make parent and children agree on a wrong value).
  CellIntegrator(const F& f, int maxDepth, int minDepth = 2)
      : f_(f), maxDepth_(maxDepth), minDepth_(minDepth) {}

  double integrate(double z0, double z1, double p0, double p1, double tol, double& errorBound) {
    const double t0 = std::acos(std::clamp(z1, -1.0, 1.0));
    const double t1 = std::acos(std::clamp(z0, -1.0, 1.0));
    return refine(t0, t1, p0, p1, rule(t0, t1, p0, p1), tol, 0, errorBound);
  }

 private:
  // Integral of f sin(theta) over [t0, t1] x [p0, p1].
  double rule(double t0, double t1, double p0, double p1) const {
    static const double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                0.8611363115940526};
    static const double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                0.3478548451374538};
    const double ht = 0.5 * (t1 - t0), hp = 0.5 * (p1 - p0);
    const double ct = 0.5 * (t1 + t0), cp = 0.5 * (p1 + p0);
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double theta = ct + ht * x[i];
      const double z = std::cos(theta), jacobian = std::sin(theta);
      for (int j = 0; j < 4; ++j) {
        sum += w[i] * w[j] * jacobian * f_(directionFromZPhi(z, cp + hp * x[j]));
      }
    }
    return sum * ht * hp;
  }

  double refine(double t0, double t1, double p0, double p1, double parent, double tol, int depth,
                double& errorBound) {
    const double tm = 0.5 * (t0 + t1), pm = 0.5 * (p0 + p1);
    const double q[4] = {rule(t0, tm, p0, pm), rule(tm, t1, p0, pm), rule(t0, tm, pm, p1),
                         rule(tm, t1, pm, p1)};
    const double fine = q[0] + q[1] + q[2] + q[3];
    const double diff = std::abs(fine - parent);
    if ((diff <= tol && depth >= minDepth_) || depth >= maxDepth_) {
      errorBound += diff;
      return fine;
    }
    const double childTol = 0.5 * tol;  // lets discontinuities along curves converge
    return refine(t0, tm, p0, pm, q[0], childTol, depth + 1, errorBound) +
           refine(tm, t1, p0, pm, q[1], childTol, depth + 1, errorBound) +
           refine(t0, tm, pm, p1, q[2], childTol, depth + 1, errorBound) +
           refine(tm, t1, pm, p1, q[3], childTol, depth + 1, errorBound);
  }

  const F& f_;
  int maxDepth_;
  int minDepth_;
};

// Integral of f over the whole sphere (or the upper hemisphere) on a zRes x phiRes grid of
// top-level cells, each refined adaptively.
template <class F>
double integrateSphere(const F& f, bool upperOnly, int zRes, int phiRes, double tolPerCell,
                       double& errorBound) {
  CellIntegrator<F> integrator(f, 10);
  const double zLo = upperOnly ? 0.0 : -1.0;
  double sum = 0.0;
  for (int i = 0; i < zRes; ++i) {
    for (int j = 0; j < phiRes; ++j) {
      sum += integrator.integrate(zLo + (1.0 - zLo) * i / zRes, zLo + (1.0 - zLo) * (i + 1) / zRes,
                                  2.0 * kPiD * j / phiRes, 2.0 * kPiD * (j + 1) / phiRes,
                                  tolPerCell, errorBound);
    }
  }
  return sum;
}

}  // namespace tessera::mat::test
