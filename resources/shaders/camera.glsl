// Camera::rayThrough: the world-space ray through a continuous pixel position, (0, 0) the
// top-left corner of the image and pixel centres at +0.5.
#include "frame.glsl"

struct Ray {
    vec3 origin;     // world, mm
    vec3 direction;  // world, unit
};

Ray rayThrough(vec2 pixel) {
    const float u = 2.0 * pixel.x / float(uImage.x) - 1.0;
    const float v = 1.0 - 2.0 * pixel.y / float(uImage.y);
    const float t = uProjection.x, aspect = uProjection.y;
    Ray ray;
    if (uProjection.z == 0.0) {
        ray.origin = uEye.xyz;
        ray.direction = normalize(uForward.xyz + (u * t * aspect) * uRight.xyz + (v * t) * uUp.xyz);
    } else {
        ray.origin = uEye.xyz + (u * t * aspect) * uRight.xyz + (v * t) * uUp.xyz;
        ray.direction = uForward.xyz;
    }
    return ray;
}
