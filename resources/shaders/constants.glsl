// Constants shared with the CPU reference: core/RenderSettings.h (namespace raycast) and
// core/Classification.h. ShaderTest checks every value against the C++ one.
const float kTerminationTransmittance = 1e-3;
const float kPhongDiffuse = 1.0;
const float kPhongSpecular = 0.25;
const float kPhongShininess = 32.0;
const float kGradientLow = 2.0;
const float kGradientHigh = 20.0;
const int kTableSize = 4096;
// CpuRayCaster::transmittanceToLight stops once the optical depth passes this.
const float kShadowMaxOpticalDepth = 20.0;
// Uniform arrays are fixed in size; GpuRayCaster refuses scenes with more lights.
const int kMaxLights = 8;
// A ray never takes more segments than this, whatever its length (a guard, never reached).
const int kMaxSegments = 1 << 20;
// core/RenderSettings.h, namespace templates.
const int kRotations = 8;
const int kChoiceCellsPerVoxel = 4;
// TemplateEstimator stops the thin-part test once the optical depth passes this.
const float kTemplateMaxOpticalDepth = 30.0;
