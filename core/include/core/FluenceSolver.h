#pragma once
// The solved fluence of METHOD.md §11 for a ray-casting sample's S in L = ambient + radiance x S:
// with isotropic scattering the in-scattered radiance is sigma_s phi / (4 pi), so
//   S = phi / E = T + S_c,   S_c = phi_c / E,
// T the uncollided transmittance to the light (full resolution: it carries the sharp shadows) and
// phi_c the collided fluence, smooth, solved globally on a coarse grid:
//
// 1. T per light, by sweepTransmittance (or given by the caller, who keeps it for its samples);
// 2. the optics of the lit medium (SceneOptics) and from them the plan (FluencePlan::choose);
// 3. per cell, the mean over its voxels of sigma_t, sigma_s and the first-collision source
//    sigma_s phi_0 (so the coarse problem holds exactly the energy the fine one scatters);
// 4. per light, DiscreteOrdinates: source iteration with diffusion synthetic acceleration,
//    warm-started from the last build's solution when the grid is the same;
// 5. S_c = phi_c / E at the cell centres (E falls off for a point light) into a FluenceGrid.
//
// Phase: isotropic in the collided part. With Henyey-Greenstein g the collided solve uses the
// similarity (transport) coefficients sigma_s (1 - g), sigma_t - g sigma_s and re-emits the
// first-collision source isotropically; the single-scattered part, T times 4 pi p_HG(cos theta),
// is the sample's own (singleScatterPhase()).

#include <atomic>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/Classification.h"
#include "core/DiscreteOrdinates.h"
#include "core/FluenceGrid.h"
#include "core/FluencePlan.h"
#include "core/Light.h"
#include "core/TransmittanceGrid.h"
#include "core/VolumeSampler.h"

namespace diaphane {

struct FluenceOptions {
    FluenceRule rule;  ///< what the plan may choose, and overrides
    bool diffusionAcceleration = true;
    double diffusionTolerance = 1e-2;  ///< TransportOptions::diffusionTolerance
    bool rotateDirections = false;
    /// Sweeps with fresh directions averaged after convergence (TransportOptions::averagedSweeps);
    /// at most 3 where the plan's cells are two mean free paths thick or more.
    int averagedSweeps = 8;
    SweepClosure closure = SweepClosure::Exponential;
    float phaseG = 0.0f;  ///< Henyey-Greenstein asymmetry, (-1, 1)
    /// Resolution of the transmittance this solver sweeps itself, voxels per cell; 0 = half the
    /// plan's cell (after a sweep of about 64 cells across for the plan's optics): the cells'
    /// source needs no more, and a caller that wants full-resolution shadows for its samples
    /// keeps its own grid or asks for 1.
    int transmittanceCellVoxels = 0;
    /// Its optical-depth sampling (sweepTransmittance's stepsPerHalfVoxel).
    int transmittanceSteps = 1;
    /// Scale each light's swept first-collision source, per channel, to the total that
    /// PhotonTally::firstCollisionPower estimates without bias (65536 first flights, ~1 %).
    bool normalizeSource = true;
    /// The cells' medium is sampled once per sampleStride^3 voxels (at least 8 times per cell);
    /// 0 = half the plan's cell.
    int sampleStride = 0;
    std::uint64_t seed = 0;
    int threads = 0;  ///< 0 = all cores; does not change the result
    /// Polled throughout; when it becomes true build() returns with stats.cancelled and the
    /// previous grid left as it was.
    const std::atomic<bool>* cancel = nullptr;
    /// Called with the fraction done (0..1) and the stage ("transmittance", "cells", "light 1/2").
    std::function<void(double fraction, const std::string& stage)> progress;
};

struct FluenceLightStats {
    int iterations = 0;
    int diffusionIterations = 0;
    bool converged = false;
    std::vector<double> residuals;
    /// First-collision source, absorbed and leaked power of the collided solve (per channel, per
    /// unit irradiance).
    glm::dvec3 emitted{0.0}, absorbed{0.0}, leaked{0.0};
};

struct FluenceStats {
    FluencePlan plan;
    SceneOptics optics;
    double msTransmittance = 0.0;
    double msCells = 0.0;
    double msSolve = 0.0;
    double msTotal = 0.0;
    std::vector<FluenceLightStats> lights;
    bool warmStarted = false;
    bool cancelled = false;
};

class FluenceSolver {
public:
    /// The sampler must outlive the solver. voxelFromWorld: the volume's transform;
    /// referenceStepMm: ds_ref (the shadow rays of point lights use it).
    FluenceSolver(const VolumeSampler& sampler, const glm::dmat4& voxelFromWorld,
                  double referenceStepMm);

    /// Builds T (unless `uncollided` gives one grid per light) and S_c for these optics and
    /// lights. A given grid is read, not kept: it must stay alive while sample() is called.
    FluenceStats build(const Classification& classification, const Lighting& lighting,
                       const FluenceOptions& options,
                       const std::vector<const TransmittanceGrid*>& uncollided = {});

    /// S_c per light (empty when the plan skipped the collided solve).
    const FluenceGrid& collided() const { return grid_; }
    /// The transmittance of a light: the one given to build() or the one it swept.
    const TransmittanceGrid* transmittance(int light) const;
    /// S = T + S_c at a full-resolution voxel coordinate, isotropic phase. T is the grid's
    /// value one grid cell toward the light times the transmittance of that short segment,
    /// marched through the classified volume (two steps per voxel): interpolating T between
    /// voxel centres would brighten every surface thinner than a voxel (a one-voxel sheet by
    /// 14 %), the march keeps it sharp for two lookups.
    glm::vec3 sample(glm::vec3 voxel, int light) const;
    /// S = T + S_c with both read by trilinear interpolation alone (two texture fetches).
    glm::vec3 sampleGrids(glm::vec3 voxel, int light) const;
    /// The sharp transmittance of sample().
    float transmittanceAt(glm::vec3 voxel, int light) const;
    /// 4 pi p_HG(cosTheta): what multiplies T in S for a Henyey-Greenstein phase, with cosTheta
    /// between the light's travel and the scattered direction (1 for g = 0).
    static float singleScatterPhase(double cosTheta, double g);

    bool valid() const { return built_; }
    /// Lights of the last build (one transmittance grid and one S_c each).
    int lightCount() const { return int(transmittance_.size()); }
    const FluencePlan& plan() const { return plan_; }
    /// The cells' medium of the last build (empty when the collided solve was skipped).
    const CoarseMedium& medium() const { return medium_; }

private:
    struct CellSums;
    SceneOptics measureOptics(const Classification& classification, const Lighting& lighting,
                              int threads) const;
    CellSums accumulateCells(const Classification& classification, const Lighting& lighting,
                             const CellLayout& layout, int stride,
                             const std::vector<std::vector<glm::vec3>>& sweptSources,
                             int threads) const;
    /// A point in [0, 1)^3 from a hash of (index, k): deterministic jitter of the samples.
    static glm::vec3 jitter(std::uint64_t index, int k);
    /// E(x) / E_ref of a light at a voxel coordinate: 1 for a directional light.
    float irradianceFactor(const Light& light, glm::vec3 voxel) const;

    const VolumeSampler& sampler_;
    Classification classification_;  ///< of the last build, for the sharp transmittance
    Lighting lighting_;
    glm::dmat4 voxelFromWorld_;
    glm::dmat4 worldFromVoxel_;
    double referenceStep_;
    bool built_ = false;
    FluencePlan plan_;
    FluenceGrid grid_;
    CoarseMedium medium_;
    std::vector<TransmittanceGrid> swept_;
    std::vector<const TransmittanceGrid*> transmittance_;
    // The last solution per light, for a warm start.
    CellLayout warmLayout_;
    std::vector<std::vector<glm::vec3>> warm_;
};

}  // namespace diaphane
