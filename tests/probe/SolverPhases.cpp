// solver_phases: what the solved fluence costs on a 256^3 head phantom (CPU time and wall time
// of this process), as the application meets it: PreparedScene::prepare for method fluence
// with coarseFirst (the first frame after an edit), then the fine level, then a light change
// (coarse and fine again, the fine one warm-started), and FluenceSolver::build's phases.
//
//   solver_phases [size] [threads] [coarse cells across] [coarse only: 1]
//
// Timings on a machine shared with other builds say more in CPU time than in wall time.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/Phantoms.h"
#include "core/PreparedScene.h"

using namespace diaphane;

namespace {

double cpuMs() {
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
           (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-3;
}

void step(PreparedScene& p, const Scene& s, const RenderSettings& rs, const char* what) {
    PrepareOptions o;
    o.coarseFirst = true;
    const double c0 = cpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    const PrepareResult r = p.prepare(s, rs, o);
    const double wall =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const FluenceStats& st = r.fluence;
    std::printf(
        "%-22s level %d: cpu %6.0f ms, wall %6.0f ms (T %.0f, cells %.0f, solve %.0f)%s\n"
        "    %s; %d iterations\n",
        what, r.fluenceLevel, cpuMs() - c0, wall, st.msTransmittance, st.msCells, st.msSolve,
        st.warmStarted ? ", warm start" : "", st.plan.describe().c_str(),
        st.lights.empty() ? 0 : st.lights[0].iterations);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    const int size = argc > 1 ? std::atoi(argv[1]) : 256;
    RenderSettings rs;
    rs.method = Method::Fluence;
    rs.threads = argc > 2 ? std::atoi(argv[2]) : 0;
    if (argc > 3) rs.fluence.coarseCellsAcross = std::atoi(argv[3]);
    const bool coarseOnly = argc > 4 && std::atoi(argv[4]) == 1;
    Scene s = makePhantom("head", {false, size});
    PreparedScene p;
    RenderSettings phong = rs;
    phong.method = Method::Phong;
    p.prepare(s, phong);  // the volume's sampler and table, not timed
    step(p, s, rs, "after opening: coarse");
    if (!coarseOnly) step(p, s, rs, "after opening: fine");
    s.lighting.lights[0].direction = glm::normalize(glm::dvec3(0.5, -0.7, 0.4));
    step(p, s, rs, "light change: coarse");
    if (!coarseOnly) step(p, s, rs, "light change: fine");
    return 0;
}
