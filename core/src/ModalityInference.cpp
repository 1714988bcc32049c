#include "core/ModalityInference.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/Histogram.h"

namespace diaphane {
namespace {

// Words of the hint text, lower case, split at everything that is not a letter or digit
// ("example_mr_sm.nii.gz" -> example, mr, sm, nii, gz).
std::vector<std::string> wordsOf(const std::vector<std::string>& text) {
    std::vector<std::string> words;
    for (const std::string& t : text) {
        std::string w;
        for (char c : t) {
            if (std::isalnum(static_cast<unsigned char>(c))) {
                w += char(std::tolower(static_cast<unsigned char>(c)));
            } else if (!w.empty()) {
                words.push_back(std::move(w));
                w.clear();
            }
        }
        if (!w.empty()) words.push_back(std::move(w));
    }
    return words;
}

bool anyWord(const std::vector<std::string>& words, std::initializer_list<std::string_view> of) {
    return std::any_of(words.begin(), words.end(), [&](const std::string& w) {
        return std::find(of.begin(), of.end(), w) != of.end();
    });
}

// MR sequence names in file names and descriptions: t1, t1w, t2_flair, mprage, ...
bool mrWord(const std::vector<std::string>& words) {
    if (anyWord(words, {"mr", "mri", "mra", "flair", "mprage", "dwi", "adc", "dti", "epi", "bold",
                        "fmri", "spgr", "tse", "fse", "gre", "swi", "stir", "pd", "pdw"})) {
        return true;
    }
    return std::any_of(words.begin(), words.end(), [](const std::string& w) {
        return w.size() <= 4 && w.size() >= 2 && w[0] == 't' && (w[1] == '1' || w[1] == '2');
    });
}

bool petWord(const std::vector<std::string>& words) {
    return anyWord(words, {"pet", "suv", "fdg", "bqml", "petct"});
}

// "ct", "cta", and names that start with ct before a letter ("cthead", "ctchest").
bool ctWord(const std::vector<std::string>& words) {
    if (anyWord(words, {"ct", "cta", "hu", "hounsfield"})) return true;
    return std::any_of(words.begin(), words.end(), [](const std::string& w) {
        return w.size() > 3 && w[0] == 'c' && w[1] == 't' && std::isalpha((unsigned char)w[2]) &&
               w != "ctx";
    });
}

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// SUV data are float values with fractions, mostly near zero, up to tens: not integers stored
// as float (an MR or CT converted to float keeps whole numbers) and not thousands.
bool looksLikeSuv(const Volume& volume) {
    if (volume.type() != ScalarType::Float32) return false;
    const glm::dvec2 r = volume.valueRange();
    if (r.x < -1.0 || r.y <= 1.0 || r.y > 200.0) return false;
    const std::size_t n = volume.voxelCount();
    const std::size_t step = std::max<std::size_t>(1, n / 20000);
    std::size_t fractional = 0, sampled = 0, low = 0;
    for (std::size_t i = 0; i < n; i += step, ++sampled) {
        const float v = volume.scalarAt(i);
        if (v != std::floor(v)) ++fractional;
        if (v < 0.1 * r.y) ++low;
    }
    // Hot spots: most of the body and the background are far below the brightest uptake.
    return fractional * 4 > sampled && low * 10 > sampled * 8;
}

// Non-negative values with a dark background (air gives no signal in MR) or skewed towards
// the bright end: a tenth of the voxels or more in the darkest 5% of the range, or a mean
// above the median (a tail of bright tissue over a darker bulk).
bool looksLikeMr(const Volume& volume) {
    const glm::dvec2 r = volume.valueRange();
    if (!(r.y > r.x) || r.x < -0.01 * std::abs(r.y)) return false;
    const Histogram h = volume.histogram(256);
    std::uint64_t total = 0;
    double sum = 0.0;
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        total += h.counts[b];
        sum += double(h.counts[b]) * (h.lower + (double(b) + 0.5) * h.binWidth());
    }
    if (total == 0) return false;
    std::uint64_t dark = 0, below = 0;
    for (std::size_t b = 0; b < h.counts.size() / 20; ++b) dark += h.counts[b];
    double median = h.upper;
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        below += h.counts[b];
        if (below * 2 >= total) {
            median = h.lower + (double(b) + 0.5) * h.binWidth();
            break;
        }
    }
    return dark * 10 >= total || sum / double(total) > median;
}

}  // namespace

const std::vector<std::string>& modalityCodes() {
    static const std::vector<std::string> codes = {"CT", "MR", "PT", "XC", "OT"};
    return codes;
}

std::string modalityTitle(std::string_view code) {
    if (code == "PT") return "PET";
    if (code == "XC") return "colour (RGB)";
    if (code == "OT" || code.empty()) return "other";
    return std::string(code);
}

bool isHeadScan(const Volume& volume, const ModalityHints& hints) {
    const std::vector<std::string> words = wordsOf(hints.text);
    // Prefixes too: "brain1_image", "headneck" name heads.
    const bool named = std::any_of(words.begin(), words.end(), [](const std::string& w) {
        return w.rfind("brain", 0) == 0 || w.rfind("head", 0) == 0 || w.rfind("neuro", 0) == 0;
    });
    if (named || anyWord(words, {"skull", "cerebrum", "cranial", "mprage", "flair", "epi", "bold",
                                 "fmri", "dti"})) {
        return true;
    }
    if (anyWord(words, {"body",  "abdomen", "chest", "thorax", "pelvis", "prostate", "breast",
                        "liver", "kidney",  "knee",  "spine",  "leg",    "arm",      "shoulder",
                        "heart", "cardiac", "hip",   "ankle",  "wrist",  "wholebody"})) {
        return false;
    }
    const glm::dvec3 size = glm::dvec3(volume.dims()) * volume.spacing();
    const double smallest = std::min({size.x, size.y, size.z});
    const double largest = std::max({size.x, size.y, size.z});
    return smallest >= 100.0 && largest <= 260.0;
}

bool looksLikeHounsfield(const Volume& volume) {
    if (volume.isColor()) return false;
    const glm::dvec2 r = volume.valueRange();
    if (r.x > -900.0 || r.y < 0.0) return false;
    // Padding outside the field of view (-2048, -3024) does not count.
    const Histogram h = volume.histogram(310, -1100.0, 2000.0);
    std::uint64_t total = 0;
    for (auto c : h.counts) total += c;
    if (total == 0) return false;
    const std::uint64_t air = h.countInRange(-1100.0, -900.0);
    const std::uint64_t soft = h.countInRange(-200.0, 250.0);
    return soft * 20 >= total && (air + soft) * 3 >= total;
}

InferredModality inferModality(const Volume& volume, const ModalityHints& hints) {
    if (volume.isColor()) return {"XC", "the colour (RGB) data"};
    const std::string units = lower(hints.units);
    const bool hu = looksLikeHounsfield(volume);
    if (units == "hu") return {"CT", "the units (HU)"};
    if (units == "suv" || units == "bqml" || units == "bq/ml") {
        return {"PT", "the units (" + hints.units + ")"};
    }
    const std::vector<std::string> words = wordsOf(hints.text);
    if (petWord(words)) return {"PT", "the file name and header"};
    if (mrWord(words) && !hu) return {"MR", "the file name and header"};
    if (hu) {
        return {"CT", ctWord(words) ? "the file name and the value range (Hounsfield units)"
                                    : "the value range (Hounsfield units)"};
    }
    // A CT by name whose values are not in HU (a rescaled or micro CT) gets the histogram
    // presets of other data, not the HU ones.
    if (ctWord(words)) return {"OT", "the file name (CT, but the values are not in HU)"};
    if (looksLikeSuv(volume)) return {"PT", "the value range (SUV-like)"};
    if (looksLikeMr(volume)) return {"MR", "the value range"};
    return {"OT", "the value range"};
}

}  // namespace diaphane
