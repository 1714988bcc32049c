#include "core/ScatterTemplate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace diaphane {

double TemplateParams::absorption() const {
    const double o = std::clamp(double(opacity), 0.0, 1.0);
    const double r = std::clamp(double(albedo), 0.0, 1.0);
    return o * (1.0 - r);
}

std::uint64_t TemplateParams::hash() const {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
    auto mix = [&h](const void* p, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (std::size_t i = 0; i < n; ++i) {
            h ^= b[i];
            h *= 1099511628211ULL;
        }
    };
    mix(&opacity, sizeof opacity);
    mix(&albedo, sizeof albedo);
    mix(&refractiveIndex, sizeof refractiveIndex);
    mix(&initialLights, sizeof initialLights);
    mix(&threshold, sizeof threshold);
    mix(&seed, sizeof seed);
    mix(&mergeGrid, sizeof mergeGrid);
    mix(&maxPhotons, sizeof maxPhotons);
    mix(&maxExtent, sizeof maxExtent);
    mix(&maxDepth, sizeof maxDepth);
    mix(&maxInteractions, sizeof maxInteractions);
    return h;
}

double ScatterTemplate::energySum() const {
    double s = 0.0;
    for (const Photon& p : photons) s += p.energy;
    return s;
}

double ScatterTemplate::largestShare() const {
    const double s = energySum();
    return photons.empty() || s <= 0.0 ? 0.0 : photons.front().energy / s;
}

double ScatterTemplate::meanDistance() const {
    double s = 0.0, w = 0.0;
    for (const Photon& p : photons) {
        s += double(p.energy) * glm::length(glm::dvec3(p.offset));
        w += p.energy;
    }
    return w > 0.0 ? s / w : 0.0;
}

PackedTemplate packTemplate(const ScatterTemplate& t) {
    PackedTemplate out;
    float maxCoord = 0.0f, maxEnergy = 0.0f;
    for (const Photon& p : t.photons) {
        maxCoord =
            std::max({maxCoord, std::abs(p.offset.x), std::abs(p.offset.y), std::abs(p.offset.z)});
        maxEnergy = std::max(maxEnergy, p.energy);
    }
    out.positionScale = maxCoord > 0.0f ? maxCoord : 1.0f;
    out.energyScale = maxEnergy > 0.0f ? maxEnergy : 1.0f;
    out.words.reserve(t.photons.size());
    for (const Photon& p : t.photons) {
        std::uint32_t w = 0;
        for (int a = 0; a < 3; ++a) {
            const long q = std::lround(p.offset[a] / out.positionScale * 127.0f);
            const auto b = std::uint8_t(std::int8_t(std::clamp(q, -127L, 127L)));
            w |= std::uint32_t(b) << (8 * a);
        }
        const long e = std::lround(std::sqrt(std::max(p.energy, 0.0f) / out.energyScale) * 255.0f);
        w |= std::uint32_t(std::clamp(e, 0L, 255L)) << 24;
        out.words.push_back(w);
    }
    return out;
}

Photon PackedTemplate::unpack(std::uint32_t w) const {
    Photon p;
    for (int a = 0; a < 3; ++a) {
        const auto q = std::int8_t(std::uint8_t((w >> (8 * a)) & 0xffu));
        p.offset[a] = float(q) / 127.0f * positionScale;
    }
    const float e = float(w >> 24) / 255.0f;
    p.energy = e * e * energyScale;
    return p;
}

}  // namespace diaphane
