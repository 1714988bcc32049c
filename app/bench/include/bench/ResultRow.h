#pragma once
// One row of results.csv: a method with one setting on one scene, timed and compared. Numbers
// that do not apply are NaN and written as empty fields.

#include <limits>
#include <string>

namespace diaphane::bench {

inline constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

struct ResultRow {
    std::string scene;
    /// main, templates-sweep, templates-cached, equal-time, gpu, peer, scaling-volume,
    /// scaling-image
    std::string group;
    std::string method;    ///< unlit, phong, ..., vtk-cpu-shaded, gpu-unlit, ...
    std::string settings;  ///< "default" or the one factor changed, "key=value;..."
    std::string device;    ///< "cpu", "gpu (llvmpipe ...)", "vtk-cpu", ...
    int threads = 0;
    int width = 0;
    int height = 0;
    std::string volume;  ///< voxel dimensions, "128x128x128"
    int frames = 0;      ///< timed frames behind ms_median
    double msMedian = kNotApplicable;
    double msMin = kNotApplicable;
    double msMax = kNotApplicable;
    /// Time before the first frame that a camera move does not repeat: template generation for
    /// templates, the light volume for templates-cached.
    double msBuild = kNotApplicable;
    /// templates-cached: bringing the light volume up to date after one material's opacity edit,
    /// and the fraction of its cells that re-evaluated.
    double msEdit = kNotApplicable;
    double editCellsFraction = kNotApplicable;
    /// templates-cached: what render() pays each frame to confirm the light volume is current
    /// (updateLightVolume with nothing changed), included in ms_median.
    double msCheck = kNotApplicable;
    // Errors against the path-traced reference (ImageMetrics.h).
    double rmse = kNotApplicable;
    double rmseFit = kNotApplicable;
    /// sqrt(max(0, rmse^2 - noise^2)): the RMSE with the reference's own noise taken out (the
    /// noise is independent of the image, so it adds in quadrature).
    double rmseNoiseCorrected = kNotApplicable;
    double relMse = kNotApplicable;
    double psnr = kNotApplicable;
    double ssim = kNotApplicable;
    double ssimFit = kNotApplicable;
    double exposureFit = kNotApplicable;
    /// templates-cached: against per-sample templates with the same template settings.
    double rmseVsTemplates = kNotApplicable;
    double ssimVsTemplates = kNotApplicable;
    /// Lighting data read while rendering: templates (packed or float), or the light volume.
    double lightingBytes = kNotApplicable;
    /// Frame time over unlit's on the same device, measured interleaved with it.
    double ratioToUnlit = kNotApplicable;
    double ratioToVtkCpuShaded = kNotApplicable;
    double ratioToVtkGpuShaded = kNotApplicable;
    double photonsPerSample = kNotApplicable;  ///< templates: photons read per classified sample
    double spp = kNotApplicable;               ///< pathtrace
    double msGpu = kNotApplicable;             ///< GPU rows: GL_TIME_ELAPSED median
    std::string image;                         ///< PNG, relative to the output folder
    // The real plan (--real): every cost a user feels, per scene and method, one run.
    double voxels = kNotApplicable;
    int referenceSize = 0;  ///< the reference's width = height; errors on images box-filtered
                            ///< to it (0: the image size)
    double msLoad = kNotApplicable;   ///< io::loadVolume of the scene's files (median)
    double msDcmtk = kNotApplicable;  ///< DCMTK's decode of the same DICOM files (median)
    /// From the loaded volume to the first frame: prepare() with nothing derived yet, then the
    /// frame (VTK: the mapper set up and its first render).
    double msFirstFrame = kNotApplicable;
    /// Light direction changed, to the full-quality frame (prepare() + render).
    double msLightFrame = kNotApplicable;
    /// One material's opacity edited, to the full-quality frame (prepare() + render).
    double msEditFrame = kNotApplicable;
    /// Peak resident set while the method ran (set up, frames, edits), and its rise over the
    /// resident set before (ProcessMemory: VmHWM reset per method).
    double peakRssBytes = kNotApplicable;
    double rssDeltaBytes = kNotApplicable;
    /// Every buffer the method's PreparedScene derived (VTK: its copy of the volume).
    double derivedBytes = kNotApplicable;
    /// The interleaved unlit frames behind ratio_to_unlit: each pair's ratio lies in
    /// [ms_min / unlit_ms_max, ms_max / unlit_ms_min].
    double unlitMsMedian = kNotApplicable;
    double unlitMsMin = kNotApplicable;
    double unlitMsMax = kNotApplicable;
    double ratioToVtkCpu = kNotApplicable;  ///< against vtk-cpu (unshaded)
    double ratioToVtkGpu = kNotApplicable;  ///< against vtk-gpu (unshaded)
};

}  // namespace diaphane::bench
