#include "bench/BenchPlan.h"

#include <algorithm>

namespace diaphane::bench {

BenchPlan BenchPlan::forMode(BenchMode mode) {
    BenchPlan p;
    switch (mode) {
        case BenchMode::Tiny:
            // The test's smoke run: every code path, tiny sizes, no claim about the numbers.
            p.modeName = "tiny";
            p.imageSize = 32;
            p.phantomSize = 24;
            p.frames = 5;
            p.referencePassSpp = 8;
            p.referenceMaxSpp = 16;
            p.referenceTargetNoise = 0.02;
            p.colorScenes = false;
            p.ctScene = false;
            p.scalingVolumeSizes = {16, 24};
            p.scalingImageSizes = {24, 32};
            p.regenerationRuns = 3;
            break;
        case BenchMode::Quick:
            // Sized so a cold run (references included) takes about 6 minutes on two idle cores.
            p.modeName = "quick";
            p.imageSize = 128;
            p.phantomSize = 96;
            p.referencePassSpp = 64;
            p.referenceMaxSpp = 1024;
            p.referenceTargetNoise = 0.003;
            p.scalingVolumeSizes = {64, 128, 256};
            p.scalingImageSizes = {64, 128, 256};
            p.scalingCachedDownsample = 4;
            break;
        case BenchMode::Full:
            p.modeName = "full";
            p.imageSize = 256;
            p.phantomSize = 128;
            p.referencePassSpp = 128;
            p.referenceMaxSpp = 4096;
            p.referenceTargetNoise = 0.002;
            p.sweepEveryScene = true;
            p.fullLightVolumeEveryScene = true;
            p.scalingVolumeSizes = {64, 96, 128, 192, 256};
            p.scalingImageSizes = {128, 256, 512};
            p.regenerationRuns = 101;
            break;
        case BenchMode::Real:
            // The real-size scenes at the window sizes users have. References are traced once at
            // realReferenceSize and cached; the images are box-filtered to it for the errors.
            p.modeName = "real";
            p.frames = 9;
            // 128^2 on the LIDC chest: 256 spp gave RMS noise 0.015, so the 0.004 goal needs
            // about 3500 spp (minutes once, then cached).
            p.referencePassSpp = 64;
            p.referenceMaxSpp = 4096;
            p.referenceTargetNoise = 0.004;
            p.realImageSizes = {512, 1024};
            p.realReferenceSize = 128;
            p.realResample = 512;
            p.realMethods = {"unlit",   "phong",     "shadow",
                             "fluence", "templates", "templates-cached"};
            p.regenerationRuns = 0;
            break;
    }
    return p;
}

BenchPlan BenchPlan::forOptions(const BenchOptions& o) {
    BenchPlan p = forMode(o.mode);
    if (o.imageSize > 0) p.imageSize = o.imageSize;
    if (o.phantomSize > 0) p.phantomSize = o.phantomSize;
    if (o.referenceMaxSpp > 0) p.referenceMaxSpp = o.referenceMaxSpp;
    if (o.frames > 0) p.frames = o.frames;
    if (!o.sizes.empty()) p.realImageSizes = o.sizes;
    if (!o.methods.empty()) p.realMethods = o.methods;
    if (o.referenceSize > 0) p.realReferenceSize = o.referenceSize;
    if (o.resample >= 0) p.realResample = o.resample;
    // The images are box-filtered down to the reference: it can be no larger than the smallest.
    for (int n : p.realImageSizes) p.realReferenceSize = std::min(p.realReferenceSize, n);
    if (!o.scaling || o.mode == BenchMode::Real) {
        p.scalingVolumeSizes.clear();
        p.scalingImageSizes.clear();
    }
    return p;
}

}  // namespace diaphane::bench
