#include "BenchContext.h"

#include <algorithm>
#include <cmath>

#include "bench/FrameTiming.h"
#include "core/ImageMetrics.h"

namespace diaphane::bench {

std::string dimsText(glm::ivec3 d) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

void setErrors(ResultRow& r, const Image& image, const Image& reference, double noise) {
    const ImageComparison c = compareImages(image, reference);
    r.rmse = c.raw.rmse;
    r.rmseFit = c.fitted.rmse;
    r.rmseNoiseCorrected = std::sqrt(std::max(0.0, c.raw.rmse * c.raw.rmse - noise * noise));
    r.relMse = c.raw.relativeMse;
    r.psnr = c.raw.psnr;
    r.ssim = c.raw.ssim;
    r.ssimFit = c.fitted.ssim;
    r.exposureFit = c.exposureFit;
}

void timeAgainstUnlit(ResultRow& r, int frames, bool isUnlit, const std::function<void(int)>& frame,
                      const std::function<void(int)>& unlitFrame) {
    r.frames = frames;
    if (isUnlit) {
        const Timing t = timeFrames(frames, frame);
        r.msMedian = t.median();
        r.msMin = t.min();
        r.msMax = t.max();
        r.ratioToUnlit = 1.0;
        r.unlitMsMedian = r.msMedian;
        r.unlitMsMin = r.msMin;
        r.unlitMsMax = r.msMax;
        return;
    }
    const PairedTiming p = timeInterleaved(frames, frame, unlitFrame);
    r.msMedian = p.subject.median();
    r.msMin = p.subject.min();
    r.msMax = p.subject.max();
    r.ratioToUnlit = p.ratio();
    r.unlitMsMedian = p.baseline.median();
    r.unlitMsMin = p.baseline.min();
    r.unlitMsMax = p.baseline.max();
}

std::size_t floatBytesOf(const TemplateSet& set) {
    std::size_t n = 0;
    for (const auto& m : set.perMaterial) n += m ? m->floatBytes() : 0;
    return n;
}

double generationMsOf(const TemplateSet& set) {
    double ms = 0.0;
    for (const auto& m : set.perMaterial) ms += m ? m->generationMs : 0.0;
    return ms;
}

std::string resolutionName(int downsample) {
    return downsample == 1 ? "full" : downsample == 2 ? "half" : "quarter";
}

}  // namespace diaphane::bench
