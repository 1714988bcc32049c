#pragma once
// Chandrasekhar's H-function for isotropic scattering in a semi-infinite medium. Multiple
// scattering multiplies the single-scattered radiance of a lit half-space by H(mu) H(mu0) exactly
// (Chandrasekhar 1960), which the template estimate uses as its multiple-scattering gain.

namespace diaphane {

/// H(mu) for single-scattering albedo in [0, 1], by iterating the H-equation on a Gauss-Legendre
/// grid; exact to about 1e-6.
double chandrasekharH(double mu, double albedo);

/// The mean of H over mu in [0, 1], in closed form: 2 (1 - sqrt(1 - albedo)) / albedo (the
/// H-function's zeroth moment).
double meanH(double albedo);

/// meanH(albedo)^2: the gain of multiple over single scattering of a lit half-space, averaged over
/// light and view directions (H(mu) H(mu0) averaged over both). It is 1 at albedo 0, 2.31 at
/// 0.9 and 4 at albedo 1.
float multipleScatteringGain(float albedo);

}  // namespace diaphane
