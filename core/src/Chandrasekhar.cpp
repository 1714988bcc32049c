#include "core/Chandrasekhar.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace diaphane {
namespace {

constexpr int kNodes = 32;

// Gauss-Legendre nodes and weights on [0, 1], by Newton iteration on P_n.
struct Quadrature {
    std::array<double, kNodes> x{}, w{};
    Quadrature() {
        for (int i = 0; i < kNodes; ++i) {
            double z = std::cos(3.14159265358979323846 * (i + 0.75) / (kNodes + 0.5));
            double dp = 0.0;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1.0, p1 = z;
                for (int k = 2; k <= kNodes; ++k) {
                    const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
                    p0 = p1;
                    p1 = p2;
                }
                dp = kNodes * (z * p1 - p0) / (z * z - 1.0);
                const double dz = p1 / dp;
                z -= dz;
                if (std::abs(dz) < 1e-15) break;
            }
            x[i] = 0.5 * (1.0 - z);
            w[i] = 1.0 / ((1.0 - z * z) * dp * dp);  // 2 / ((1 - z^2) P'^2), halved for [0, 1]
        }
    }
};

const Quadrature& quadrature() {
    static const Quadrature q;
    return q;
}

}  // namespace

double chandrasekharH(double mu, double albedo) {
    const Quadrature& q = quadrature();
    const double c = std::clamp(albedo, 0.0, 1.0);
    std::array<double, kNodes> h;
    h.fill(1.0);
    // 1 / H(mu) = sqrt(1 - c) + (c / 2) Integral mu' H(mu') / (mu + mu') dmu' converges quickly.
    auto evaluate = [&](double m) {
        double integral = 0.0;
        for (int j = 0; j < kNodes; ++j) integral += q.w[j] * q.x[j] * h[j] / (m + q.x[j]);
        return 1.0 / (std::sqrt(1.0 - c) + 0.5 * c * integral);
    };
    for (int it = 0; it < 500; ++it) {
        double change = 0.0;
        std::array<double, kNodes> next;
        for (int i = 0; i < kNodes; ++i) {
            next[i] = evaluate(q.x[i]);
            change = std::max(change, std::abs(next[i] - h[i]));
        }
        h = next;
        if (change < 1e-12) break;
    }
    return evaluate(mu);
}

double meanH(double albedo) {
    const double c = std::clamp(albedo, 0.0, 1.0);
    if (c < 1e-6) return 1.0 + c / 4.0;  // the limit, without 0/0
    return 2.0 * (1.0 - std::sqrt(1.0 - c)) / c;
}

float multipleScatteringGain(float albedo) {
    const double h = meanH(albedo);
    return float(h * h);
}

}  // namespace diaphane
