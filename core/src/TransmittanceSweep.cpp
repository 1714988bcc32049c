#include "core/TransmittanceSweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/LabelOptics.h"
#include "core/Parallel.h"
#include "core/ShadowRay.h"

namespace diaphane {
namespace {

bool isCancelled(const std::atomic<bool>* cancel) {
    return cancel && cancel->load(std::memory_order_relaxed);
}

}  // namespace

TransmittanceGrid sweepTransmittance(const VolumeSampler& sampler,
                                     const Classification& classification,
                                     const glm::dmat4& voxelFromWorld, const Light& light,
                                     int cellVoxels, double referenceStepMm, int threads,
                                     const std::atomic<bool>* cancel,
                                     std::vector<glm::vec3>* source, int stepsPerHalfVoxel) {
    const int cs = std::max(1, cellVoxels);
    const glm::ivec3 full = sampler.dims();
    const glm::ivec3 dims = (full + cs - 1) / cs;
    TransmittanceGrid grid(dims, cs);
    if (source) source->clear();
    auto centre = [&](glm::ivec3 c) {
        return glm::min(glm::vec3(c) * float(cs) + 0.5f * float(cs - 1), glm::vec3(full - 1));
    };
    if (light.type == LightType::Point) {
        const glm::dmat4 worldFromVoxel = glm::inverse(voxelFromWorld);
        const glm::dmat3 linear(voxelFromWorld);
        if (source) source->assign(grid.values().size(), glm::vec3(0.0f));
        parallelFor(dims.z, threads, [&](int z) {
            if (isCancelled(cancel)) return;
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    const glm::dvec3 p(centre({x, y, z}));
                    const glm::dvec3 w = glm::dvec3(worldFromVoxel * glm::dvec4(p, 1.0));
                    const double tr = shadowTransmittance(sampler, classification, voxelFromWorld,
                                                          w, light, referenceStepMm);
                    grid.at({x, y, z}) = float(tr);
                    if (!source) continue;
                    // The beam's loss over the cell's segment along the ray, as for a directional
                    // light, times the inverse-square falloff at the cell.
                    const glm::dvec3 dv = linear * light.toLight(w);
                    const double largest =
                        std::max({std::abs(dv.x), std::abs(dv.y), std::abs(dv.z)});
                    if (!(largest > 0.0)) continue;
                    const double half = 0.5 * cs / largest;
                    double t0, t1, b0, b1;
                    clipRayToVolume(p, dv, full, t0, t1);
                    clipRayToVolume(p, -dv, full, b0, b1);
                    const double lenUp = std::min({half, std::max(t1, 0.0), light.distanceFrom(w)});
                    const double lenDown = std::min(half, std::max(b1, 0.0));
                    glm::dvec3 scattered(0.0);
                    double sigmaSum = 0.0, tauUp = 0.0, tauDown = 0.0;
                    const int halfSteps = cs * std::max(1, stepsPerHalfVoxel);
                    for (int k = 0; k < halfSteps; ++k) {
                        for (int side = 0; side < 2; ++side) {
                            const double len = side ? lenDown : lenUp;
                            const glm::vec3 q(p + (side ? -1.0 : 1.0) *
                                                      ((k + 0.5) / halfSteps * len) * dv);
                            const Optics o = opticsAt(sampler, classification, q);
                            (side ? tauDown : tauUp) += double(o.sigmaT) * len / halfSteps;
                            if (o.sigmaT > 0.0f) {
                                glm::vec3 albedo = o.color;
                                if (sampler.hasColor()) albedo *= sampler.color(q);
                                scattered += double(o.sigmaT) * glm::dvec3(albedo);
                                sigmaSum += o.sigmaT;
                            }
                        }
                    }
                    const double length = lenUp + lenDown;
                    if (!(sigmaSum > 0.0) || !(length > 0.0)) continue;
                    const double entering = tr * std::exp(std::min(tauUp, 700.0));
                    const double leaving = tr * std::exp(-tauDown);
                    const double d2 =
                        std::max(glm::dot(light.position - w, light.position - w), 1e-6);
                    const double falloff = Light::kPointReferenceMm * Light::kPointReferenceMm / d2;
                    (*source)[grid.index({x, y, z})] =
                        glm::vec3(scattered / sigmaSum * (std::min(entering, 1.0) - leaving) /
                                  length * falloff);
                }
        });
        return isCancelled(cancel) ? TransmittanceGrid() : grid;
    }
    if (source) source->assign(grid.values().size(), glm::vec3(0.0f));
    // Directional: slice by slice from the light's side along the major axis.
    const glm::dvec3 dv = glm::dmat3(voxelFromWorld) * light.direction;  // voxels per mm
    int axis = 0;
    for (int a = 1; a < 3; ++a) {
        if (std::abs(dv[a]) > std::abs(dv[axis])) axis = a;
    }
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const double stepMm = double(cs) / std::abs(dv[axis]);
    const int half = cs * std::max(1, stepsPerHalfVoxel);  // samples per half segment
    const bool towardPlus = dv[axis] > 0.0;
    // The source, exactly conservative: each cell's segment [c, c + step] toward the light loses
    // T_up - T(c). The nearer half of that loss is the cell's; the farther half lies among the
    // upstream cells it was interpolated from and goes back to them with the same weights (so the
    // losses of all cells add up to what entered minus what left), and the half segment behind a
    // cell that no downstream cell covers (at the exit faces) is the cell's too.
    struct Upstream {
        int index[4];  ///< cells of the previous slice, index u + dims[u] * w
        double weight[4];
        double outside;  ///< part of the tube that came from outside the box
    };
    const std::size_t sliceCells = std::size_t(dims[u]) * dims[w];
    std::vector<Upstream> ups(source ? sliceCells : 0);
    std::vector<double> farLoss(ups.size()), backLoss(ups.size()), prevBack(ups.size()),
        coverage(ups.size());
    std::vector<glm::dvec3> farAlbedo(ups.size()), backAlbedo(ups.size()),
        prevBackAlbedo(ups.size());
    auto sliceIndex = [&](const glm::ivec3& c) {
        return std::size_t(c[u]) + std::size_t(dims[u]) * c[w];
    };
    auto cellOfSlice = [&](int slice, std::size_t k) {
        glm::ivec3 c;
        c[axis] = slice;
        c[u] = int(k % std::size_t(dims[u]));
        c[w] = int(k / std::size_t(dims[u]));
        return c;
    };
    // lo of a row: the smallest upstream row any of its cells reads (-1: none, clamped or from
    // outside, scattered serially).
    std::vector<int> rowLo(source ? std::size_t(dims[w]) : 0, -1);
    auto lowestUpstreamRow = [&](int b) {
        int lo = std::numeric_limits<int>::max(), hi = -1;
        for (int a = 0; a < dims[u]; ++a) {
            const Upstream& up = ups[std::size_t(a) + std::size_t(dims[u]) * b];
            for (int j = 0; j < 4; ++j) {
                if (up.weight[j] <= 0.0 || up.outside >= 1.0) continue;
                const int row = up.index[j] / dims[u];
                lo = std::min(lo, row);
                hi = std::max(hi, row);
            }
        }
        return hi >= 0 && hi - lo <= 1 ? lo : -1;
    };
    int previous = -1;
    for (int n = 0; n < dims[axis]; ++n) {
        if (isCancelled(cancel)) return TransmittanceGrid();
        const int s = towardPlus ? dims[axis] - 1 - n : n;
        const int upstreamSlice = towardPlus ? s + 1 : s - 1;
        parallelFor(dims[w], threads, [&](int b) {
            glm::ivec3 c;
            c[axis] = s;
            c[w] = b;
            for (int a = 0; a < dims[u]; ++a) {
                c[u] = a;
                const glm::dvec3 p(centre(c));
                double t0, t1;
                clipRayToVolume(p, dv, full, t0, t1);
                const double len = std::min(stepMm, std::max(t1, 0.0));
                // Optical depth of the segment toward the light in two halves, and the albedo
                // (sigma_t-weighted) of each half for the source.
                double tau[3] = {0.0, 0.0, 0.0};  // near, far, back
                glm::dvec3 albedo[3] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
                double weight[3] = {0.0, 0.0, 0.0};
                auto sampleInto = [&](int part, const glm::vec3& q) {
                    const Optics o = opticsAt(sampler, classification, q);
                    tau[part] += o.sigmaT;
                    if (source && o.sigmaT > 0.0f) {
                        glm::vec3 c3 = o.color;
                        if (sampler.hasColor()) c3 *= sampler.color(q);
                        albedo[part] += double(o.sigmaT) * glm::dvec3(c3);
                        weight[part] += o.sigmaT;
                    }
                };
                for (int k = 0; k < 2 * half; ++k) {
                    sampleInto(k < half ? 0 : 1,
                               glm::vec3(p + ((k + 0.5) / (2 * half) * len) * dv));
                }
                tau[0] *= len / (2 * half);
                tau[1] *= len / (2 * half);
                double upstream = 1.0;
                Upstream up{{0, 0, 0, 0}, {0.0, 0.0, 0.0, 0.0}, 1.0};
                if (t1 > stepMm && n > 0) {
                    // Bilinear in the previous slice at the point one slice toward the light; the
                    // part of the cell's tube that comes from beyond a side face of the box brings
                    // the unattenuated 1, so light enters through the side faces too (clamping to
                    // the edge cells would shadow a medium that touches them).
                    const glm::dvec3 q = p + stepMm * dv;
                    int lo[2], hi[2];
                    double f[2], outside = 0.0;
                    const int other[2] = {u, w};
                    for (int k = 0; k < 2; ++k) {
                        const int ax = other[k];
                        const double x = (q[ax] - 0.5 * (cs - 1)) / cs;
                        const double last = double(dims[ax] - 1);
                        const double faceHi = (full[ax] - 0.5 - 0.5 * (cs - 1)) / cs;
                        // The part of a cell-wide tube around x that lies beyond a face.
                        const double border = std::clamp(std::max(-x, x + 0.5 - faceHi), 0.0, 1.0);
                        outside = 1.0 - (1.0 - outside) * (1.0 - border);
                        const double xc = std::clamp(x, 0.0, last);
                        lo[k] = std::min(int(xc), dims[ax] - 1);
                        hi[k] = std::min(lo[k] + 1, dims[ax] - 1);
                        f[k] = xc - lo[k];
                    }
                    const int cu[4] = {lo[0], hi[0], lo[0], hi[0]};
                    const int cw[4] = {lo[1], lo[1], hi[1], hi[1]};
                    const double wt[4] = {(1 - f[0]) * (1 - f[1]), f[0] * (1 - f[1]),
                                          (1 - f[0]) * f[1], f[0] * f[1]};
                    double inside = 0.0;
                    for (int k = 0; k < 4; ++k) {
                        glm::ivec3 v;
                        v[axis] = upstreamSlice;
                        v[u] = cu[k];
                        v[w] = cw[k];
                        inside += wt[k] * grid.at(v);
                        up.index[k] = cu[k] + dims[u] * cw[k];
                        up.weight[k] = wt[k];
                    }
                    up.outside = outside;
                    upstream = inside + (1.0 - inside) * outside;
                }
                // exp(-tau) - 1 of each half: the losses below follow without more exponentials.
                const double m0 = tau[0] > 0.0 ? std::expm1(-tau[0]) : 0.0;
                const double m1 = tau[1] > 0.0 ? std::expm1(-tau[1]) : 0.0;
                const double tr = upstream * (1.0 + m0) * (1.0 + m1);
                grid.at(c) = float(tr);
                if (!source) continue;
                // The half segment behind the cell counts only where no downstream cell will
                // cover it: in the last slice and within a cell of the faces it leaves by.
                const glm::dvec3 behind = p - stepMm * dv;
                bool uncovered = n + 1 == dims[axis];
                for (int a2 = 0; a2 < 3 && !uncovered; ++a2) {
                    uncovered = behind[a2] < 0.5 || behind[a2] > full[a2] - 1.5 - (cs - 1);
                }
                if (uncovered) {
                    double tb0, tb1;
                    clipRayToVolume(p, -dv, full, tb0, tb1);
                    const double lenBack = std::min(0.5 * stepMm, std::max(tb1, 0.0));
                    for (int k = 0; k < half; ++k) {
                        sampleInto(2, glm::vec3(p - ((k + 0.5) / half * lenBack) * dv));
                    }
                    tau[2] *= lenBack / half;
                }
                for (int part = 0; part < 3; ++part) {
                    if (weight[part] > 0.0) albedo[part] /= weight[part];
                }
                const double nearLoss = upstream * (1.0 + m1) * -m0;
                (*source)[grid.index(c)] += glm::vec3(albedo[0] * (nearLoss / stepMm));
                const std::size_t k = sliceIndex(c);
                ups[k] = up;
                farLoss[k] = upstream * -m1;
                farAlbedo[k] = albedo[1];
                backLoss[k] = tau[2] > 0.0 ? tr * -std::expm1(-tau[2]) : 0.0;
                backAlbedo[k] = albedo[2];
            }
            if (source) rowLo[std::size_t(b)] = lowestUpstreamRow(b);
        });
        if (!source) continue;
        // The far halves back to the cells they came from. A row of cells gathers from two
        // rows of the previous slice (lo, lo + 1; the light's shift is the same for the whole
        // row), so rows whose lo differ by two or more write disjoint cells: even lo in
        // parallel, then odd lo, then the rows clamped at the edges one by one. Every target
        // receives its sums in the same order for any thread count.
        std::fill(coverage.begin(), coverage.end(), 0.0);
        auto scatterRow = [&](int b) {
            for (int a = 0; a < dims[u]; ++a) {
                const std::size_t k = std::size_t(a) + std::size_t(dims[u]) * b;
                const Upstream& up = ups[k];
                const glm::dvec3 loss = farAlbedo[k] * (farLoss[k] / stepMm);
                (*source)[grid.index(cellOfSlice(s, k))] += glm::vec3(loss * up.outside);
                if (previous < 0) continue;
                for (int j = 0; j < 4; ++j) {
                    const double share = (1.0 - up.outside) * up.weight[j];
                    if (share <= 0.0) continue;
                    const std::size_t v = std::size_t(up.index[j]);
                    (*source)[grid.index(cellOfSlice(previous, v))] += glm::vec3(loss * share);
                    coverage[v] += share;
                }
            }
        };
        for (int parity = 0; parity < 2; ++parity) {
            std::vector<int> rows;
            for (int b = 0; b < dims[w]; ++b) {
                const int lo = rowLo[std::size_t(b)];
                if (lo >= 0 && lo % 2 == parity) rows.push_back(b);
            }
            // Two rows with the same lo (clamped edge rows) would collide: keep the first here.
            std::vector<int> unique;
            for (std::size_t i = 0; i < rows.size(); ++i) {
                if (i > 0 && rowLo[std::size_t(rows[i])] == rowLo[std::size_t(rows[i - 1])]) {
                    rowLo[std::size_t(rows[i])] = -1;  // left for the serial pass
                    continue;
                }
                unique.push_back(rows[i]);
            }
            parallelFor(int(unique.size()), threads,
                        [&](int i) { scatterRow(unique[std::size_t(i)]); });
        }
        for (int b = 0; b < dims[w]; ++b) {
            if (rowLo[std::size_t(b)] < 0) scatterRow(b);
        }
        if (previous >= 0) {
            parallelFor(dims[w], threads, [&](int b) {
                const std::size_t first = std::size_t(dims[u]) * b;
                for (std::size_t v = first; v < first + std::size_t(dims[u]); ++v) {
                    const double rest = std::max(0.0, 1.0 - coverage[v]);
                    (*source)[grid.index(cellOfSlice(previous, v))] +=
                        glm::vec3(prevBackAlbedo[v] * (rest * prevBack[v] / stepMm));
                }
            });
        }
        prevBack.swap(backLoss);
        prevBackAlbedo.swap(backAlbedo);
        previous = s;
    }
    if (source && previous >= 0) {
        // The last slice: nothing downstream covers its back halves.
        parallelFor(dims[w], threads, [&](int b) {
            const std::size_t first = std::size_t(dims[u]) * b;
            for (std::size_t v = first; v < first + std::size_t(dims[u]); ++v) {
                (*source)[grid.index(cellOfSlice(previous, v))] +=
                    glm::vec3(prevBackAlbedo[v] * (prevBack[v] / stepMm));
            }
        });
    }
    return grid;
}

}  // namespace diaphane
