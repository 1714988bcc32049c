// Work accounting for multi-pass frames. llvmpipe stops every loop of a shader invocation once
// the invocation has run 65535 loop iterations in all (gallivm's LP_MAX_TGSI_LOOP_ITERATIONS),
// silently: a long ray would just end. So every loop adds its iterations to gWork, the ray loop
// pauses when gWork reaches uWorkBudget, and the next pass resumes the ray from its saved state.
// loopsWereCut() tells whether the driver cut a loop anyway (then the host halves the budget and
// renders the frame again); on other drivers the budget is unlimited and a frame is one pass.
layout(location = 0) uniform int uPass;           // 0 starts every ray, > 0 resumes
layout(location = 1) uniform int uWorkBudget;     // loop iterations per pass and pixel
layout(location = 2) uniform int uSentinelTrips;  // 2, as a uniform so it is not unrolled

int gWork = 0;

void spend(int iterations) { gWork += iterations; }

bool outOfWork() { return gWork >= uWorkBudget; }

// A loop of uSentinelTrips iterations completes unless the driver's limit was reached.
bool loopsWereCut() {
    int trips = 0;
    for (int i = 0; i < uSentinelTrips; ++i) ++trips;
    return trips != uSentinelTrips;
}
