// core/Chandrasekhar.h: the multiple-scattering gain of a lit half-space, meanH(albedo)^2.
// meanH = 2 (1 - sqrt(1 - c)) / c, written as 2 / (1 + sqrt(1 - c)): the same value without the
// cancellation near c = 0, where float would lose it.
float meanH(float albedo) { return 2.0 / (1.0 + sqrt(1.0 - clamp(albedo, 0.0, 1.0))); }

float multipleScatteringGain(float albedo) {
    const float h = meanH(albedo);
    return h * h;
}
