#include "core/Presets.h"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "core/ModalityInference.h"

namespace diaphane {
namespace {

// The scalar below which a fraction q of the voxels lie.
double percentile(const Histogram& h, double q) {
    std::uint64_t total = 0;
    for (auto c : h.counts) total += c;
    if (total == 0) return h.lower;
    const double want = q * double(total);
    double sum = 0.0;
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        if (sum + double(h.counts[b]) >= want) {
            const double f = h.counts[b] ? (want - sum) / double(h.counts[b]) : 0.0;
            return h.lower + (double(b) + f) * h.binWidth();
        }
        sum += double(h.counts[b]);
    }
    return h.upper;
}

double otsu(const Histogram& h) {
    double total = 0.0, sumAll = 0.0;
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        total += double(h.counts[b]);
        sumAll += double(b) * double(h.counts[b]);
    }
    if (total == 0.0) return h.lower;
    double best = -1.0, wB = 0.0, sumB = 0.0;
    std::size_t split = 0;
    for (std::size_t b = 0; b + 1 < h.counts.size(); ++b) {
        wB += double(h.counts[b]);
        sumB += double(b) * double(h.counts[b]);
        const double wF = total - wB;
        if (wB == 0.0 || wF == 0.0) continue;
        const double mB = sumB / wB, mF = (sumAll - sumB) / wF;
        const double between = wB * wF * (mB - mF) * (mB - mF);
        if (between > best) {
            best = between;
            split = b;
        }
    }
    return h.lower + double(split + 1) * h.binWidth();
}

// The scalar below which a fraction q of the voxels above `from` lie: percentiles of the
// foreground, so that the share of background (air, outside the field of view) does not move
// them.
double foregroundPercentile(const Histogram& h, double from, double q) {
    Histogram fg = h;
    const double w = h.binWidth();
    for (std::size_t b = 0; b < fg.counts.size(); ++b) {
        if (h.lower + double(b + 1) * w <= from) fg.counts[b] = 0;
    }
    return percentile(fg, q);
}

// Presets placed on the histogram rather than at fixed values: MR signal has no units, so
// tissue is found by its rank among the foreground voxels (above Otsu's threshold).
std::vector<Material> histogramPresetMaterials(std::string_view preset, const Volume& volume) {
    const Histogram h = volume.histogram(1024);
    const double t = otsu(h);
    const double w = h.binWidth();
    auto at = [&](double q) { return std::max(foregroundPercentile(h, t, q), t + w); };
    const double top = std::max(percentile(h, 0.999), t + 2 * w);
    const glm::vec3 soft(0.85f, 0.55f, 0.50f), pale(0.95f, 0.9f, 0.82f), white(1.0f);
    if (preset == "mr-brain") {
        // T1 head: the brain (the middle of the foreground: grey and white matter) visible,
        // the darker skin, muscle and CSF a faint veil, and the brightest voxels (scalp fat,
        // marrow, vessels) left out so that they do not wrap the brain in a white shell.
        const double low = at(0.35), high = std::max(at(0.93), low + 2 * w);
        const double edge = 0.08 * (high - t);
        // The ramp starts at the threshold, so the background below it stays empty.
        return {makeMaterial("outer tissue", t + 0.5 * edge, low, edge, 0.002f, soft, 0.9f, 1.38f),
                makeMaterial("brain", low, high, edge, 0.015f, pale, 0.9f, 1.40f)};
    }
    if (preset == "mr-body") {
        // Body MR: organs and muscle (the middle of the foreground) faint, the brightest tenth
        // (fat, fluid, contrast) denser.
        const double mid = at(0.2), bright = std::max(at(0.9), mid + 2 * w);
        const double edge = 0.05 * (bright - t);
        return {makeMaterial("tissue", mid, bright, edge, 0.01f, soft, 0.9f, 1.38f),
                makeMaterial("bright tissue", bright, std::max(top, bright + w), edge, 0.15f, pale,
                             0.9f, 1.40f)};
    }
    if (preset == "pet") {
        // PET: the body's low uptake as a faint haze, the hottest percent of the foreground
        // (tumours, brain, bladder, heart) as glowing hot spots.
        const double body = at(0.5), hot = std::max(at(0.99), body + 2 * w);
        const double edge = 0.05 * (hot - t);
        return {makeMaterial("body", body, hot, edge, 0.002f, glm::vec3(0.6f, 0.65f, 0.8f), 0.9f,
                             1.38f),
                makeMaterial("hot spots", hot, std::max(volume.valueRange().y, hot + w), edge, 0.6f,
                             glm::vec3(1.0f, 0.6f, 0.15f), 0.9f, 1.38f)};
    }
    // Other scalar data: the foreground from Otsu's threshold to the top percentile.
    const double edge = 0.1 * (top - t);
    return {makeMaterial("foreground", t + 0.5 * edge, top + edge, edge, 0.1f, white, 0.9f, 1.4f)};
}

}  // namespace

const std::vector<std::string>& presetNames() {
    static const std::vector<std::string> names = {"ct-bone", "ct-skin", "ct-lung", "mr-brain",
                                                   "mr-body", "pet",     "color",   "scalar"};
    return names;
}

std::string choosePreset(const Volume& volume, std::string_view modality, bool brain) {
    if (volume.isColor()) return "color";
    if (modality == "CT") return "ct-bone";
    if (modality == "MR") return brain ? "mr-brain" : "mr-body";
    if (modality == "PT") return "pet";
    if (modality.empty() && looksLikeHounsfield(volume)) return "ct-bone";
    return "scalar";
}

std::string presetMismatch(std::string_view preset, const Volume& volume,
                           std::string_view modality) {
    const std::string name(preset);
    if (preset == "color") {
        if (volume.isColor()) return {};
        return "the color preset is for colour (RGB) data, and this volume is scalar (" +
               std::string(scalarTypeName(volume.type())) + ")";
    }
    if (volume.isColor()) {
        return "the " + name +
               " preset is for scalar data, and this volume is colour (RGB): " + "use color";
    }
    if (preset.rfind("ct-", 0) == 0) {
        if (!modality.empty() && modality != "CT") {
            return "the " + name + " preset is in Hounsfield units, for CT, and this series is " +
                   modalityTitle(modality);
        }
        const glm::dvec2 range = volume.valueRange();
        if (modality.empty() && range.x > -500.0) {
            char values[96];
            std::snprintf(values, sizeof values, "%.6g to %.6g", range.x, range.y);
            return "the " + name + " preset is in Hounsfield units, for CT, and this volume's " +
                   "values (" + values + ") never reach air (-1000 HU)";
        }
    }
    return {};
}

bool boundsAbove(const Volume& volume, double threshold, glm::dvec3& lo, glm::dvec3& hi) {
    if (volume.isColor() || volume.empty()) return false;
    const glm::ivec3 d = volume.dims();
    glm::ivec3 a(d), b(-1);
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                if (volume.scalar(i, j, k) > threshold) {
                    a = glm::min(a, glm::ivec3(i, j, k));
                    b = glm::max(b, glm::ivec3(i, j, k));
                }
            }
    if (b.x < 0) return false;
    lo = glm::dvec3(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 voxel((c & 1 ? b.x : a.x) + (c & 1 ? 0.5 : -0.5),
                               (c & 2 ? b.y : a.y) + (c & 2 ? 0.5 : -0.5),
                               (c & 4 ? b.z : a.z) + (c & 4 ? 0.5 : -0.5));
        const glm::dvec3 w = volume.worldFromVoxel(voxel);
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    return true;
}

double otsuThreshold(const Volume& volume) { return otsu(volume.histogram(256)); }

std::vector<Material> presetMaterials(std::string_view preset, const Volume& volume) {
    const glm::vec3 bone(0.95f, 0.92f, 0.85f), soft(0.85f, 0.45f, 0.40f), fat(0.9f, 0.78f, 0.5f);
    const glm::vec3 skin(0.9f, 0.7f, 0.6f), white(1.0f);
    // Opacities are per reference step (the smallest voxel spacing, about 0.5-1 mm for CT), so
    // tissue that fills the body must be very faint to let bone show through.
    if (preset == "ct-bone") {
        return {makeMaterial("fat", -150, -50, 40, 0.002f, fat, 0.9f, 1.46f),
                makeMaterial("soft tissue", -50, 180, 40, 0.004f, soft, 0.9f, 1.38f),
                makeMaterial("bone", 250, 3100, 150, 0.7f, bone, 0.95f, 1.55f)};
    }
    if (preset == "ct-skin") {
        return {makeMaterial("skin", -400, 180, 100, 0.35f, skin, 0.9f, 1.40f),
                makeMaterial("bone", 250, 3100, 150, 0.9f, bone, 0.95f, 1.55f)};
    }
    if (preset == "ct-lung") {
        return {
            makeMaterial("lung", -900, -500, 100, 0.02f, glm::vec3(0.8f, 0.5f, 0.5f), 0.9f, 1.1f),
            makeMaterial("soft tissue", -50, 180, 40, 0.002f, soft, 0.9f, 1.38f),
            makeMaterial("bone", 250, 3100, 150, 0.5f, bone, 0.95f, 1.55f)};
    }
    if (preset == "color") {
        // Luminance of the data colour; masked background is black and falls below. Tints are
        // white so that the cryosection's own colours show.
        return {makeMaterial("tissue", 14, 255, 8, 0.3f, white, 0.9f, 1.40f)};
    }
    if (preset == "mr-brain" || preset == "mr-body" || preset == "pet" || preset == "scalar") {
        return histogramPresetMaterials(preset, volume);
    }
    throw Error("unknown preset '" + std::string(preset) + "'");
}

}  // namespace diaphane
