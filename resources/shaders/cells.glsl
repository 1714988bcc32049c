// The cell grids of the lighting stages (TransmittanceGrid, LightVolume): cell c of cells that
// span cs voxels per axis is centred at voxel c * cs + (cs - 1) / 2, clamped into the volume.
#include "volume.glsl"

vec3 cellCentre(ivec3 c, int cs) {
    return min(vec3(c) * float(cs) + 0.5 * float(cs - 1), vec3(uDims.xyz - 1));
}
