#include "io/LabelMapDetection.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

namespace diaphane::io {
namespace {

constexpr int kMaxLabelValue = 65535;  // what label scenes (LabelTable) hold

// The words a header or file name uses for a segmentation: "brain1_label.nrrd",
// "example_seg.nii.gz", "Brain_mask", a NIfTI intent name "label" (the reader also adds
// "nifti intent label" for intent code 1002).
bool namesALabelMap(const std::vector<std::string>& hints) {
    static const char* const kWords[] = {"label", "labels",       "labelmap",
                                         "seg",   "segmentation", "mask"};
    for (const std::string& hint : hints) {
        std::string word;
        auto check = [&word] {
            const bool hit = std::any_of(std::begin(kWords), std::end(kWords),
                                         [&](const char* w) { return word == w; });
            word.clear();
            return hit;
        };
        for (const char c : hint) {
            if (std::isalpha(static_cast<unsigned char>(c))) {
                word += char(std::tolower(static_cast<unsigned char>(c)));
            } else if (check()) {
                return true;
            }
        }
        if (check()) return true;
    }
    return false;
}

// Fraction of the neighbour pairs along i with either voxel off the background whose values
// differ.
double changingPairs(const Volume& v, float background) {
    const glm::ivec3 d = v.dims();
    std::size_t foreground = 0, changing = 0;
    for (int k = 0; k < d.z; ++k) {
        for (int j = 0; j < d.y; ++j) {
            std::size_t at = v.index(0, j, k);
            float left = v.scalarAt(at);
            for (int i = 1; i < d.x; ++i) {
                const float right = v.scalarAt(++at);
                if (left != background || right != background) {
                    ++foreground;
                    if (left != right) ++changing;
                }
                left = right;
            }
        }
    }
    return foreground == 0 ? 1.0 : double(changing) / double(foreground);
}

}  // namespace

LabelMapEvidence detectLabelMap(const LoadedVolume& loaded) {
    if (!loaded.volume) return {};
    return detectLabelMap(*loaded.volume, loaded.metadata);
}

LabelMapEvidence detectLabelMap(const Volume& v, const VolumeMetadata& metadata) {
    LabelMapEvidence out;
    if (v.isColor() || v.empty()) return out;
    std::vector<std::size_t> count(kMaxLabelValue + 1, 0);
    int distinct = 0;
    const std::size_t n = v.voxelCount();
    for (std::size_t i = 0; i < n; ++i) {
        const float value = v.scalarAt(i);
        if (!(value >= 0.0f) || value > float(kMaxLabelValue) || value != std::floor(value)) {
            return out;  // negative, fractional or NaN: a measurement
        }
        if (count[std::size_t(value)]++ == 0 && ++distinct > LabelMapEvidence::kMaxLabels) {
            return out;
        }
    }
    // The background: the commonest value (0 in a segmentation, the air of an image).
    const float background = float(std::max_element(count.begin(), count.end()) - count.begin());
    if (distinct < 2) return out;  // an empty (constant) volume has nothing to label
    out.labels = distinct;
    const std::string values = std::to_string(distinct) + " integer values";
    std::vector<std::string> hints = metadata.headerHints;
    hints.push_back(metadata.seriesDescription);
    hints.push_back(v.description);
    if (namesALabelMap(hints)) {
        out.isLabelMap = true;
        out.reason = values + ", named a label map in the file";
        return out;
    }
    const double changing = changingPairs(v, background);
    if (changing < LabelMapEvidence::kMaxChangingPairs) {
        out.isLabelMap = true;
        out.reason = values + ", piecewise constant (" +
                     std::to_string(int(std::lround(changing * 100.0))) +
                     "% of foreground neighbours differ)";
    }
    return out;
}

}  // namespace diaphane::io
