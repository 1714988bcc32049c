// DICOM series: scanning folders, choosing a series, decoding its frames in parallel and
// assembling them on the grid the positions define.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "DicomFile.h"
#include "DicomPixels.h"
#include "DicomSeries.h"
#include "FileUtil.h"
#include "Readers.h"
#include "core/Error.h"
#include "core/Parallel.h"

namespace diaphane::io {
namespace {

std::string unreadable(const std::string& file, const std::exception& e) {
    return Error(file, std::string("damaged DICOM file (") + e.what() + ")").what();
}

constexpr std::size_t kMaxFiles = 200000;

struct Scan {
    std::string root;  // what errors name
    std::vector<SeriesGroup> groups;
    std::size_t files = 0;
    std::size_t notDicom = 0;
    std::vector<std::string> notImage;  // "file: reason"
    std::vector<std::string> unreadable;
    /// The parsed files (path -> file), kept for the decode of a load (see kKeepParsedFiles).
    std::map<std::string, ParsedDicomPtr> parsed;
};

// A load keeps the files it parsed for their decode, so that each is parsed once, when there are
// at most this many (a parsed header takes some 10-50 KB; a bigger folder is parsed again).
constexpr std::size_t kKeepParsedFiles = 4096;

Scan scan(LoadContext& ctx, bool keepParsed) {
    const LoadRequest& r = ctx.request;
    Scan s;
    s.root = r.path;
    std::vector<std::string> files = r.files;
    std::error_code ec;
    const bool folder = files.empty() && std::filesystem::is_directory(r.path, ec);
    if (files.empty()) {
        if (folder) {
            files = listFilesRecursive(r.path, kMaxFiles);
        } else {
            files = {r.path};
        }
    } else if (s.root.empty()) {
        s.root = parentOf(files.front());
    }
    s.files = files.size();
    keepParsed = keepParsed && files.size() <= kKeepParsedFiles;
    std::vector<DicomHeader> headers(files.size());
    std::vector<std::string> errors(files.size());
    std::vector<char> dicom(files.size(), 0);
    ctx.progress.beginStage("reading DICOM headers", 0.1, files.size());
    parallelFor(int(files.size()), r.threads, [&](int i) {
        const std::string& f = files[std::size_t(i)];
        const std::string prefix = readFilePrefix(f, 256);
        const bool isDicom = looksLikeDicom(prefix);
        dicom[std::size_t(i)] = isDicom ? 1 : 0;
        // In a folder, other files are skipped; a single file must be DICOM: say why it is not.
        if (isDicom || !folder) {
            try {
                headers[std::size_t(i)] = readDicomHeader(f, keepParsed, &prefix);
            } catch (const Error& e) {
                errors[std::size_t(i)] = e.what();
            } catch (const std::bad_alloc&) {
                throw;
            } catch (const std::exception& e) {
                // Anything the parser itself throws on a damaged file (seen by fuzzing: a
                // std::out_of_range) makes that file unreadable, not the whole folder.
                errors[std::size_t(i)] = unreadable(f, e);
            }
        }
        ctx.progress.step();
    });
    std::vector<DicomFrame> frames;
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (!errors[i].empty()) {
            s.unreadable.push_back(errors[i]);
        } else if (!dicom[i] && folder) {
            ++s.notDicom;
        } else if (headers[i].frames.empty()) {
            s.notImage.push_back(fileNameOf(files[i]) + ": " + headers[i].notImage);
        } else {
            for (auto& f : headers[i].frames) frames.push_back(std::move(f));
            if (headers[i].parsed) s.parsed.emplace(files[i], std::move(headers[i].parsed));
        }
    }
    if (frames.empty()) {
        if (!folder && files.size() == 1) {
            if (!s.unreadable.empty()) throw Error(s.unreadable.front());
            throw Error(files.front(), s.notImage.empty() ? "no DICOM image" : headers[0].notImage);
        }
        std::string why = "no DICOM images among " + std::to_string(s.files) + " files";
        if (s.notDicom) why += " (" + std::to_string(s.notDicom) + " not DICOM";
        if (!s.notImage.empty())
            why += std::string(s.notDicom ? ", " : " (") + std::to_string(s.notImage.size()) +
                   " without pixel data";
        if (!s.unreadable.empty())
            why += std::string(s.notDicom || !s.notImage.empty() ? ", " : " (") +
                   std::to_string(s.unreadable.size()) + " unreadable: " + s.unreadable.front();
        if (s.notDicom || !s.notImage.empty() || !s.unreadable.empty()) why += ")";
        throw Error(s.root, why);
    }
    s.groups = groupSeries(std::move(frames), folder ? r.path : parentOf(files.front()));
    return s;
}

GeometryPolicy policyOf(const LoadRequest& r) {
    GeometryPolicy p;
    p.resampleIrregularSpacing = r.resampleIrregularSpacing;
    p.correctGantryTilt = r.correctGantryTilt;
    return p;
}

std::string describe(const SeriesGroup& g) {
    const DicomFrame& f = g.frames.front();
    std::string d = f.seriesDescription;
    if (d.empty())
        d = (f.modality.empty() ? std::string("series") : f.modality) + " " +
            std::to_string(f.seriesNumber);
    return d;
}

// Files that looked like DICOM but could not be read at all (not even a header) belong to no
// series; a series with a gap may be missing them, so its errors and warnings name them.
std::string unreadableNote(const Scan& s) {
    if (s.unreadable.empty()) return {};
    return std::to_string(s.unreadable.size()) + " file" + (s.unreadable.size() > 1 ? "s" : "") +
           " here could not be read and " + (s.unreadable.size() > 1 ? "are" : "is") +
           " left out: " + s.unreadable.front() + (s.unreadable.size() > 1 ? ", ..." : "");
}

// The geometry of the series' sound frames; damaged and unreadable files are named in its
// warnings, or in the error when they keep it from loading.
SliceGeometry geometryOf(const SeriesGroup& g, const Scan& s, const GeometryPolicy& policy,
                         const std::string& subject, SeriesGroup& sound) {
    std::vector<std::string> damaged;
    sound = withoutDamagedFrames(g, policy.resampleIrregularSpacing, subject, damaged);
    const std::string unreadable = unreadableNote(s);
    SliceGeometry geo;
    try {
        geo = analyzeGeometry(sound, policy, subject);
    } catch (const Error& e) {
        if (unreadable.empty()) throw;
        throw Error(e.subject(), e.reason() + "; " + unreadable);
    }
    if (!unreadable.empty()) damaged.push_back(unreadable);
    geo.warnings.insert(geo.warnings.begin(), damaged.begin(), damaged.end());
    return geo;
}

SeriesInfo infoOf(const SeriesGroup& g, const Scan& scan, const GeometryPolicy& policy,
                  const std::string& subject) {
    const DicomFrame& f = g.frames.front();
    SeriesInfo s;
    s.id = g.id;
    s.seriesUid = f.seriesUid;
    s.description = describe(g);
    s.modality = f.modality;
    s.patientName = f.patientName;
    s.studyDescription = f.studyDescription;
    s.seriesNumber = f.seriesNumber;
    std::set<std::string> paths;
    for (const auto& fr : g.frames) paths.insert(fr.path);
    s.fileCount = paths.size();
    s.frameCount = g.frames.size();
    s.dims = {f.columns, f.rows, int(g.frames.size())};
    s.notes = g.notes;
    try {
        SeriesGroup sound;
        const SliceGeometry geo = geometryOf(g, scan, policy, subject, sound);
        s.dims = geo.grid.dims;
        s.spacing = geo.grid.spacing;
        s.origin = geo.grid.origin;
        s.direction = geo.grid.direction;
        for (const auto& w : geo.warnings) {
            if (std::find(s.notes.begin(), s.notes.end(), w) == s.notes.end()) s.notes.push_back(w);
        }
    } catch (const Error& e) {
        s.problem = e.reason();
        GeometryPolicy resampling = policy;
        resampling.resampleIrregularSpacing = true;
        try {
            SeriesGroup sound;
            (void)geometryOf(g, scan, resampling, subject, sound);
            s.resamplable = !policy.resampleIrregularSpacing;
        } catch (const Error&) {
        }
    }
    return s;
}

const SeriesGroup& choose(const Scan& s, const std::string& id) {
    if (!id.empty()) {
        for (const auto& g : s.groups) {
            if (g.id == id) return g;
        }
        std::vector<const SeriesGroup*> parts;
        for (const auto& g : s.groups) {
            if (g.id.rfind(id + "#", 0) == 0) parts.push_back(&g);
        }
        if (parts.size() == 1) return *parts.front();
        std::string list;
        for (const auto& g : s.groups) list += (list.empty() ? "" : ", ") + g.id;
        if (!parts.empty()) {
            throw Error(s.root, "series " + id +
                                    " has slices in several orientations or sizes; choose one of " +
                                    list);
        }
        throw Error(s.root, "no series " + id + " here (series: " + list + ")");
    }
    if (s.groups.size() == 1) return s.groups.front();
    std::string list;
    for (std::size_t i = 0; i < s.groups.size() && i < 8; ++i) {
        const auto& g = s.groups[i];
        list += std::string(i ? "; " : "") + g.id + " (" + describe(g) + ", " +
                std::to_string(g.frames.size()) + " slices)";
    }
    if (s.groups.size() > 8) list += "; ...";
    throw Error(s.root,
                "holds " + std::to_string(s.groups.size()) + " series; choose one: " + list);
}

}  // namespace

std::vector<SeriesInfo> scanDicom(LoadContext& ctx) {
    const Scan s = scan(ctx, false);
    std::vector<SeriesInfo> out;
    for (const auto& g : s.groups) out.push_back(infoOf(g, s, policyOf(ctx.request), s.root));
    return out;
}

LoadedVolume loadDicom(LoadContext& ctx) {
    const LoadRequest& r = ctx.request;
    Scan s = scan(ctx, true);
    const SeriesGroup& chosen = choose(s, r.seriesId);
    const std::string subject =
        s.groups.size() > 1 ? s.root + " (series " + chosen.id + ")" : s.root;
    SeriesGroup group;
    const SliceGeometry geo = geometryOf(chosen, s, policyOf(r), subject, group);
    const ScalarType type = chooseDicomType(group.frames, subject);
    const bool color = type == ScalarType::RGB8;
    const DicomFrame& f0 = group.frames.front();
    const int rows = f0.rows, cols = f0.columns;
    const std::size_t plane = std::size_t(rows) * std::size_t(cols);
    const int n = int(geo.order.size());

    // Sizes are checked from the headers before the volume is allocated, so a small file that
    // declares a huge image fails at once.
    const std::size_t maxFrame = std::max<std::size_t>(r.memoryBudgetBytes, 1 << 20);
    {
        std::set<std::string> checked;
        for (const DicomFrame& f : group.frames) {
            if (checked.insert(f.path).second) checkPixelData(f, maxFrame);
        }
    }
    VolumeAssembler assembler(geo.grid, type, ctx.assemblyOptions(), subject);

    // Which sorted slices are needed, grouped by file (multi-frame files decode once).
    std::vector<char> need(std::size_t(n), 0);
    if (!geo.resample) {
        for (int k = 0; k < n; ++k) need[std::size_t(k)] = assembler.wantsSlice(k);
    } else {
        for (int k = 0; k < int(geo.recipes.size()); ++k) {
            if (!assembler.wantsSlice(k)) continue;
            need[std::size_t(geo.recipes[std::size_t(k)].a)] = 1;
            need[std::size_t(geo.recipes[std::size_t(k)].b)] = 1;
        }
    }
    std::map<std::string, std::vector<int>> byFile;  // path -> sorted slice indices
    std::vector<std::string> fileOrder;
    for (int k = 0; k < n; ++k) {
        if (!need[std::size_t(k)]) continue;
        const DicomFrame& f = group.frames[std::size_t(geo.order[std::size_t(k)])];
        if (!byFile.count(f.path)) fileOrder.push_back(f.path);
        byFile[f.path].push_back(k);
    }

    // The other series' files are not decoded: their parsed headers go now.
    for (auto it = s.parsed.begin(); it != s.parsed.end();) {
        it = byFile.count(it->first) ? std::next(it) : s.parsed.erase(it);
    }

    std::vector<std::string> warnings = geo.warnings;
    std::mutex warnMutex;
    auto warnOnce = [&](const std::string& w) {
        std::lock_guard<std::mutex> lock(warnMutex);
        if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
    };
    if (color && f0.bitsAllocated > 8) {
        warnOnce(std::to_string(f0.bitsAllocated) + "-bit colour reduced to 8 bits per channel");
    }
    if (f0.hasModalityLut)
        warnOnce("the Modality LUT Sequence is not applied: values are stored pixel values");
    for (const auto& f : group.frames) {
        if (!f.textProblem.empty()) {
            warnOnce(fileNameOf(f.path) + ": " + f.textProblem);
            break;
        }
    }
    for (const auto& f : group.frames) {
        if (f.positionDerived) {
            warnOnce("frame positions are not in the file: frames assumed " +
                     std::to_string(geo.grid.spacing.z) + " mm apart");
            break;
        }
    }

    // Decoded slices kept for resampling (float scalars or RGB bytes per sorted slice).
    std::vector<std::vector<float>> keptScalars(geo.resample ? std::size_t(n) : 0);
    std::vector<std::vector<std::uint8_t>> keptRgb(geo.resample ? std::size_t(n) : 0);
    if (geo.resample) {
        const std::size_t bytes =
            std::size_t(std::count(need.begin(), need.end(), 1)) * plane * (color ? 3 : 4);
        if (bytes > r.memoryBudgetBytes) {
            throw Error(subject, "resampling needs the decoded slices in memory (" +
                                     std::to_string(bytes >> 20) +
                                     " MiB), more than the memory budget");
        }
    }

    ctx.progress.beginStage("decoding DICOM slices", geo.resample ? 0.6 : 0.85,
                            std::size_t(std::count(need.begin(), need.end(), 1)));
    parallelFor(int(fileOrder.size()), r.threads, [&](int fi) {
        const std::string& path = fileOrder[std::size_t(fi)];
        const std::vector<int>& slices = byFile.at(path);
        std::map<int, int> sliceOfFrame;
        std::vector<int> frames;
        for (int k : slices) {
            const int fr = group.frames[std::size_t(geo.order[std::size_t(k)])].frame;
            sliceOfFrame[fr] = k;
            frames.push_back(fr);
        }
        std::vector<float> scalars;  // a slice that is resampled or reduced
        std::vector<std::uint8_t> rgb;
        // Samples as wide as the voxels are read into their slice and converted there.
        auto place = [&](int fr, std::size_t bytes) -> std::uint8_t* {
            if (color || geo.resample || bytes != plane * bytesPerVoxel(type)) return nullptr;
            return assembler.sliceBytes(sliceOfFrame.at(fr));
        };
        ParsedDicomPtr parsed;  // each file is decoded by one thread, once
        if (const auto it = s.parsed.find(path); it != s.parsed.end())
            parsed = std::move(it->second);
        decodeDicomFrames(
            path, frames, maxFrame,
            [&](int fr, DecodedFrame& d) {
                ctx.progress.check();
                const int k = sliceOfFrame.at(fr);
                const DicomFrame& h = group.frames[std::size_t(geo.order[std::size_t(k)])];
                const std::string where =
                    h.fileFrames > 1 ? path + " frame " + std::to_string(fr + 1) : path;
                if (d.bitsStored > h.bitsStored) {
                    warnOnce("JPEG 2000 data has " + std::to_string(d.bitsStored) +
                             " bits where BitsStored says " + std::to_string(h.bitsStored) +
                             "; the codestream's precision is used");
                }
                // Straight into the volume where the slice is kept as it is.
                std::uint8_t* direct = geo.resample ? nullptr : assembler.sliceBytes(k);
                if (direct && color) {
                    frameToRgb(h, d, direct, where);
                    assembler.sliceStored(k);
                } else if (direct) {
                    frameToVoxels(h, d, type, direct, where);
                    assembler.sliceStored(k);
                } else if (color) {
                    if (rgb.empty()) rgb.resize(plane * 3);
                    frameToRgb(h, d, rgb.data(), where);
                    if (geo.resample)
                        keptRgb[std::size_t(k)] = rgb;
                    else
                        assembler.addColorSlice(k, rgb.data());
                } else {
                    if (scalars.empty()) scalars.resize(plane);
                    frameToScalars(h, d, scalars.data(), where);
                    if (geo.resample)
                        keptScalars[std::size_t(k)] = scalars;
                    else
                        assembler.addSlice(k, scalars.data());
                }
                ctx.progress.step();
            },
            std::move(parsed), place);
    });

    if (geo.resample) {
        const glm::ivec3 out = geo.grid.dims;
        const std::size_t outPlane = std::size_t(out.x) * std::size_t(out.y);
        double lo, hi;
        storedRange(f0, lo, hi);
        // Uncovered voxels (outside a shifted slice) take the darkest value: air for CT.
        const float pad =
            float(std::min(lo * f0.slope + f0.intercept, hi * f0.slope + f0.intercept));
        ctx.progress.beginStage("resampling", 0.25, std::size_t(out.z));
        parallelFor(out.z, r.threads, [&](int k) {
            if (!assembler.wantsSlice(k)) {
                ctx.progress.step();
                return;
            }
            const SliceRecipe& rc = geo.recipes[std::size_t(k)];
            std::vector<float> res(color ? outPlane * 3 : outPlane);
            auto sampleSlice = [&](int src, double x, double y, int c) -> double {
                // Bilinear within a slice; outside it the pad value (black for colour).
                const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
                const double fx = x - x0, fy = y - y0;
                double sum = 0.0, wsum = 0.0;
                for (int dy = 0; dy < 2; ++dy)
                    for (int dx = 0; dx < 2; ++dx) {
                        const int xi = x0 + dx, yi = y0 + dy;
                        const double w = (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy);
                        if (w == 0.0) continue;
                        double v;
                        if (xi < 0 || yi < 0 || xi >= cols || yi >= rows) {
                            v = color ? 0.0 : pad;
                        } else {
                            const std::size_t idx =
                                std::size_t(yi) * std::size_t(cols) + std::size_t(xi);
                            v = color ? keptRgb[std::size_t(src)][idx * 3 + std::size_t(c)]
                                      : keptScalars[std::size_t(src)][idx];
                        }
                        sum += w * v;
                        wsum += w;
                    }
                return wsum > 0 ? sum / wsum : (color ? 0.0 : pad);
            };
            const int channels = color ? 3 : 1;
            for (int j = 0; j < out.y; ++j)
                for (int i = 0; i < out.x; ++i)
                    for (int c = 0; c < channels; ++c) {
                        const glm::dvec2 sa = geo.shift[std::size_t(rc.a)],
                                         sb = geo.shift[std::size_t(rc.b)];
                        const double va = sampleSlice(rc.a, i - sa.x, j - sa.y, c);
                        const double vb =
                            rc.wb > 0 ? sampleSlice(rc.b, i - sb.x, j - sb.y, c) : 0.0;
                        res[(std::size_t(j) * std::size_t(out.x) + std::size_t(i)) *
                                std::size_t(channels) +
                            std::size_t(c)] = float(va * (1 - rc.wb) + vb * rc.wb);
                    }
            if (color) {
                std::vector<std::uint8_t> bytes(res.size());
                for (std::size_t q = 0; q < res.size(); ++q)
                    bytes[q] = std::uint8_t(std::clamp(std::lround(res[q]), 0L, 255L));
                assembler.addColorSlice(k, bytes.data());
            } else {
                assembler.addSlice(k, res.data());
            }
            ctx.progress.step();
        });
    }

    LoadedVolume out;
    out.volume = assembler.finish();
    if (type == ScalarType::Float32 &&
        std::all_of(group.frames.begin(), group.frames.end(), [](const DicomFrame& f) {
            return f.slope == std::round(f.slope) && f.intercept == std::round(f.intercept);
        })) {
        out.volume = compactIntegral(out.volume);
    }
    VolumeMetadata& m = out.metadata;
    m.format = VolumeFormat::Dicom;
    m.modality = f0.modality;
    m.patientName = f0.patientName;
    m.patientId = f0.patientId;
    m.studyDescription = f0.studyDescription;
    m.seriesDescription = f0.seriesDescription;
    m.seriesUid = f0.seriesUid;
    m.transferSyntax = f0.transferSyntaxName;
    std::set<std::string> paths;
    for (const auto& f : group.frames) paths.insert(f.path);
    m.fileCount = paths.size();
    if (f0.rescaleType == "HU" || (f0.modality == "CT" && f0.hasRescale)) m.units = "HU";
    if (f0.windowCenter && f0.windowWidth) {
        m.windowCenter = f0.windowCenter;
        m.windowWidth = f0.windowWidth;
        if (f0.photometric == "MONOCHROME1") {
            double lo, hi;
            storedRange(f0, lo, hi);
            m.windowCenter = (lo + hi) * f0.slope + 2.0 * f0.intercept - *f0.windowCenter;
        }
    }
    m.warnings = warnings;
    m.orientationAssumed = geo.orientationAssumed;
    assembler.describe(m);
    out.volume->description = describe(group);
    return out;
}

}  // namespace diaphane::io
