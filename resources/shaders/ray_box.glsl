// The ray parameter interval [t0, t1] inside the box [lo, hi] (slab method), as CpuRayCaster's
// clipToBox; false when the ray misses. t starts at 0: a ray from inside the box starts there.
bool clipToBox(vec3 o, vec3 d, vec3 lo, vec3 hi, out float t0, out float t1) {
    t0 = 0.0;
    t1 = 3.0e38;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < lo[a] || o[a] > hi[a]) return false;
            continue;
        }
        float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) {
            const float s = ta;
            ta = tb;
            tb = s;
        }
        t0 = max(t0, ta);
        t1 = min(t1, tb);
    }
    return t0 < t1;
}
