#include "core/PreparedScene.h"

#include <algorithm>
#include <chrono>

#include "core/Error.h"

namespace diaphane {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// The coarse light volume of a progressive build: a quarter of the resolution per axis.
constexpr int kCoarseDownsample = 4;

// Records which level (0 none, 1 coarse, 2 fine) at which content is served now; true when that
// differs from what was served, so the renderers' serial must move.
bool moveServed(int& level, std::uint64_t& content, int newLevel, std::uint64_t newContent) {
    const bool moved = newLevel != level || newContent != content;
    level = newLevel;
    content = newContent;
    return moved;
}

}  // namespace

PreparedScene::PreparedScene(const Scene& scene, const RenderSettings& settings) {
    prepare(scene, settings);
}

int PreparedScene::fineDownsample(const RenderSettings& s) {
    return std::max(1, s.lightVolume.downsample);
}

int PreparedScene::coarseDownsample(const RenderSettings& s) {
    return std::max(kCoarseDownsample, fineDownsample(s));
}

void PreparedScene::setVolume(std::shared_ptr<const Volume> volume) {
    // Free the old volume's derived data first: two samplers of a large volume may not fit.
    fine_ = {};
    coarse_ = {};
    fineFluence_ = {};  // its solver reads sampler_
    coarseFluence_ = {};
    majorants_.reset();
    blocks_ = {};
    gradients_ = {};
    sampler_ = {};
    volume_ = std::move(volume);
    sampler_ = VolumeSampler(*volume_);
    blocks_ = BlockGrid(sampler_);
    histogram_ = volume_->histogram(Classification::kTableSize);
    voxelFromWorld_ = volume_->voxelFromWorld();
    worldFromVoxelLinear_ = glm::dmat3(volume_->worldFromVoxel());
    referenceStep_ = Scene{volume_}.referenceStepMm();
    classified_ = false;
    templatesCurrent_ = false;  // the histogram decides which materials need templates
    lit_ = false;
    ++serials_.volume;
}

void PreparedScene::setClassification(const TransferFunction& tf,
                                      const std::vector<Material>& materials,
                                      PrepareResult& result) {
    const auto start = std::chrono::steady_clock::now();
    transferFunction_ = tf;
    materials_ = materials;
    classification_ = Classification(tf, materials, volume_->valueRange(), referenceStep_);
    blockVisible_ = blocks_.visibility(classification_);
    templatesCurrent_ = false;  // made by the first prepare for a method that reads them
    classified_ = true;
    ++serials_.classification;
    result.classificationChanged = true;
    result.classificationMs = msSince(start);
}

void PreparedScene::updateTemplates(PrepareResult& result) {
    const auto start = std::chrono::steady_clock::now();
    const std::shared_ptr<const TemplateSet> before = templates_.current();
    result.templateUpdate = templates_.update(materials_, histogram_, transferFunction_);
    result.templatesUpdated = true;
    if (templates_.current()->perMaterial != before->perMaterial) ++serials_.templates;
    templatesCurrent_ = true;
    result.classificationMs += msSince(start);
}

void PreparedScene::setCut(std::shared_ptr<const CutMask> cut) {
    if (cut && !cut->empty() && cut->dims() != volume_->dims()) {
        throw Error("the scissors' cut mask does not fit the volume (" +
                    std::to_string(cut->dims().x) + "x" + std::to_string(cut->dims().y) + "x" +
                    std::to_string(cut->dims().z) + " voxels)");
    }
    cut_ = std::move(cut);
    ++serials_.cut;
}

bool PreparedScene::current(const Scene& scene, const RenderSettings& settings) const {
    if (!volume_ || scene.volume != volume_ || !classified_ || !lit_) return false;
    if (!(scene.transferFunction == transferFunction_) || !(scene.materials == materials_)) {
        return false;
    }
    if (!(scene.lighting == lighting_) || scene.cut != cut_) return false;
    if (classification_.tabulatedStepMm() != settings.stepFactor * referenceStep_) return false;
    const MethodInfo& m = methodInfo(settings.method);
    if (m.needsTemplates && !templatesCurrent_) return false;
    if (!m.rayCast && (!majorants_ || majorantSerial_ != serials_.classification)) return false;
    if (m.needsFluence && !fluenceComplete(settings)) return false;
    return !m.needsLightVolume || lightVolumeComplete(settings);
}

PrepareResult PreparedScene::prepare(const Scene& scene, const RenderSettings& settings,
                                     const PrepareOptions& options) {
    if (!scene.volume || scene.volume->empty()) throw Error("the scene has no volume to render");
    PrepareResult result;
    if (scene.volume != volume_) {
        setVolume(scene.volume);
        result.volumeChanged = true;
    }
    if (!classified_ || !(scene.transferFunction == transferFunction_) ||
        !(scene.materials == materials_)) {
        setClassification(scene.transferFunction, scene.materials, result);
    }
    if (scene.cut != cut_ || result.volumeChanged) {
        setCut(scene.cut);
        result.cutChanged = true;
    }
    if (!lit_ || !(scene.lighting == lighting_)) {
        lighting_ = scene.lighting;
        lit_ = true;
        fine_.lightingCurrent = false;
        coarse_.lightingCurrent = false;
        ++serials_.lighting;
        result.lightingChanged = true;
    }
    // The ray caster's opacity of one step per table entry: a new table or step factor.
    const double stepMm = settings.stepFactor * referenceStep_;
    if (classification_.tabulatedStepMm() != stepMm) classification_.tabulateStep(stepMm);
    const MethodInfo& method = methodInfo(settings.method);
    if (settings.method == Method::Phong && options.gradients && gradients_.empty() &&
        !sampler_.isLabelMap()) {
        gradients_ = GradientVolume(sampler_, settings.threads);
    }
    // Templates only for methods that read them (the light volume reads them too).
    if (method.needsTemplates && !templatesCurrent_) updateTemplates(result);
    if (!method.rayCast && majorantSerial_ != serials_.classification) {
        majorants_.emplace(blocks_, sampler_.dims(), classification_);
        majorantSerial_ = serials_.classification;
    }
    if (method.needsLightVolume) {
        const int fine = fineDownsample(settings), coarse = coarseDownsample(settings);
        const bool fineMatches = levelMatches(fine_, settings, fine);
        // Coarse first for every edit the fine level has not seen: a new light, and also a
        // classification edit (a preset or an opacity of 0 reaches most cells, and the fine
        // level's incremental update took 10-15 s on a 512 x 512 x 48 CT with nothing shown).
        if (options.coarseFirst && coarse > fine && !levelCurrent(fine_, settings, fine) &&
            !levelCurrent(coarse_, settings, coarse)) {
            // The edit at a quarter of the resolution first; the fine level on the next call.
            result.lightVolume = bringUpToDate(coarse_, settings, coarse, options);
            result.complete = false;
        } else if (fineMatches || !options.coarseFirst || coarse == fine ||
                   !levelCurrent(fine_, settings, fine)) {
            result.lightVolume = bringUpToDate(fine_, settings, fine, options);
            // A coarse level left from an earlier edit is stale once the fine one is current.
            if (coarse > fine && !levelCurrent(coarse_, settings, coarse)) coarse_ = {};
        }
        result.cancelled = result.lightVolume.cancelled;
        if (result.cancelled) result.complete = false;
        int served = 0;
        std::uint64_t content = 0;
        if (levelCurrent(fine_, settings, fine)) {
            served = 2;
            content = fine_.content;
            result.lightVolumeDownsample = fine;
        } else if (levelCurrent(coarse_, settings, coarse)) {
            served = 1;
            content = coarse_.content;
            result.lightVolumeDownsample = coarse;
            result.complete = false;
        }
        if (moveServed(servedLevel_, servedContent_, served, content)) ++serials_.lightVolume;
    }
    if (method.needsFluence) prepareFluence(settings, options, result);
    return result;
}

bool PreparedScene::fluenceCurrent(const FluenceLevel& level, const RenderSettings& s) const {
    return level.solver && level.solver->valid() &&
           level.classificationSerial == serials_.classification &&
           level.lightingSerial == serials_.lighting && level.settings == s.fluence;
}

FluenceStats PreparedScene::buildFluence(FluenceLevel& level, const RenderSettings& s, bool coarse,
                                         const PrepareOptions& options) {
    FluenceOptions fo;
    fo.threads = s.threads;
    fo.cancel = options.cancel;
    fo.rule.surfaceGain = s.fluence.surfaceGain;
    if (options.progress) {
        fo.progress = [&](double fraction, const std::string&) { options.progress(fraction); };
    }
    if (coarse) {
        // The first frame after an edit: a small grid, a few iterations, T at its cells.
        const int across = s.fluence.coarseCellsAcross;
        fo.rule.maxCells = std::size_t(across) * across * across;
        fo.rule.maxIterations = std::max(1, s.fluence.coarseIterations);
        fo.averagedSweeps = 0;
        fo.normalizeSource = false;
        // T at half the coarse cells in one sweep (no probe sweep for the plan first).
        const glm::ivec3 d = sampler_.dims();
        fo.transmittanceCellVoxels = std::max(1, std::max({d.x, d.y, d.z}) / (2 * across));
    } else {
        fo.rule.cellMm = s.fluence.cellMm;
        if (s.fluence.maxCells > 0) fo.rule.maxCells = std::size_t(s.fluence.maxCells);
        fo.averagedSweeps = s.fluence.averagedSweeps;
    }
    if (!level.solver) {
        level.solver = std::make_unique<FluenceSolver>(sampler_, voxelFromWorld_, referenceStep_);
    }
    const FluenceStats stats = level.solver->build(classification_, lighting_, fo);
    if (!stats.cancelled) {
        level.classificationSerial = serials_.classification;
        level.lightingSerial = serials_.lighting;
        level.settings = s.fluence;
        ++level.content;
    }
    return stats;
}

void PreparedScene::prepareFluence(const RenderSettings& s, const PrepareOptions& options,
                                   PrepareResult& result) {
    const bool withCoarse = s.fluence.coarseCellsAcross > 0;
    if (!fluenceCurrent(fineFluence_, s)) {
        const bool coarseFirst =
            options.coarseFirst && withCoarse && !fluenceCurrent(coarseFluence_, s);
        result.fluence =
            buildFluence(coarseFirst ? coarseFluence_ : fineFluence_, s, coarseFirst, options);
        result.fluenceBuilt = true;
        if (coarseFirst) result.complete = false;
        if (result.fluence.cancelled) {
            result.cancelled = true;
            result.complete = false;
        }
    }
    // A coarse solution left from an earlier edit is of no use once the fine one is current.
    if (fluenceCurrent(fineFluence_, s) && coarseFluence_.solver) coarseFluence_ = {};
    int served = 0;
    std::uint64_t content = 0;
    if (fluenceCurrent(fineFluence_, s)) {
        served = 2;
        content = fineFluence_.content;
    } else if (fluenceCurrent(coarseFluence_, s)) {
        served = 1;
        content = coarseFluence_.content;
        result.complete = false;
    }
    result.fluenceLevel = served;
    if (moveServed(servedFluenceLevel_, servedFluenceContent_, served, content)) {
        ++serials_.fluence;
    }
}

const FluenceSolver* PreparedScene::fluence(const RenderSettings& s) const {
    if (fluenceCurrent(fineFluence_, s)) return fineFluence_.solver.get();
    if (fluenceCurrent(coarseFluence_, s)) return coarseFluence_.solver.get();
    return nullptr;
}

bool PreparedScene::fluenceComplete(const RenderSettings& s) const {
    return fluenceCurrent(fineFluence_, s);
}

bool PreparedScene::levelMatches(const LightLevel& level, const RenderSettings& s,
                                 int downsample) const {
    return level.volume && level.lightingCurrent && level.volume->valid() &&
           level.volume->matches(s, downsample);
}

bool PreparedScene::levelCurrent(const LightLevel& level, const RenderSettings& s,
                                 int downsample) const {
    return levelMatches(level, s, downsample) &&
           level.classificationSerial == serials_.classification;
}

LightVolumeStats PreparedScene::bringUpToDate(LightLevel& level, const RenderSettings& s,
                                              int downsample, const PrepareOptions& options) {
    LightVolumeStats stats;
    const bool matches = levelMatches(level, s, downsample);
    if (matches && level.classificationSerial == serials_.classification) {
        // A camera move: same light, options and classification, nothing to look at.
        const glm::ivec3 d = level.volume->dims();
        stats.cells = std::uint64_t(d.x) * d.y * d.z;
        return stats;
    }
    LightVolumeControl control{options.cancel, options.progress};
    if (matches) {
        // Same light and options: only a classification edit can have changed anything.
        const std::uint64_t before = level.volume->generation();
        stats = level.volume->update(level.classification, classification_, templates(), lighting_,
                                     s, s.threads, control);
        if (level.volume->generation() != before) ++level.content;
    } else {
        LightVolumeOptions lvo = s.lightVolume;
        lvo.downsample = downsample;
        level.volume =
            std::make_unique<LightVolume>(sampler_, voxelFromWorld_, referenceStep_, lvo);
        stats = level.volume->build(classification_, templates(), lighting_, s, s.threads, control);
        level.lightingCurrent = true;
        ++level.content;
    }
    lightEvaluations_ += stats.evaluated;
    if (stats.cancelled) {
        level = {};  // half-evaluated cells are of no use; a later prepare() starts over
        return stats;
    }
    level.classification = classification_;
    level.classificationSerial = serials_.classification;
    return stats;
}

const LightVolume* PreparedScene::lightVolume(const RenderSettings& s) const {
    if (levelCurrent(fine_, s, fineDownsample(s))) return fine_.volume.get();
    if (levelCurrent(coarse_, s, coarseDownsample(s))) return coarse_.volume.get();
    return nullptr;
}

bool PreparedScene::lightVolumeComplete(const RenderSettings& s) const {
    return levelCurrent(fine_, s, fineDownsample(s));
}

std::size_t PreparedScene::lightVolumeBytes() const {
    return fine_.volume ? fine_.volume->bytes() : 0;
}

DerivedBytes PreparedScene::derivedBytes() const {
    DerivedBytes b;
    b.sampler = sampler_.bytes();
    b.blocks = std::size_t(blocks_.blockCount()) * sizeof(glm::vec2) + blockVisible_.size();
    b.gradients = gradients_.bytes();
    if (const auto set = templates_.current()) {
        for (const auto& m : set->perMaterial) {
            if (m) b.templates += m->floatBytes() + m->packedBytes();
        }
    }
    if (majorants_) {
        const glm::ivec3 d = majorants_->cellDims();
        b.majorants = std::size_t(d.x) * d.y * d.z * sizeof(float);
    }
    for (const LightLevel* level : {&fine_, &coarse_}) {
        if (level->volume) b.lightVolume += level->volume->bytes();
    }
    for (const FluenceLevel* level : {&fineFluence_, &coarseFluence_}) {
        if (!level->solver || !level->solver->valid()) continue;
        b.fluence += level->solver->collided().bytes();
        for (int l = 0; l < level->solver->lightCount(); ++l) {
            if (const TransmittanceGrid* t = level->solver->transmittance(l)) {
                b.fluence += t->values().size() * sizeof(float);
            }
        }
    }
    return b;
}

}  // namespace diaphane
