// Per-pixel jitter in [0, 1): the hash of CpuRayCaster's pixelJitter, bit for bit, so the GPU
// offsets each ray's first sample exactly as the CPU does (no wood-grain artefacts).
float pixelJitter(ivec2 pixel) {
    uint h = uint(pixel.x) * 0x8da6b343u ^ uint(pixel.y) * 0xd8163841u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (1.0 / 16777216.0);
}
