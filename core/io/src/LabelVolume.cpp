#include "io/LabelVolume.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "Dispatch.h"
#include "FileUtil.h"
#include "core/Error.h"

namespace diaphane::io {
namespace {

std::string gridText(glm::ivec3 dims, const glm::dmat4& w) {
    std::ostringstream s;
    s.precision(5);
    const glm::dvec3 sp(glm::length(glm::dvec3(w[0])), glm::length(glm::dvec3(w[1])),
                        glm::length(glm::dvec3(w[2])));
    s << dims.x << "x" << dims.y << "x" << dims.z << " voxels of " << sp.x << " x " << sp.y << " x "
      << sp.z << " mm at (" << w[3].x << ", " << w[3].y << ", " << w[3].z << ")";
    return s.str();
}

glm::ivec3 permute(const int p[3][3], glm::ivec3 s) {
    glm::ivec3 r(0);
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) r[k] += p[c][k] * s[c];
    return r;
}

}  // namespace

std::vector<int> presentLabels(const Volume& labels) {
    std::vector<char> seen(65536, 0);
    const std::size_t n = labels.voxelCount();
    for (std::size_t i = 0; i < n; ++i) {
        const float v = labels.scalarAt(i);
        if (v >= 0 && v <= 65535) seen[std::size_t(v)] = 1;
    }
    std::vector<int> out;
    for (int l = 0; l < 65536; ++l) {
        if (seen[std::size_t(l)]) out.push_back(l);
    }
    return out;
}

std::shared_ptr<Volume> alignLabels(const Volume& labels, const LoadedVolume& volume,
                                    const std::string& subject) {
    if (!volume.volume) throw Error(subject, "no volume to put the labels on");
    if (labels.isColor()) throw Error(subject, "a label map must hold label numbers, not colours");
    const std::size_t n = labels.voxelCount();
    float maxLabel = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float v = labels.scalarAt(i);
        if (!(v >= 0.0f) || v > 65535.0f || v != std::floor(v)) {
            throw Error(subject, "label map holds the value " + std::to_string(v) +
                                     "; labels must be integers 0..65535");
        }
        maxLabel = std::max(maxLabel, v);
    }
    const VolumeMetadata& m = volume.metadata;
    const glm::ivec3 srcDims =
        glm::any(glm::lessThan(m.sourceDims, glm::ivec3(1))) ? volume.volume->dims() : m.sourceDims;
    const glm::dmat4 srcWorld = glm::any(glm::lessThan(m.sourceDims, glm::ivec3(1)))
                                    ? volume.volume->worldFromVoxel()
                                    : m.sourceWorldFromVoxel;
    // Source voxel -> label voxel: must be a signed axis permutation plus an integer shift.
    const glm::dmat4 map = labels.voxelFromWorld() * srcWorld;
    int perm[3][3] = {};  // perm[c][r]: label axis r per source axis c
    glm::ivec3 shift;
    bool ok = true;
    for (int c = 0; c < 3 && ok; ++c) {
        int nonzero = 0;
        for (int r = 0; r < 3; ++r) {
            const double v = map[c][r];
            const double rv = std::round(v);
            if (std::abs(v - rv) > 0.01 || std::abs(rv) > 1) ok = false;
            perm[c][r] = int(rv);
            nonzero += rv != 0;
        }
        ok = ok && nonzero == 1;
    }
    for (int r = 0; r < 3 && ok; ++r) {
        const double t = map[3][r];
        if (std::abs(t - std::round(t)) > 0.05) ok = false;
        shift[r] = int(std::lround(t));
    }
    if (ok) {
        // The source grid must map onto the whole label grid.
        const glm::ivec3 far = permute(perm, srcDims - 1) + shift;
        const glm::ivec3 lo = glm::min(shift, far), hi = glm::max(shift, far);
        ok = lo == glm::ivec3(0) && hi == labels.dims() - 1;
    }
    if (!ok) {
        throw Error(subject, "label map grid (" + gridText(labels.dims(), labels.worldFromVoxel()) +
                                 ") does not match the volume's (" + gridText(srcDims, srcWorld) +
                                 ")");
    }
    const Volume& v = *volume.volume;
    auto out =
        std::make_shared<Volume>(v.dims(), maxLabel > 255 ? ScalarType::UInt16 : ScalarType::UInt8);
    out->setSpacing(v.spacing());
    out->setOrigin(v.origin());
    out->setDirection(v.direction());
    out->description = fileNameOf(subject);
    out->labelMap = true;
    const glm::ivec3 d = v.dims(), f = glm::max(m.downsample, glm::ivec3(1));
    const glm::ivec3 begin = m.roi.empty() ? glm::ivec3(0) : m.roi.begin;
    const glm::ivec3 end = m.roi.empty() ? srcDims : m.roi.end;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const glm::ivec3 o(i, j, k);
                const glm::ivec3 s = glm::min(begin + o * f + (f - 1) / 2, end - 1);
                const glm::ivec3 l = permute(perm, s) + shift;
                out->setScalar(i, j, k, labels.scalar(l.x, l.y, l.z));
            }
    return out;
}

std::shared_ptr<Volume> loadLabelVolume(const LoadRequest& request, const LoadedVolume& volume) {
    LoadRequest r = request;
    r.roi.reset();
    // Downsampled labels could not be matched to the grid: refuse instead.
    r.overBudget = OverBudget::Refuse;
    const LoadedVolume labels = loadVolumeWith(r, SampleFilter::Nearest);
    return alignLabels(*labels.volume, volume, request.path);
}

}  // namespace diaphane::io
