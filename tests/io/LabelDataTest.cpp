// Real label maps render by label (core/LabelOptics.h): the TotalSegmentator example's 32-class
// map on its CT grid, as `diaphane-cli render CT --labels SEG --label-table TSV` loads it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "IoTestUtil.h"
#include "core/LabelOptics.h"
#include "io/LabelTable.h"
#include "io/LabelVolume.h"
#include "io/SceneBuilder.h"
#include "support/Preparing.h"

namespace diaphane {
namespace {

using test::load;

Scene totalSegmentatorScene(const std::string& dir) {
    const io::LoadedVolume ct = load(dir + "/example_ct_dicom_uncompressed_gdcm");
    io::LoadRequest labels;
    labels.path = dir + "/example_seg_dicom.nii.gz";
    const auto map = io::loadLabelVolume(labels, ct);
    // Marked as labels where it is loaded, so a project reopened renders it the same way.
    EXPECT_TRUE(map->labelMap);
    return io::buildLabelScene(map, io::LabelTable::read(dir + "/labels_total_ct.tsv")).scene;
}

TEST(LabelData, ALabelSceneClassifiesByLabel) {
    // Labels from anywhere (a store, a slice stack's masks) are marked when they become a
    // scene, sharing the voxels.
    auto v = std::make_shared<Volume>(glm::ivec3(4), ScalarType::UInt8);
    v->setScalar(1, 1, 1, 3.0f);
    const Scene scene = io::buildLabelScene(v, io::LabelTable()).scene;
    EXPECT_TRUE(scene.volume->labelMap);
    EXPECT_TRUE(scene.volume->sharesVoxelsWith(*v));
    EXPECT_FALSE(v->labelMap) << "the caller's volume is left as it was";
}

TEST(LabelData, TotalSegmentatorBoundariesNameOnlyTheirOwnLabels) {
    REQUIRE_DATA(dir, "totalseg_example");
    const Scene scene = totalSegmentatorScene(dir);
    ASSERT_TRUE(scene.volume->labelMap) << "buildLabelScene marks the volume as labels";
    const test::PreparedHolder h(scene);
    const VolumeSampler& s = h.sampler();
    const Classification& c = h.classification();
    // Every pair of neighbours along x holding two different labels: halfway between them the
    // material must be one of the two (or none), never a third label whose number lies between.
    const Volume& v = *scene.volume;
    const glm::ivec3 d = v.dims();
    int pairs = 0, wrongBefore = 0, wrongNow = 0;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i + 1 < d.x; ++i) {
                const float a = v.scalar(i, j, k), b = v.scalar(i + 1, j, k);
                if (a == b) continue;
                ++pairs;
                const std::set<int> allowed = {-1, c.lookup(a).material, c.lookup(b).material};
                const glm::vec3 mid(i + 0.5f, float(j), float(k));
                if (!allowed.count(opticsAt(s, c, mid).material)) ++wrongNow;
                if (!allowed.count(c.lookup(s.scalar(mid)).material)) ++wrongBefore;
            }
    ASSERT_GT(pairs, 1000);
    EXPECT_GT(wrongBefore, 100) << "interpolating label numbers named third labels here";
    EXPECT_EQ(wrongNow, 0) << "a boundary shows a label that is on neither side";
}

TEST(LabelData, TotalSegmentatorOrgansAreShaded) {
    REQUIRE_DATA(dir, "totalseg_example");
    const Scene scene = totalSegmentatorScene(dir);
    const test::PreparingCaster caster(scene);
    RenderSettings rs;
    rs.method = Method::Unlit;
    const int w = 96, hgt = 96;
    const Image unlit = caster.render(scene.camera, w, hgt, rs);
    rs.method = Method::Phong;
    const Image phong = caster.render(scene.camera, w, hgt, rs);
    // Phong over unlit is the shading factor: it must vary over the organs' surfaces (bright
    // where they face the light, dark where they turn away), not sit near 1 everywhere.
    double sum = 0.0, sum2 = 0.0, flat = 0.0;
    int n = 0;
    for (int y = 0; y < hgt; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec4 u = unlit.at(x, y), p = phong.at(x, y);
            const double lu = u.r + u.g + u.b;
            if (u.a < 0.9f || lu < 1e-3) continue;
            const double f = (p.r + p.g + p.b) / lu;
            flat += std::abs(f - 1.0) < 0.05;
            sum += f;
            sum2 += f * f;
            ++n;
        }
    ASSERT_GT(n, 500) << "the organs cover too little of the image";
    const double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
    // Measured: 0.44 of the pixels unshaded (mostly the organs' faces where the 20 slices cut
    // them, whose indicator does not change); interpolating label numbers left 0.70.
    EXPECT_LT(flat / n, 0.55) << "most of the organs render flat";
    EXPECT_GT(sd, 0.2) << "the organs render flat (shading factor " << mean << " +- " << sd << ")";
}

}  // namespace
}  // namespace diaphane
