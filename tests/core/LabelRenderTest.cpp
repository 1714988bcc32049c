// Label maps are classified per label (core/LabelOptics.h), not by interpolating label numbers:
// a phantom of a sphere of label 3 inside a translucent block of label 1 (so 1 touches 3) in a
// background of label 0, with a material for label 2 that the volume never holds. No pixel may
// show label 2's colour, the silhouette must be smooth, and Phong must shade the sphere from the
// gradient of its indicator (lit side bright, far side dark), as scalar data shades.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/Image.h"
#include "core/LabelOptics.h"
#include "core/Methods.h"
#include "support/LabelScenes.h"
#include "support/Preparing.h"

namespace diaphane {
namespace {

constexpr int kN = 48;  // voxels per axis
const double kCentre = test::labelSphereCentre(kN);

Scene labelPhantom(double radius, float blockOpacity) {
    return test::labelPhantom(kN, radius, blockOpacity);
}

/// Writes the image into the working folder when the test has failed, to look at.
void keepIfFailed(const std::string& name, const Image& img) {
    if (::testing::Test::HasFailure()) writePng("label-" + name + ".png", img);
}

/// Largest share of green in any pixel that shows something.
double maxGreenShare(const Image& img) {
    double worst = 0.0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const glm::vec4 p = img.at(x, y);
            const double sum = p.r + p.g + p.b;
            if (p.a > 0.02f && sum > 1e-4) worst = std::max(worst, double(p.g) / sum);
        }
    return worst;
}

double blueShare(const Image& img) {
    double blue = 0.0, all = 0.0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const glm::vec4 p = img.at(x, y);
            blue += p.b;
            all += p.r + p.g + p.b;
        }
    return all > 0.0 ? blue / all : 0.0;
}

TEST(LabelOptics, OnlyTheLabelsAroundASampleContribute) {
    // Along a line from a voxel of label 1 to its neighbour of label 3 the interpolated number
    // passes 2; the per-label classification never names label 2 and blends 1 into 3.
    const Scene s = labelPhantom(10.0, 0.6f);
    const test::PreparedHolder h(s);
    const glm::vec3 inside(kCentre + 9.5f, kCentre, kCentre);  // between r = 9.5 and r = 10.5
    const VolumeSampler& sampler = h.sampler();
    ASSERT_TRUE(sampler.isLabelMap());
    const Classification& c = h.classification();
    int last = -1, switches = 0;
    for (int n = 0; n <= 20; ++n) {
        const glm::vec3 v = inside + glm::vec3(-1.0f + 0.1f * n, 0.0f, 0.0f);
        const Optics o = opticsAt(sampler, c, v);
        ASSERT_NE(o.material, 1) << "label 2's material at " << v.x;
        ASSERT_GE(o.material, 0);
        EXPECT_NEAR(o.color.g, 0.0f, 1e-6f);
        // Both have opacity 0.6: the blend's extinction is theirs.
        EXPECT_NEAR(o.sigmaT, c.lookup(1.0f).sigmaT, 1e-4f * c.lookup(1.0f).sigmaT);
        if (last >= 0 && o.material != last) ++switches;
        last = o.material;
    }
    EXPECT_EQ(switches, 1) << "the material goes from label 3 to label 1 once";
    // The old way named label 2 there.
    EXPECT_EQ(c.lookup(sampler.scalar(inside + glm::vec3(0.5f, 0.0f, 0.0f))).material, 1);
}

TEST(LabelRender, AnAbsentLabelNeverShows) {
    // The block is translucent so the sphere and the shell where 1 touches 3 show through.
    const Scene s = labelPhantom(14.0, 0.08f);
    const test::PreparingCaster caster(s);
    for (Method m : {Method::Unlit, Method::Phong, Method::Shadow}) {
        RenderSettings rs;
        rs.method = m;
        const Image img = caster.render(s.camera, 64, 64, rs);
        EXPECT_LT(maxGreenShare(img), 0.01) << methodName(m) << ": label 2's colour shows";
        EXPECT_GT(blueShare(img), 0.05) << methodName(m) << ": the sphere shows through";
        keepIfFailed("absent-" + std::string(methodName(m)), img);
    }
}

// The silhouette of the lone sphere: along rays from its centre in the image, where alpha
// (bilinear between pixel centres) first falls below 0.5, in pixels.
std::vector<double> contourRadii(const Image& img, glm::dvec2 centre, int angles) {
    auto alpha = [&](glm::dvec2 p) {
        const glm::dvec2 q = p - 0.5;
        const int x = std::clamp(int(std::floor(q.x)), 0, img.width() - 2);
        const int y = std::clamp(int(std::floor(q.y)), 0, img.height() - 2);
        const double fx = std::clamp(q.x - x, 0.0, 1.0), fy = std::clamp(q.y - y, 0.0, 1.0);
        const double top = (1 - fx) * img.at(x, y).a + fx * img.at(x + 1, y).a;
        const double bottom = (1 - fx) * img.at(x, y + 1).a + fx * img.at(x + 1, y + 1).a;
        return (1 - fy) * top + fy * bottom;
    };
    std::vector<double> radii;
    const double step = 0.05, maxR = 0.5 * std::min(img.width(), img.height()) - 1;
    for (int a = 0; a < angles; ++a) {
        const double phi = 2.0 * M_PI * a / angles;
        const glm::dvec2 dir(std::cos(phi), std::sin(phi));
        double prev = alpha(centre);
        for (double r = step; r < maxR; r += step) {
            const double now = alpha(centre + r * dir);
            if (now < 0.5 && prev >= 0.5) {
                radii.push_back(r - step * (0.5 - now) / (prev - now));
                break;
            }
            prev = now;
        }
    }
    return radii;
}

TEST(LabelRender, TheSilhouetteIsSmoothAndWhereTheSphereIs) {
    const double radius = 16.0;
    const Scene s = labelPhantom(radius, 0.0f);
    const test::PreparingCaster caster(s);
    RenderSettings rs;
    rs.method = Method::Unlit;
    const int size = 128;
    const Image img = caster.render(s.camera, size, size, rs);
    const glm::dvec3 centre = s.volume->worldFromVoxel(glm::dvec3(kCentre));
    glm::dvec2 c, rim;
    ASSERT_TRUE(s.camera.pixelOf(centre, size, size, c));
    // The analytic edge: the voxels of label 3 reach r + 0.5 along an axis, the indicator's half
    // level sits between; seen from the camera, a point on the sphere at right angles.
    const glm::dvec3 side = centre + (radius + 0.5) * s.camera.right();
    ASSERT_TRUE(s.camera.pixelOf(side, size, size, rim));
    const double analytic = glm::length(rim - c);
    const double pixelsPerVoxel = analytic / (radius + 0.5);
    const std::vector<double> radii = contourRadii(img, c, 720);
    ASSERT_EQ(radii.size(), 720u) << "the silhouette is not a closed curve around the centre";
    double mean = 0.0, sq = 0.0, bumps = 0.0;
    for (double r : radii) mean += r / radii.size();
    for (std::size_t i = 0; i < radii.size(); ++i) {
        sq += (radii[i] - mean) * (radii[i] - mean) / radii.size();
        bumps = std::max(bumps, std::abs(radii[i] - radii[(i + 1) % radii.size()]));
    }
    const double spread = std::sqrt(sq) / pixelsPerVoxel;
    EXPECT_NEAR(mean, analytic, 0.75 * pixelsPerVoxel)
        << "the silhouette is not where the sphere is";
    // Measured: 0.069 and 0.085 voxels (the trilinear indicator of a voxelized sphere); label
    // numbers interpolated with hard intervals gave 0.106 and 0.125.
    EXPECT_LT(spread, 0.09) << "a rough silhouette (RMS, voxels)";
    EXPECT_LT(bumps / pixelsPerVoxel, 0.11) << "a speckled silhouette (largest step, voxels)";
    keepIfFailed("silhouette", img);
}

TEST(LabelRender, PhongShadesTheSphereFromItsIndicatorGradient) {
    Scene s = labelPhantom(16.0, 0.0f);
    // Light from the viewer's right, a little toward the viewer.
    Light light;
    light.direction = glm::normalize(s.camera.right() + 0.3 * s.camera.backward());
    s.lighting.lights = {light};
    const test::PreparingCaster caster(s);
    RenderSettings rs;
    rs.method = Method::Phong;
    rs.jitter = false;
    const int size = 96;
    const Image img = caster.render(s.camera, size, size, rs);
    glm::dvec2 c;
    ASSERT_TRUE(s.camera.pixelOf(s.volume->worldFromVoxel(glm::dvec3(kCentre)), size, size, c));
    auto lum = [&](int x, int y) {
        const glm::vec4 p = img.at(x, y);
        return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
    };
    double left = 0.0, right = 0.0;
    int nl = 0, nr = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (img.at(x, y).a < 0.95f) continue;
            (x + 0.5 < c.x ? left : right) += lum(x, y);
            (x + 0.5 < c.x ? nl : nr) += 1;
        }
    ASSERT_GT(nl, 100);
    ASSERT_GT(nr, 100);
    left /= nl;
    right /= nr;
    EXPECT_GT(right, 2.0 * left) << "the lit side is not brighter: flat shading";
    // Smooth shading: along the row through the centre brightness rises from left to right in
    // small steps (no speckle; the voxel terraces of the sphere leave gentle rings).
    const int row = int(c.y);
    int first = -1, last = -1;
    for (int x = 0; x < size; ++x) {
        if (img.at(x, row).a >= 0.95f) {
            if (first < 0) first = x;
            last = x;
        }
    }
    ASSERT_GT(last - first, 20);
    double maxJump = 0.0, rise = lum(last - 2, row) - lum(first + 2, row);
    for (int x = first + 2; x < last - 2; ++x) {
        maxJump = std::max(maxJump, std::abs(lum(x + 1, row) - lum(x, row)));
    }
    EXPECT_GT(rise, 0.0);
    EXPECT_LT(maxJump, 0.5 * rise) << "the shading jumps along the row";
    double third[3] = {0.0, 0.0, 0.0};
    for (int x = first; x <= last; ++x)
        third[std::min(2, 3 * (x - first) / (last - first + 1))] += lum(x, row);
    EXPECT_LT(third[0], third[1]);
    EXPECT_LT(third[1], third[2]);
    keepIfFailed("phong", img);
}

TEST(LabelRender, ThePathTracerPicksTheSameLabels) {
    // The reference renderer classifies alike: no green, and its single scattering agrees with
    // the shadow ray caster's on average.
    Scene s = labelPhantom(14.0, 0.08f);
    s.lighting.ambient = glm::vec3(0.0f);
    const int size = 24;
    test::PreparingTracer tracer(s);
    PathTraceSettings ps;
    ps.seed = 3;
    ps.maxDepth = 1;
    ps.samplesPerPixel = 64;
    const Image traced = tracer.render(s.camera, size, size, ps);
    EXPECT_LT(maxGreenShare(traced), 0.01) << "label 2's colour shows in the path tracer";
    const test::PreparingCaster caster(s);
    RenderSettings rs;
    rs.method = Method::Shadow;
    rs.stepFactor = 0.1;
    rs.shadowStepFactor = 0.1;
    rs.earlyRayTermination = false;
    const Image cast = caster.render(s.camera, size, size, rs);
    glm::dvec4 a(0.0), b(0.0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            a += glm::dvec4(traced.at(x, y));
            b += glm::dvec4(cast.at(x, y));
        }
    for (int ch = 0; ch < 4; ++ch) {
        if (ch == 1) continue;  // green: zero in both
        EXPECT_NEAR(a[ch] / b[ch], 1.0, 0.05) << "channel " << ch;
    }
}

}  // namespace
}  // namespace diaphane
