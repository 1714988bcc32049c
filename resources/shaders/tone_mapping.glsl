// Image::toSrgb8's tone mapping: exposure, the background behind the premultiplied image (or
// un-premultiplied for a transparent background), then the sRGB curve of srgbEncode.
float srgbEncode(float x) {
    x = clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * pow(x, 1.0 / 2.4) - 0.055;
}

vec4 toneMap(vec4 p, float exposure, vec3 background, bool transparentBackground) {
    const float a = clamp(p.a, 0.0, 1.0);
    vec3 c = exposure * p.rgb;
    if (transparentBackground) {
        if (a > 0.0) c /= a;
    } else {
        c += (1.0 - a) * background;
    }
    return vec4(srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b), transparentBackground ? a : 1.0);
}
