// Counts of a frame. Always: rays paused for the next pass and whether the driver cut a loop
// (work.glsl). Optionally, as RayCastStats on the CPU: samples classified, empty blocks jumped
// over and template photons read; those cost atomics, so only tests and the benchmark's fetch
// counts switch them on (uSwitches.z).
#include "frame.glsl"

layout(std430, binding = 0) buffer RayStatsBlock {
    uint uSamples;
    uint uSkippedBlocks;
    uint uPhotonsRead;
    uint uUnfinishedRays;
    uint uLoopsCut;
};

void countUnfinishedRay() { atomicAdd(uUnfinishedRays, 1u); }

void reportLoopsCut() { atomicOr(uLoopsCut, 1u); }

void countSample() {
    if (uSwitches.z != 0) atomicAdd(uSamples, 1u);
}

void countPhotonRead() {
    if (uSwitches.z != 0) atomicAdd(uPhotonsRead, 1u);
}

void countSkippedBlock() {
    if (uSwitches.z != 0) atomicAdd(uSkippedBlocks, 1u);
}
