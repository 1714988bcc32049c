// Clipping::clipRay: narrows [t0, t1] (mm along the world-space primary ray) to the part inside
// the crop box and on the kept side of the clipping plane; false when nothing is kept. Primary
// rays only: shadow rays and templates still see the whole volume, as on the CPU.
#include "frame.glsl"

bool clipRay(vec3 origin, vec3 direction, inout float t0, inout float t1) {
    if (uCropMin.w != 0.0) {
        for (int a = 0; a < 3; ++a) {
            if (direction[a] == 0.0) {
                if (origin[a] < uCropMin[a] || origin[a] > uCropMax[a]) return false;
                continue;
            }
            float ta = (uCropMin[a] - origin[a]) / direction[a];
            float tb = (uCropMax[a] - origin[a]) / direction[a];
            if (ta > tb) {
                const float s = ta;
                ta = tb;
                tb = s;
            }
            t0 = max(t0, ta);
            t1 = min(t1, tb);
        }
    }
    if (uPlanePoint.w != 0.0) {
        const float side = dot(origin - uPlanePoint.xyz, uPlaneNormal.xyz);
        const float rate = dot(direction, uPlaneNormal.xyz);
        if (rate == 0.0) {
            if (side < 0.0) return false;
        } else if (rate > 0.0) {
            t0 = max(t0, -side / rate);
        } else {
            t1 = min(t1, -side / rate);
        }
    }
    return t0 < t1;
}
