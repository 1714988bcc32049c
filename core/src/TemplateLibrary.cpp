#include "core/TemplateLibrary.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/TemplateGenerator.h"

namespace diaphane {

std::size_t MaterialTemplates::packedBytes() const {
    std::size_t n = 0;
    for (const auto& p : packed) n += p.bytes();
    return n;
}

std::size_t MaterialTemplates::floatBytes() const {
    std::size_t n = 0;
    for (const auto& t : templates) n += diaphane::floatBytes(t);
    return n;
}

std::size_t TemplateSet::packedBytes() const {
    std::size_t n = 0;
    for (const auto& m : perMaterial) n += m ? m->packedBytes() : 0;
    return n;
}

std::size_t TemplateSet::templateCount() const {
    std::size_t n = 0;
    for (const auto& m : perMaterial) n += m ? m->templates.size() : 0;
    return n;
}

TemplateParams templateParams(const Material& m, int index) {
    TemplateParams p;
    p.opacity = m.opacity;
    p.albedo = m.albedo;
    p.refractiveIndex = m.refractiveIndex;
    p.initialLights = m.templates.initialLights;
    p.threshold = m.templates.threshold;
    p.seed = m.templates.seed + std::uint32_t(index);
    p.mergeGrid = m.templates.mergeGrid;
    return p;
}

bool materialNeedsTemplates(const Material& m, const Histogram& histogram,
                            const TransferFunction& tf) {
    if (!m.visible || !(m.opacity > 0.0f)) return false;
    const double lo = m.lower - 0.5 * m.edge, hi = m.upper + 0.5 * m.edge;
    if (histogram.countInRange(lo, hi) == 0) return false;
    // Visible through the transfer function somewhere in the interval: its ends or a point inside.
    float tfMax = std::max(tf.opacityAt(lo), tf.opacityAt(hi));
    for (const OpacityPoint& p : tf.opacityPoints()) {
        if (p.scalar >= lo && p.scalar <= hi) tfMax = std::max(tfMax, p.opacity);
    }
    return tfMax > 0.0f;
}

namespace {

std::uint64_t materialKey(const Material& m) {
    std::uint64_t h = templateParams(m, 0).hash();
    h ^= std::uint64_t(std::max(m.templates.count, 1)) * 0x9e3779b97f4a7c15ULL;
    return h;
}

std::shared_ptr<const MaterialTemplates> generate(const Material& m, std::uint64_t key) {
    const auto start = std::chrono::steady_clock::now();
    auto out = std::make_shared<MaterialTemplates>();
    out->key = key;
    const int count = std::max(m.templates.count, 1);
    for (int i = 0; i < count; ++i) {
        out->templates.push_back(generateTemplate(templateParams(m, i)));
        out->packed.push_back(packTemplate(out->templates.back()));
        for (const Photon& p : out->templates.back().photons) {
            out->largestExtent = std::max(out->largestExtent, glm::length(p.offset));
        }
    }
    out->generationMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace

TemplateLibrary::UpdateStats TemplateLibrary::update(const std::vector<Material>& materials,
                                                     const Histogram& histogram,
                                                     const TransferFunction& tf) {
    const auto start = std::chrono::steady_clock::now();
    const std::shared_ptr<const TemplateSet> previous = current();
    auto next = std::make_shared<TemplateSet>();
    next->perMaterial.resize(materials.size());
    UpdateStats stats;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const Material& m = materials[i];
        if (!materialNeedsTemplates(m, histogram, tf)) {
            stats.skipped.push_back(int(i));
            continue;
        }
        const std::uint64_t key = materialKey(m);
        // Reuse by key from any slot, so reordering or inserting materials regenerates nothing.
        std::shared_ptr<const MaterialTemplates> found;
        for (const auto& old : previous->perMaterial) {
            if (old && old->key == key) found = old;
        }
        if (found) {
            next->perMaterial[i] = found;
            stats.reused.push_back(int(i));
        } else {
            next->perMaterial[i] = generate(m, key);
            stats.regenerated.push_back(int(i));
        }
    }
    stats.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard<std::mutex> lock(mutex_);
    current_ = std::move(next);
    return stats;
}

std::shared_ptr<const TemplateSet> TemplateLibrary::current() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return current_;
}

}  // namespace diaphane
