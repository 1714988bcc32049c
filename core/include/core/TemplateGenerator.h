#pragma once
// The paper's template generation (METHOD.md §3), in its energy-conserving reading: at each
// interaction a fraction a is absorbed and stored as a photon; the rest (1 - a) E splits into a
// refracted branch (1 - a) E cos(theta') continuing within the critical angle and a reflected
// branch (1 - a) E (1 - cos(theta')) turned back. Branches move one mean free path between
// interactions (the paper's deterministic branching tree); a branch below the threshold deposits
// what is left where it stops. Photon energies plus droppedEnergy equal 1 to rounding.
//
// Bit-identical for the same parameters on any machine: a counter-based generator, IEEE
// arithmetic and sqrt only (no libm transcendental functions), and one fixed branch order.

#include "core/ScatterTemplate.h"

namespace diaphane {

ScatterTemplate generateTemplate(const TemplateParams& params);

}  // namespace diaphane
