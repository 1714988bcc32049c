// Optional counts of a frame (RayCastStats on the CPU): samples classified and empty blocks
// jumped over. Counting costs atomics, so only tests switch it on (uSwitches.z).
#include "frame.glsl"

layout(std430, binding = 0) buffer RayStatsBlock {
    uint uSamples;
    uint uSkippedBlocks;
};

void countSample() {
    if (uSwitches.z != 0) atomicAdd(uSamples, 1u);
}

void countSkippedBlock() {
    if (uSwitches.z != 0) atomicAdd(uSkippedBlocks, 1u);
}
