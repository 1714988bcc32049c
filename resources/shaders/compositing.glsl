// Front-to-back compositing with opacity correction (METHOD.md §7), as CpuRayCaster::castRay:
// a segment of optical depth x = sigma_t * length has opacity alpha = 1 - exp(-x), adds
// T * alpha * scattered to the colour and multiplies the transmittance T by exp(-x).

// 1 - exp(-x) without cancellation for tiny x (the CPU uses -expm1(-x) in double), so thousands
// of tiny steps still sum to Beer-Lambert.
float opacityOfDepth(float x) {
    return x < 1e-3 ? x * (1.0 - x * (0.5 - x * (1.0 / 6.0))) : 1.0 - exp(-x);
}

void composite(inout vec3 C, inout float T, float opticalDepth, vec3 scattered) {
    C += (T * opacityOfDepth(opticalDepth)) * scattered;
    T *= exp(-opticalDepth);
}
