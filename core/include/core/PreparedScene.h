#pragma once
// Everything a renderer needs that is derived from a scene, in one object: the volume's sampler
// and block grid, the gradient volume (phong), the classification table, block visibility, the
// templates of the visible materials, the path tracer's majorants, the light volume and the
// solved fluence at each level (coarse and fine).
// prepare() brings it up to date for a Scene and RenderSettings, doing only the work the change
// requires (a camera move: nothing; a light change: the light volume; a material edit: the
// table, the visibility, the changed templates and the light-volume cells it reaches); it runs
// on whichever thread calls it and needs neither Qt nor GL. Renderers (CpuRayCaster,
// PathTracer, GpuRayCaster) render from a const PreparedScene and keep none of it themselves;
// serials() tells the GPU renderer what to upload again.
//
// Not thread-safe for writing: a prepare() must not overlap a render or another prepare() of
// the same object (the render worker owns it; the GPU viewport uploads while the worker idles).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "core/BlockGrid.h"
#include "core/Classification.h"
#include "core/FluenceSolver.h"
#include "core/GradientVolume.h"
#include "core/Histogram.h"
#include "core/LightVolume.h"
#include "core/MajorantGrid.h"
#include "core/RenderSettings.h"
#include "core/Scene.h"
#include "core/TemplateLibrary.h"
#include "core/VolumeSampler.h"

namespace diaphane {

struct PrepareOptions {
    /// Methods with a light volume: make the coarse level (1/4 resolution) current first and
    /// return, so a frame can show the edit at once; the next prepare() builds the level the
    /// settings ask for. Off: prepare() returns with that level current.
    bool coarseFirst = false;
    /// Another thread sets it to abandon light-volume work: prepare() then returns incomplete
    /// and the abandoned level is rebuilt by a later call.
    const std::atomic<bool>* cancel = nullptr;
    /// Light-volume progress, 0 to 1, called on the preparing thread.
    std::function<void(double fraction)> progress;
    /// Build the CPU caster's gradient volume for phong (GradientVolume: 6 bytes a voxel, 72 MiB
    /// for the 512 x 512 x 48 chest, about 900 MiB for a 512 x 512 x 600 series). Off: it made
    /// phong frames only 4-5 % faster (docs/BENCHMARKS.md, branch caster3), and a GPU renderer
    /// takes its own differences; caster_probe --gradients measures it.
    bool gradients = false;
};

/// What one prepare() did.
struct PrepareResult {
    bool volumeChanged = false;
    bool classificationChanged = false;
    bool lightingChanged = false;
    bool cutChanged = false;
    /// Templates were brought up to date (templateUpdate says what was regenerated).
    bool templatesUpdated = false;
    TemplateLibrary::UpdateStats templateUpdate;
    double classificationMs = 0.0;  ///< table, visibility and templates
    /// Light-volume work of this call (cells evaluated; zero for a camera move).
    LightVolumeStats lightVolume;
    /// The fluence solve of this call (fluenceBuilt false: none was needed).
    bool fluenceBuilt = false;
    FluenceStats fluence;
    /// 1 when the fluence served now is the coarse first solution, 2 the fine one (0: none).
    int fluenceLevel = 0;
    /// Voxels per cell of the finest light volume now current (0: none or not needed).
    int lightVolumeDownsample = 0;
    /// Everything the settings ask for is current (false after a coarse-first or cancelled step).
    bool complete = true;
    bool cancelled = false;
};

/// Memory of what a PreparedScene derived from its scene, bytes by kind (the benchmark reports
/// what each method adds).
struct DerivedBytes {
    std::size_t sampler = 0;      ///< float scalars (and linear colours) of the volume
    std::size_t blocks = 0;       ///< block ranges and visibility
    std::size_t templates = 0;    ///< scatterer templates, float and packed
    std::size_t majorants = 0;    ///< the path tracer's majorant grid
    std::size_t lightVolume = 0;  ///< light volumes, fine and coarse
    std::size_t fluence = 0;      ///< solved fluence (S_c and swept transmittance), both levels
    std::size_t gradients = 0;    ///< per-voxel central differences (GradientVolume)
    std::size_t total() const {
        return sampler + blocks + templates + majorants + lightVolume + fluence + gradients;
    }
};

class PreparedScene {
public:
    /// Counters of what changed: a renderer that keeps a copy (the GPU's textures) compares them
    /// with the values it uploaded.
    struct Serials {
        std::uint64_t volume = 0;
        std::uint64_t classification = 0;
        std::uint64_t templates = 0;
        std::uint64_t lighting = 0;
        /// Moves whenever the content of the light volume that lightVolume() returns may differ.
        std::uint64_t lightVolume = 0;
        /// Moves when the scissors' cut mask changes.
        std::uint64_t cut = 0;
        /// Moves whenever the solved fluence that fluence() returns may differ.
        std::uint64_t fluence = 0;
    };

    PreparedScene() = default;
    /// prepare(scene, settings) in one, for callers that render once (CLI, export, tests).
    explicit PreparedScene(const Scene& scene, const RenderSettings& settings = {});
    PreparedScene(const PreparedScene&) = delete;
    PreparedScene& operator=(const PreparedScene&) = delete;

    /// Brings everything up to date for this scene and these settings (see the top). Throws
    /// diaphane::Error for a scene without a volume.
    PrepareResult prepare(const Scene& scene, const RenderSettings& settings,
                          const PrepareOptions& options = {});
    /// Whether prepare() would do nothing for these inputs (a camera move).
    bool current(const Scene& scene, const RenderSettings& settings) const;

    bool empty() const { return !volume_; }
    const std::shared_ptr<const Volume>& volumePtr() const { return volume_; }
    const Volume& volume() const { return *volume_; }
    const VolumeSampler& sampler() const { return sampler_; }
    const BlockGrid& blocks() const { return blocks_; }
    /// The per-voxel gradients, built by a prepare() for phong on scalar data; null before (and
    /// for label maps, whose shading gradient is a label's indicator).
    const GradientVolume* gradients() const { return gradients_.empty() ? nullptr : &gradients_; }
    /// Per block of blocks(): 1 when the classification makes something in it visible.
    const std::vector<std::uint8_t>& blockVisibility() const { return blockVisible_; }
    const Histogram& histogram() const { return histogram_; }
    const Classification& classification() const { return classification_; }
    const TransferFunction& transferFunction() const { return transferFunction_; }
    const std::vector<Material>& materials() const { return materials_; }
    const Lighting& lighting() const { return lighting_; }
    /// The scissors' cut mask on the volume's grid, null when nothing is cut.
    const CutMask* cutMask() const { return cut_ && !cut_->empty() ? cut_.get() : nullptr; }
    double referenceStepMm() const { return referenceStep_; }
    const glm::dmat4& voxelFromWorld() const { return voxelFromWorld_; }
    const glm::dmat3& worldFromVoxelLinear() const { return worldFromVoxelLinear_; }
    /// The templates of the visible materials present (an immutable snapshot), made by a
    /// prepare() for a method that reads templates.
    std::shared_ptr<const TemplateSet> templates() const { return templates_.current(); }
    /// The path tracer's majorants (built by a prepare() for a path-traced method; null before).
    const MajorantGrid* majorants() const { return majorants_ ? &*majorants_ : nullptr; }
    /// The finest light volume that is current for these settings, null when none is (prepare()
    /// for the settings first).
    const LightVolume* lightVolume(const RenderSettings& settings) const;
    /// Whether the light volume at the resolution the settings ask for is current.
    bool lightVolumeComplete(const RenderSettings& settings) const;
    /// The finest solved fluence (S = T + S_c) that is current for these settings: the fine one,
    /// else the coarse first solution; null when none is.
    const FluenceSolver* fluence(const RenderSettings& settings) const;
    /// Whether the fine fluence the settings ask for is current.
    bool fluenceComplete(const RenderSettings& settings) const;

    const Serials& serials() const { return serials_; }
    /// Light-volume cells evaluated by every prepare() so far (for tests: "what was recomputed").
    std::uint64_t lightVolumeEvaluations() const { return lightEvaluations_; }
    /// Memory of the fine light volume, bytes (0 when none).
    std::size_t lightVolumeBytes() const;
    /// Memory of every buffer derived from the scene, by kind.
    DerivedBytes derivedBytes() const;

private:
    struct LightLevel {
        std::unique_ptr<LightVolume> volume;
        Classification classification;  ///< what volume's estimate was computed with
        bool lightingCurrent = false;
        /// serials_.classification when the estimate was last brought up to date.
        std::uint64_t classificationSerial = ~std::uint64_t(0);
        std::uint64_t content = 0;  ///< counts changes of the cells' values
    };
    /// A FluenceSolver with what it was built for: it is current while the serials match.
    struct FluenceLevel {
        std::unique_ptr<FluenceSolver> solver;  ///< kept between builds: it warm-starts
        std::uint64_t classificationSerial = ~std::uint64_t(0);
        std::uint64_t lightingSerial = ~std::uint64_t(0);
        FluenceSettings settings;
        std::uint64_t content = 0;  ///< counts completed builds
    };
    bool fluenceCurrent(const FluenceLevel& level, const RenderSettings& s) const;
    /// Builds `level` (coarse or fine) for the current classification and lighting.
    FluenceStats buildFluence(FluenceLevel& level, const RenderSettings& s, bool coarse,
                              const PrepareOptions& options);
    void prepareFluence(const RenderSettings& s, const PrepareOptions& options,
                        PrepareResult& result);
    static int fineDownsample(const RenderSettings& s);
    static int coarseDownsample(const RenderSettings& s);
    bool levelMatches(const LightLevel& level, const RenderSettings& s, int downsample) const;
    bool levelCurrent(const LightLevel& level, const RenderSettings& s, int downsample) const;
    LightVolumeStats bringUpToDate(LightLevel& level, const RenderSettings& s, int downsample,
                                   const PrepareOptions& options);
    void setVolume(std::shared_ptr<const Volume> volume);
    void setClassification(const TransferFunction& tf, const std::vector<Material>& materials,
                           PrepareResult& result);
    void updateTemplates(PrepareResult& result);
    void setCut(std::shared_ptr<const CutMask> cut);

    std::shared_ptr<const Volume> volume_;
    VolumeSampler sampler_;
    BlockGrid blocks_;
    GradientVolume gradients_;
    std::vector<std::uint8_t> blockVisible_;
    Histogram histogram_;
    double referenceStep_ = 1.0;
    glm::dmat4 voxelFromWorld_{1.0};
    glm::dmat3 worldFromVoxelLinear_{1.0};

    TransferFunction transferFunction_;
    std::vector<Material> materials_;
    bool classified_ = false;
    Classification classification_;
    TemplateLibrary templates_;
    bool templatesCurrent_ = false;  ///< templates_ is up to date with the classification
    Lighting lighting_;
    bool lit_ = false;
    std::shared_ptr<const CutMask> cut_;
    std::optional<MajorantGrid> majorants_;
    std::uint64_t majorantSerial_ = ~std::uint64_t(0);  ///< classification serial it was built at

    LightLevel fine_, coarse_;
    /// Which level (0 none, 1 coarse, 2 fine) at which content the last prepare() left for
    /// lightVolume(), so serials_.lightVolume moves only when that changes.
    int servedLevel_ = 0;
    std::uint64_t servedContent_ = 0;
    std::uint64_t lightEvaluations_ = 0;
    FluenceLevel fineFluence_, coarseFluence_;
    int servedFluenceLevel_ = 0;  ///< as servedLevel_, for fluence()
    std::uint64_t servedFluenceContent_ = 0;
    Serials serials_;
};

}  // namespace diaphane
