#include "bench/ResultTable.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/Error.h"

namespace diaphane::bench {
namespace {

// RFC 4180: quote fields holding a comma, quote or newline.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

}  // namespace

std::string formatNumber(double v, int digits) {
    if (std::isnan(v)) return "";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

const std::vector<std::string>& ResultTable::columns() {
    static const std::vector<std::string> c = {"scene",
                                               "group",
                                               "method",
                                               "settings",
                                               "device",
                                               "threads",
                                               "width",
                                               "height",
                                               "volume",
                                               "frames",
                                               "ms_median",
                                               "ms_min",
                                               "ms_max",
                                               "ms_build",
                                               "ms_edit",
                                               "edit_cells",
                                               "rmse",
                                               "rmse_fit",
                                               "rmse_noise_corrected",
                                               "relmse",
                                               "psnr",
                                               "ssim",
                                               "ssim_fit",
                                               "exposure_fit",
                                               "rmse_vs_templates",
                                               "ssim_vs_templates",
                                               "lighting_bytes",
                                               "ratio_to_unlit",
                                               "ratio_to_vtk_cpu_shaded",
                                               "ratio_to_vtk_gpu_shaded",
                                               "photons_per_sample",
                                               "spp",
                                               "ms_gpu",
                                               "ms_check",
                                               "image",
                                               "voxels",
                                               "reference_size",
                                               "ms_load",
                                               "ms_dcmtk_decode",
                                               "ms_first_frame",
                                               "ms_light_frame",
                                               "ms_edit_frame",
                                               "peak_rss_bytes",
                                               "rss_delta_bytes",
                                               "derived_bytes",
                                               "unlit_ms_median",
                                               "unlit_ms_min",
                                               "unlit_ms_max",
                                               "ratio_to_vtk_cpu",
                                               "ratio_to_vtk_gpu"};
    return c;
}

const ResultRow* ResultTable::find(const std::string& scene, const std::string& method,
                                   const std::string& settings) const {
    for (const ResultRow& r : rows_) {
        if (r.scene == scene && r.method == method && r.settings == settings) return &r;
    }
    return nullptr;
}

void ResultTable::writeCsv(const std::string& path) const {
    std::ofstream out(path);
    if (!out) throw Error(path, "cannot write the results");
    const auto& cols = columns();
    for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
    out << "\n";
    for (const ResultRow& r : rows_) {
        const std::vector<std::string> f = {
            r.scene,
            r.group,
            r.method,
            r.settings,
            r.device,
            std::to_string(r.threads),
            std::to_string(r.width),
            std::to_string(r.height),
            r.volume,
            std::to_string(r.frames),
            formatNumber(r.msMedian, 6),
            formatNumber(r.msMin, 6),
            formatNumber(r.msMax, 6),
            formatNumber(r.msBuild, 6),
            formatNumber(r.msEdit, 6),
            formatNumber(r.editCellsFraction, 4),
            formatNumber(r.rmse, 5),
            formatNumber(r.rmseFit, 5),
            formatNumber(r.rmseNoiseCorrected, 5),
            formatNumber(r.relMse, 5),
            formatNumber(r.psnr, 5),
            formatNumber(r.ssim, 5),
            formatNumber(r.ssimFit, 5),
            formatNumber(r.exposureFit, 5),
            formatNumber(r.rmseVsTemplates, 5),
            formatNumber(r.ssimVsTemplates, 5),
            formatNumber(r.lightingBytes, 10),
            formatNumber(r.ratioToUnlit, 4),
            formatNumber(r.ratioToVtkCpuShaded, 4),
            formatNumber(r.ratioToVtkGpuShaded, 4),
            formatNumber(r.photonsPerSample, 4),
            formatNumber(r.spp, 6),
            formatNumber(r.msGpu, 6),
            formatNumber(r.msCheck, 6),
            r.image,
            formatNumber(r.voxels, 12),
            r.referenceSize > 0 ? std::to_string(r.referenceSize) : std::string(),
            formatNumber(r.msLoad, 6),
            formatNumber(r.msDcmtk, 6),
            formatNumber(r.msFirstFrame, 6),
            formatNumber(r.msLightFrame, 6),
            formatNumber(r.msEditFrame, 6),
            formatNumber(r.peakRssBytes, 12),
            formatNumber(r.rssDeltaBytes, 12),
            formatNumber(r.derivedBytes, 12),
            formatNumber(r.unlitMsMedian, 6),
            formatNumber(r.unlitMsMin, 6),
            formatNumber(r.unlitMsMax, 6),
            formatNumber(r.ratioToVtkCpu, 4),
            formatNumber(r.ratioToVtkGpu, 4)};
        for (std::size_t i = 0; i < f.size(); ++i) out << (i ? "," : "") << csvField(f[i]);
        out << "\n";
    }
    if (!out) throw Error(path, "writing the results failed");
}

}  // namespace diaphane::bench
