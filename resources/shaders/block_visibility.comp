#version 450 core
// Which blocks the current classification makes visible, as BlockGrid::visibility: a block is
// visible when some table entry between its min and max scalar (whole entries, conservative)
// has sigma_t > 0. A prefix count of such entries answers that in two fetches. Runs after every
// classification change; the volume is not touched.
#include "classification.glsl"
#include "volume.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(rg32f, binding = 0) uniform readonly image3D uBlockRanges;
layout(r8ui, binding = 1) uniform writeonly uimage3D uBlockVisibleOut;
layout(binding = 5) uniform isampler1D uVisibleCount;  // entries 0..i with sigma_t > 0

void main() {
    const ivec3 b = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(b, uBlockDims.xyz))) return;
    const vec2 range = imageLoad(uBlockRanges, b).rg;
    const int first = int(floor(tableIndex(range.x)));
    const int last = int(ceil(tableIndex(range.y)));
    const int before = first > 0 ? texelFetch(uVisibleCount, first - 1, 0).r : 0;
    const bool visible = texelFetch(uVisibleCount, last, 0).r > before;
    imageStore(uBlockVisibleOut, b, uvec4(visible ? 1u : 0u));
}
