#pragma once
// One real-size scene of the real plan (internal to diaphane_bench): at each image size, every
// cost a user feels per method in the same run: from the loaded volume to the first frame, the
// camera-move frame (median of an orbit, interleaved with unlit frames), a light change and a
// material edit to the full-quality frame (through PreparedScene, as the app does), the peak
// resident set and the bytes of the derived data; VTK's mappers the same way on the same volume,
// classification and image. Errors against a path-traced reference traced once at a reduced
// size (the images box-filtered to it).

#include <memory>
#include <string>
#include <vector>

#include "BenchContext.h"
#include "bench/BenchScenes.h"
#include "bench/VtkPeer.h"
#include "core/CpuRayCaster.h"
#include "core/PreparedScene.h"

namespace diaphane::bench {

class RealRun {
public:
    /// summary: the scene's load and source, filled by the caller; run() adds the reference.
    RealRun(BenchContext& context, const BenchScene& scene, RealSceneSummary summary,
            const BenchLog& log);
    /// Adds the scene's rows to the report's table and its summary to the report.
    void run();

private:
    void warmUp();
    void ourMethod(Method method, int size);
    void vtkPeer(VtkMapper mapper, bool shaded, int size);
    void ratiosToVtk(int size);
    ResultRow newRow(const std::string& group, const std::string& method, int size) const;
    /// RMSE and friends of an image of any size against the reference, box-filtered to it.
    void errors(ResultRow& r, const Image& image) const;
    std::string saveImage(const std::string& name, int size, const Image& image) const;
    /// The unlit frame every row's frames are interleaved with (prepare() + render, as the app).
    void unlitFrame(int frame, int size);
    /// The scene's light moved: its first light turned 30 degrees about the camera's up axis.
    Lighting movedLighting() const;
    /// The scene's materials with the edit material's opacity times kEditOpacityFactor.
    std::vector<Material> editedMaterials() const;
    void log(const std::string& line) const;

    BenchContext& c_;
    const BenchScene& bs_;
    const Scene& scene_;
    RealSceneSummary sum_;
    const BenchLog& log_;
    Reference ref_;
    RenderSettings unlit_;
    PreparedScene unlitPrepared_;
    std::unique_ptr<CpuRayCaster> unlitCaster_;
};

}  // namespace diaphane::bench
