#pragma once
// A scatterer template (METHOD.md §2): the points ("photons") where light entering a homogeneous
// block of one material is absorbed, with the energy absorbed at each. Offsets are in units of
// the material's mean free path (lambda = 1 / sigma_t), relative to the entry point, with the
// light travelling along +z at entry. Photons are sorted by energy, largest first.

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace diaphane {

struct Photon {
    glm::vec3 offset{0.0f};  ///< mean free paths from the template centre
    float energy = 0.0f;     ///< fraction of the initial energy absorbed here
    bool operator==(const Photon&) const = default;
};

/// What generation is asked to do. Defaults are the paper's setting (opacity 0.5, threshold 0.01).
struct TemplateParams {
    /// Opacity per reference step (the paper's 1 - T(d)) and single-scattering albedo. The
    /// fraction absorbed at each interaction is a = opacity * (1 - albedo): albedo 0 is the
    /// paper's reading (a = opacity), albedo 1 absorbs nothing and relies on the threshold and
    /// caps.
    float opacity = 0.5f;
    float albedo = 0.0f;
    /// Sets the critical angle asin(1/n) within which refracted directions are drawn.
    float refractiveIndex = 1.4f;
    /// The initial energy 1 is split evenly over this many lights, spread around +z.
    int initialLights = 4;
    /// A branch whose energy falls below this deposits what it has and stops.
    float threshold = 0.01f;
    std::uint32_t seed = 1;
    /// Photons closer than one cell of this size (mean free paths) merge.
    float mergeGrid = 0.25f;
    /// Caps for the hard cases of METHOD.md §9; energy they stop is reported, never lost silently.
    int maxPhotons = 512;
    float maxExtent = 6.0f;  ///< mean free paths from the centre
    int maxDepth = 48;       ///< interactions along one branch
    /// Interactions in all; past it every open branch deposits where it is (threshold -> 0).
    int maxInteractions = 20000;

    /// Absorbed fraction per interaction.
    double absorption() const;
    /// A stable 64-bit key of every field (for "regenerate only what changed").
    std::uint64_t hash() const;
    bool operator==(const TemplateParams&) const = default;
};

struct ScatterTemplate {
    std::vector<Photon> photons;  ///< sorted by energy, descending
    /// Energy of branches stopped outside maxExtent or refused by maxPhotons (not in photons).
    double droppedEnergy = 0.0;
    /// Energy deposited early because a branch hit maxDepth or maxInteractions (in photons).
    double cappedEnergy = 0.0;
    int interactions = 0;  ///< branch steps taken

    double energySum() const;
    /// Largest photon's share of the deposited energy.
    double largestShare() const;
    /// Mean distance of the photons from the centre, energy-weighted, in mean free paths.
    double meanDistance() const;
};

/// 32 bits per photon as in the paper: x, y, z as signed 8-bit fractions of positionScale and
/// the energy as 8 bits of sqrt(energy / energyScale), which keeps small energies precise. Two
/// floats per template hold the scales.
struct PackedTemplate {
    float positionScale = 1.0f;  ///< largest |coordinate|, mean free paths
    float energyScale = 1.0f;    ///< largest energy
    std::vector<std::uint32_t> words;

    std::size_t bytes() const { return words.size() * 4 + 2 * sizeof(float); }
    Photon photon(std::size_t i) const { return unpack(words[i]); }
    Photon unpack(std::uint32_t word) const;
};

PackedTemplate packTemplate(const ScatterTemplate& t);
/// Float storage: 16 bytes per photon.
inline std::size_t floatBytes(const ScatterTemplate& t) {
    return t.photons.size() * sizeof(Photon);
}

}  // namespace diaphane
