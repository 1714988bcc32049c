#include "ui/TransferFunctionEditorModel.h"

#include <gtest/gtest.h>

#include "core/Presets.h"
#include "ui/DemoScene.h"
#include "ui/SceneDocument.h"

namespace diaphane::ui {
namespace {

using Lane = TransferFunctionEditorModel::Lane;
using Part = TransferFunctionEditorModel::Part;
using Button = TransferFunctionEditorModel::Button;

// The demo (colour head, luminance 0..~239) with a pick radius of 2 scalar units and 0.05.
struct Editor {
    QObject owner;
    SceneDocument* doc = new SceneDocument(&owner);
    TransferFunctionEditorModel* model;
    Editor() {
        DemoScene demo = makeDemoScene(32);
        doc->replaceScene(std::move(demo.scene), demo.settings, demo.info);
        model = new TransferFunctionEditorModel(doc, &owner);
        model->setPickTolerance(2.0, 0.05);
    }
    const TransferFunction& tf() const { return doc->scene().transferFunction; }
};

TEST(TransferFunctionEditorModel, ClickingTheFlatCurveAddsAPointThatOnlyChangesItsNeighbourhood) {
    Editor e;
    ASSERT_TRUE(e.tf().opacityPoints().empty());
    const glm::dvec2 w = e.model->scalarWindow();
    e.model->press(Lane::Curve, 120.0, 0.25);
    e.model->release();
    ASSERT_EQ(e.tf().opacityPoints().size(), 3u);
    EXPECT_EQ(e.tf().opacityPoints()[0].scalar, w.x);
    EXPECT_EQ(e.tf().opacityPoints()[2].scalar, w.y);
    EXPECT_FLOAT_EQ(e.tf().opacityAt(120.0), 0.25f);
    EXPECT_FLOAT_EQ(e.tf().opacityAt(w.x), 1.0f);
    EXPECT_EQ(e.model->selection().part, Part::OpacityPoint);
    EXPECT_EQ(e.doc->undoStack()->count(), 1);
    e.doc->undoStack()->undo();
    EXPECT_TRUE(e.tf().opacityPoints().empty());
}

TEST(TransferFunctionEditorModel, ADragMovesThePointIsOneUndoStepAndCannotPassItsNeighbours) {
    Editor e;
    e.model->addOpacityPoint(100.0, 0.5);
    e.model->addOpacityPoint(150.0, 0.5);
    ASSERT_EQ(e.tf().opacityPoints().size(), 4u);  // the two ends and ours
    const int steps = e.doc->undoStack()->count();
    EXPECT_EQ(e.model->hitTest(Lane::Curve, 101.0, 0.52).part, Part::OpacityPoint);
    EXPECT_EQ(e.model->hitTest(Lane::Curve, 110.0, 0.5).part, Part::None) << "outside the radius";
    e.model->press(Lane::Curve, 101.0, 0.52);
    EXPECT_TRUE(e.model->dragging());
    for (int i = 1; i <= 10; ++i) e.model->move(100.0 + 3.0 * i, 0.5 + 0.03 * i);
    e.model->move(400.0, 2.0);  // far past the next point and the top
    e.model->release();
    const auto& p = e.tf().opacityPoints();
    ASSERT_EQ(p.size(), 4u);
    EXPECT_LT(p[1].scalar, 150.0);
    EXPECT_GT(p[1].scalar, 149.9);
    EXPECT_FLOAT_EQ(p[1].opacity, 1.0f);
    EXPECT_EQ(e.doc->undoStack()->count(), steps + 1);
    e.doc->undoStack()->undo();
    EXPECT_DOUBLE_EQ(e.tf().opacityPoints()[1].scalar, 100.0);
}

TEST(TransferFunctionEditorModel, RightClickRemovesAPointAndAColourStop) {
    Editor e;
    e.model->addOpacityPoint(100.0, 0.5);
    e.model->press(Lane::Curve, 100.5, 0.5, Button::Right);
    EXPECT_EQ(e.tf().opacityPoints().size(), 2u);
    e.model->press(Lane::ColorStops, 80.0, 0.0);
    e.model->release();
    ASSERT_EQ(e.tf().colorStops().size(), 1u);
    e.model->setColorStopColor(0, {1.0f, 0.0f, 0.0f});
    EXPECT_EQ(e.tf().colorAt(10.0), glm::vec3(1.0f, 0.0f, 0.0f));
    e.model->press(Lane::ColorStops, 81.0, 0.0, Button::Right);
    EXPECT_TRUE(e.tf().colorStops().empty());
}

TEST(TransferFunctionEditorModel, MaterialBandsDragByTheirEdgesAndTheirBody) {
    Editor e;
    const auto& mats = e.doc->scene().materials;
    ASSERT_EQ(mats[0].name, "skin");  // 170..195
    EXPECT_EQ(e.model->hitTest(Lane::Materials, 170.5).part, Part::MaterialLower);
    EXPECT_EQ(e.model->hitTest(Lane::Materials, 182.0).part, Part::MaterialBody);
    e.model->press(Lane::Materials, 170.5, 0.0);
    e.model->move(160.5, 0.0);
    e.model->release();
    EXPECT_DOUBLE_EQ(mats[0].lower, 160.5);
    EXPECT_DOUBLE_EQ(mats[0].upper, 195.0);
    e.model->press(Lane::Materials, 182.0, 0.0);
    e.model->move(187.0, 0.0);
    e.model->release();
    EXPECT_DOUBLE_EQ(mats[0].lower, 165.5);
    EXPECT_DOUBLE_EQ(mats[0].upper, 200.0);
    EXPECT_EQ(e.model->selectedMaterial(), 0);
    e.doc->undoStack()->undo();
    e.doc->undoStack()->undo();
    EXPECT_DOUBLE_EQ(mats[0].lower, 170.0);
}

TEST(TransferFunctionEditorModel, EditMaterialIsOneStepAndMergesOnlyWithItsKey) {
    Editor e;
    e.model->editMaterial(1, QStringLiteral("albedo"), 42, [](Material& m) { m.albedo = 0.5f; });
    e.model->editMaterial(1, QStringLiteral("albedo"), 42, [](Material& m) { m.albedo = 0.4f; });
    EXPECT_EQ(e.doc->undoStack()->count(), 1);
    e.model->editMaterial(1, QStringLiteral("n"), 0, [](Material& m) { m.refractiveIndex = 1.3f; });
    EXPECT_EQ(e.doc->undoStack()->count(), 2);
    EXPECT_FLOAT_EQ(e.doc->scene().materials[1].albedo, 0.4f);
}

TEST(TransferFunctionEditorModel, PresetsComeFromCoreAndAreOneUndoStep) {
    Editor e;
    const auto before = e.doc->scene().materials;
    e.model->addOpacityPoint(100.0, 0.3);
    e.model->applyPreset(presetMaterials("color", *e.doc->scene().volume),
                         QStringLiteral("Colour"));
    EXPECT_EQ(e.doc->scene().materials, presetMaterials("color", *e.doc->scene().volume));
    EXPECT_TRUE(e.tf().opacityPoints().empty()) << "a preset resets the curve";
    e.doc->undoStack()->undo();
    EXPECT_EQ(e.doc->scene().materials, before);
    EXPECT_EQ(e.tf().opacityPoints().size(), 3u);
}

TEST(TransferFunctionEditorModel, LuminanceRangesSplitTheTissueIntoEqualShares) {
    Editor e;
    e.model->materialsFromLuminanceRanges(3);
    const auto& mats = e.doc->scene().materials;
    ASSERT_EQ(mats.size(), 3u);
    const Histogram& h = e.doc->histogram();
    std::uint64_t total = 0;
    std::vector<std::uint64_t> share(3, 0);
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        const double s = h.lower + (b + 0.5) * h.binWidth();
        for (int m = 0; m < 3; ++m) {
            if (s >= mats[m].lower && s < mats[m].upper) share[m] += h.counts[b];
        }
        if (s >= mats[0].lower) total += h.counts[b];
    }
    for (int m = 0; m < 3; ++m) {
        EXPECT_NEAR(double(share[m]) / double(total), 1.0 / 3.0, 0.15) << "material " << m;
        EXPECT_EQ(mats[m].color, glm::vec3(1.0f)) << "white tint: the data's colours show";
        if (m > 0) {
            EXPECT_DOUBLE_EQ(mats[m].lower, mats[m - 1].upper);
        }
    }
    EXPECT_GE(mats[0].lower, 14.0) << "the black background is no material";
}

}  // namespace
}  // namespace diaphane::ui
