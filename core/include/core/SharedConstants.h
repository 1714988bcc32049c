#pragma once
// Every constant the CPU renderers and the shaders share, defined once. The build writes the
// shaders' constants.glsl from this list (render/tools/WriteShaderConstants.cpp), so a shader
// cannot drift from the C++: add a constant here and both sides have it.
//
// DIAPHANE_SHARED_CONSTANTS(FLOAT, INT) calls FLOAT(name, value) or INT(name, value) per constant.

// clang-format off
#define DIAPHANE_SHARED_CONSTANTS(FLOAT, INT)                                                     \
    /* A ray stops when its transmittance falls below this (early ray termination). */            \
    FLOAT(kTerminationTransmittance, 1e-3f)                                                       \
    /* Blinn-Phong: diffuse and specular weights and exponent. */                                 \
    FLOAT(kPhongDiffuse, 1.0f)                                                                    \
    FLOAT(kPhongSpecular, 0.25f)                                                                  \
    FLOAT(kPhongShininess, 32.0f)                                                                 \
    /* Gradients (scalar units per mm) below kGradientLow give S = 1, above kGradientHigh full */ \
    /* Phong; in between the two blend, so homogeneous interiors do not shade by noise. */        \
    FLOAT(kGradientLow, 2.0f)                                                                     \
    FLOAT(kGradientHigh, 20.0f)                                                                   \
    /* Label maps: the indicator gradient (per mm) times this times the largest spacing is the */ \
    /* gradient Phong weighs, so a sharp label edge (0 to 1 over two voxels) shades in full.   */ \
    FLOAT(kLabelGradientScale, 80.0f)                                                             \
    /* Entries of the classification lookup table. */                                            \
    INT(kTableSize, 4096)                                                                         \
    /* A shadow ray stops once its optical depth passes this (transmittance e^-20). */            \
    FLOAT(kShadowMaxOpticalDepth, 20.0f)                                                          \
    /* The template thin-part test stops once its optical depth passes this. */                   \
    FLOAT(kTemplateMaxOpticalDepth, 30.0f)                                                        \
    /* Lights a scene may have on the GPU (uniform arrays are fixed in size). */                  \
    INT(kMaxLights, 8)                                                                            \
    /* A ray never takes more segments than this, whatever its length (a guard). */               \
    INT(kMaxSegments, 1 << 20)                                                                    \
    /* Per-voxel rotations of a template about the light direction, against visible patterns. */ \
    INT(kRotations, 8)                                                                            \
    /* Templates are chosen per cell of this many cells per voxel along each axis. */             \
    INT(kChoiceCellsPerVoxel, 4)                                                                  \
    /* A point light's radiance() holds at this distance (mm); inverse square beyond. */          \
    FLOAT(kPointReferenceMm, 1000.0f)                                                             \
    /* Method fluence: a ray segment optically thicker than this is split into parts (at most */  \
    /* kFluenceMaxParts), each sampled at its own midpoint: the light falls off within a mean */ \
    /* free path of a lit surface, and one sample per thick segment misjudges it. */             \
    FLOAT(kFluenceSegmentOpticalDepth, 0.25f)                                                     \
    INT(kFluenceMaxParts, 8)
// clang-format on

namespace diaphane::shared {

#define DIAPHANE_SHARED_FLOAT(name, value) inline constexpr float name = value;
#define DIAPHANE_SHARED_INT(name, value) inline constexpr int name = value;
DIAPHANE_SHARED_CONSTANTS(DIAPHANE_SHARED_FLOAT, DIAPHANE_SHARED_INT)
#undef DIAPHANE_SHARED_FLOAT
#undef DIAPHANE_SHARED_INT

}  // namespace diaphane::shared
