#pragma once
// C++ mirrors of the shaders' uniform and storage blocks (std140 / std430), and the binding
// points and texture units the shaders declare with layout(binding = N). Only vec4, ivec4 and
// mat4 members, whose std140 layout is the tight one of glm; ShaderTest compares each size
// with the compiler's layout and each binding with the program's.

#include <cstdint>
#include <glm/glm.hpp>

#include "core/Light.h"
#include "core/SharedConstants.h"

namespace diaphane::render {

inline constexpr int kMaxLights = shared::kMaxLights;
inline constexpr int kTemplateRotations = shared::kRotations;

namespace binding {
// Uniform blocks.
inline constexpr int kFrameBlock = 0;
inline constexpr int kVolumeBlock = 1;
inline constexpr int kLightingBlock = 2;
inline constexpr int kClassificationBlock = 3;
inline constexpr int kTemplateBlock = 4;
// Storage blocks.
inline constexpr int kRayStatsBlock = 0;
inline constexpr int kTemplateMaterialsBlock = 1;
inline constexpr int kTemplatesBlock = 2;
inline constexpr int kPackedPhotonsBlock = 3;
inline constexpr int kFloatPhotonsBlock = 4;
// Texture units.
inline constexpr int kVolumeScalar = 0;
inline constexpr int kVolumeColor = 1;
inline constexpr int kOpticsTable = 2;
inline constexpr int kMaterialTable = 3;
inline constexpr int kBlockVisible = 4;
/// The scissors' cut mask (cut.glsl).
inline constexpr int kCutMask = 5;
/// templates-cached: light i's light volume on unit kLightVolume + i (kMaxLights units).
inline constexpr int kLightVolume = 6;
/// fluence: light i's transmittance on unit kFluenceTransmittance + i and its collided S_c on
/// kFluenceCollided + i (the light volume's units: a program reads one or the other).
inline constexpr int kFluenceTransmittance = 6;
inline constexpr int kFluenceCollided = kFluenceTransmittance + kMaxLights;
/// light_volume_build.comp: the transmittance grid that weighs the photons (global shadow).
inline constexpr int kShadowGrid = kFluenceCollided + kMaxLights;
static_assert(kShadowGrid == 22, "light_volume_build.comp declares binding = 22");
// Image units: the compute passes' grids, the ray state kept between passes.
inline constexpr int kRayColorImage = 2;
inline constexpr int kRayCursorImage = 3;
// Plain uniforms of the ray-casting programs (work.glsl).
inline constexpr int kPassLocation = 0;
inline constexpr int kWorkBudgetLocation = 1;
inline constexpr int kSentinelTripsLocation = 2;
// templates-cached (light_volume.glsl): voxels per light-volume cell along each axis.
inline constexpr int kLightVolumeDownsampleLocation = 3;
// fluence (fluence.glsl): voxels per transmittance cell, voxels per collided cell (vec3).
inline constexpr int kFluenceTransmittanceCellLocation = 3;
inline constexpr int kFluenceCollidedCellLocation = 4;
}  // namespace binding

struct FrameBlock {  // frame.glsl
    glm::vec4 eye{0.0f};
    glm::vec4 forward{0.0f};
    glm::vec4 right{0.0f};
    glm::vec4 up{0.0f};
    glm::vec4 projection{0.0f};
    glm::ivec4 image{0};
    glm::vec4 step{0.0f};
    glm::ivec4 switches{0};
    glm::vec4 cropMin{0.0f};
    glm::vec4 cropMax{0.0f};
    glm::vec4 planePoint{0.0f};
    glm::vec4 planeNormal{0.0f};
};

struct VolumeBlock {  // volume.glsl
    glm::mat4 voxelFromWorld{1.0f};
    glm::mat4 worldFromVoxel{1.0f};
    glm::mat4 worldFromVoxelGradient{1.0f};
    glm::ivec4 dims{0};
    glm::ivec4 blockDims{0};
    glm::vec4 scalarDecode{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec4 invTwoSpacing{0.5f};
};

struct GpuLightBlock {  // lights.glsl, struct GpuLight
    glm::vec4 direction{0.0f};
    glm::vec4 position{0.0f};
    glm::vec4 radiance{0.0f};
};

struct LightingBlock {  // lights.glsl
    glm::vec4 ambient{0.0f};
    glm::ivec4 lightCount{0};
    GpuLightBlock lights[kMaxLights];
};

struct ClassificationBlock {  // classification.glsl
    glm::vec4 table{0.0f, 1.0f, 0.0f, 0.0f};
};

struct RayStatsBlock {  // stats.glsl (std430)
    std::uint32_t samples = 0;
    std::uint32_t skippedBlocks = 0;
    std::uint32_t photonsRead = 0;
    std::uint32_t unfinishedRays = 0;
    std::uint32_t loopsCut = 0;
};

struct TemplateBlock {  // template_data.glsl
    glm::ivec4 switches{0};
    glm::vec4 params{0.0f};
    glm::vec4 rotations[kTemplateRotations];
};

struct GpuMaterialEntry {  // template_data.glsl, struct GpuMaterial (std430)
    std::int32_t firstTemplate = 0;
    std::int32_t templateCount = 0;
    float scaleMm = 0.0f;
    float opacity = 0.0f;
    float refractiveIndex = 1.0f;
    float pad[3] = {0.0f, 0.0f, 0.0f};
};

struct GpuTemplateEntry {  // template_data.glsl, struct GpuTemplate (std430)
    std::uint32_t firstPhoton = 0;
    std::uint32_t photonCount = 0;
    float positionScale = 1.0f;
    float energyScale = 1.0f;
};

static_assert(sizeof(FrameBlock) == 12 * 16);
static_assert(sizeof(VolumeBlock) == 3 * 64 + 4 * 16);
static_assert(sizeof(TemplateBlock) == (2 + kTemplateRotations) * 16);
static_assert(sizeof(GpuMaterialEntry) == 32 && sizeof(GpuTemplateEntry) == 16);
static_assert(sizeof(LightingBlock) == 2 * 16 + kMaxLights * 3 * 16);

/// The lighting block of a scene's lights (at most kMaxLights; the caller checks).
LightingBlock lightingBlock(const Lighting& lighting);

}  // namespace diaphane::render
