// The slice views in the application under Xvfb, driven through their widgets: the layout
// switch (shortcut and tool bar), the voxel at the crosshairs of every view of a synthetic
// volume (value, grey through the window, readout with position, HU and material), clicks that
// move the crosshairs of the other views, wheel and keys that scroll, a right drag that sets the
// window, the overlay following a material edit, a ruler drawn with the mouse and undone, the
// slice state surviving a project save and reopen, and the longest UI-thread stall while an
// opacity point is dragged with the slices shown.

#include <gtest/gtest.h>

#include <QComboBox>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>
#include <cmath>
#include <cstdio>

#include "UiTestSupport.h"
#include "core/SliceColoring.h"
#include "io/VolumeFormat.h"
#include "ui/EventLoopLatencyProbe.h"
#include "ui/MainWindow.h"
#include "ui/MeasurementsPanel.h"
#include "ui/OpenController.h"
#include "ui/SceneDocument.h"
#include "ui/SliceControls.h"
#include "ui/SliceView.h"
#include "ui/SliceWindow.h"
#include "ui/TransferFunctionEditorModel.h"
#include "ui/TransferFunctionPanel.h"
#include "ui/TransferFunctionWidget.h"
#include "ui/ViewLayoutWidget.h"
#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

// Voxel (i, j, k) holds 100 k + 10 j + i - 500 (HU-like): every voxel tells where it is.
constexpr glm::ivec3 kDims{10, 9, 8};
constexpr glm::dvec3 kSpacing{1.0, 1.5, 2.0};
constexpr glm::dvec3 kOrigin{-20.0, 10.0, 5.0};
float expectedValue(glm::ivec3 v) { return float(100 * v.z + 10 * v.y + v.x - 500); }
glm::dvec3 worldOf(glm::ivec3 v) { return kOrigin + kSpacing * glm::dvec3(v); }

// A material "upper" over the values from 0 up (the upper half of the slices), red.
Material upperMaterial(double lower) {
    return makeMaterial("upper", lower, 1000.0, 0.0, 0.6f, {1.0f, 0.0f, 0.0f}, 0.9f, 1.4f);
}

void showSyntheticCt(MainWindow& window) {
    auto volume = std::make_shared<Volume>(kDims, ScalarType::Int16);
    volume->setSpacing(kSpacing);
    volume->setOrigin(kOrigin);
    for (int k = 0; k < kDims.z; ++k)
        for (int j = 0; j < kDims.y; ++j)
            for (int i = 0; i < kDims.x; ++i) volume->setScalar(i, j, k, expectedValue({i, j, k}));
    Scene scene;
    scene.volume = volume;
    scene.materials = {upperMaterial(0.0)};
    scene.camera.target = patientBox(*volume).centre();
    scene.camera.distance = 80.0;
    VolumeInfo info;
    info.title = QStringLiteral("synthetic CT");
    info.modality = QStringLiteral("CT");
    info.units = QStringLiteral("HU");
    RenderSettings settings;
    settings.method = Method::Unlit;
    window.document()->replaceScene(scene, settings, info);
}

void setLayout(MainWindow& window, ViewLayout layout) {
    QComboBox* box = window.sliceControls()->layoutBox();
    const int index = layout == ViewLayout::ThreeD ? 0 : layout == ViewLayout::FourUp ? 1 : 2;
    box->setCurrentIndex(index);
    emit box->activated(index);  // as a choice in the list does
}

SliceView* view(MainWindow& window, SliceOrientation o) { return window.viewLayout()->slice(o); }

// The main window showing the synthetic CT in the four-up layout; null when it could not open.
std::unique_ptr<MainWindow> syntheticCtFourUp() {
    auto window = test::showMainWindow(32, {}, true);
    if (!window) return window;
    showSyntheticCt(*window);
    setLayout(*window, ViewLayout::FourUp);
    return window;
}

// A left drag on a view from a to b in five moves, as a hand draws.
void dragOn(QWidget* w, QPoint a, QPoint b) {
    QTest::mousePress(w, Qt::LeftButton, {}, a);
    for (int i = 1; i <= 5; ++i) {
        const QPoint p = a + (b - a) * i / 5;
        QMouseEvent move(QEvent::MouseMove, QPointF(p), w->mapToGlobal(QPointF(p)), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(w, &move);
    }
    QTest::mouseRelease(w, Qt::LeftButton, {}, b);
}

QPointF pixelOf(SliceView* v, glm::dvec3 world) {
    const glm::dvec2 p = v->frame().pixelOf(world);
    return {p.x, p.y};
}

// Picks the slice tool at `index` as the tool box does and drags it on the axial view from the
// centre of voxel (1, 1) to that of voxel (7, 5).
SliceView* dragToolOnAxial(MainWindow& window, int index) {
    QComboBox* tool = window.sliceControls()->toolBox();
    tool->setCurrentIndex(index);
    emit tool->activated(index);
    SliceView* axial = view(window, SliceOrientation::Axial);
    const double z = axial->frame().position();
    const QPoint a = pixelOf(axial, {worldOf({1, 1, 0}).x, worldOf({1, 1, 0}).y, z}).toPoint();
    const QPoint b = pixelOf(axial, {worldOf({7, 5, 0}).x, worldOf({7, 5, 0}).y, z}).toPoint();
    dragOn(axial, a, b);
    return axial;
}

TEST(SliceViewsGui, LayoutsSwitchByShortcutAndToolBar) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = test::showMainWindow(32, {}, true);
    ASSERT_TRUE(window);
    for (SliceOrientation o : kSliceOrientations) EXPECT_FALSE(view(*window, o)->isVisible());
    QTest::keyClick(window.get(), Qt::Key_2, Qt::ControlModifier | Qt::AltModifier);
    EXPECT_EQ(window->document()->sliceViews().layout, ViewLayout::FourUp);
    QTest::qWait(50);
    for (SliceOrientation o : kSliceOrientations) {
        EXPECT_TRUE(view(*window, o)->isVisible());
        EXPECT_GT(view(*window, o)->width(), 100);
    }
    EXPECT_TRUE(window->viewport()->isVisible());
    // One slice large: the large one is wider than the 3D view beside it.
    setLayout(*window, ViewLayout::OneSliceLarge);
    QTest::qWait(50);
    EXPECT_EQ(window->document()->sliceViews().layout, ViewLayout::OneSliceLarge);
    EXPECT_GT(view(*window, SliceOrientation::Axial)->width(), 2 * window->viewport()->width());
    QTest::keyClick(window.get(), Qt::Key_1, Qt::ControlModifier | Qt::AltModifier);
    QTest::qWait(50);
    for (SliceOrientation o : kSliceOrientations) EXPECT_FALSE(view(*window, o)->isVisible());
}

TEST(SliceViewsGui, EveryViewShowsTheVoxelAtTheCrosshairs) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = syntheticCtFourUp();
    ASSERT_TRUE(window);
    window->sliceControls()->overlaySlider()->setValue(0);  // grey only
    SliceViewSettings s = window->document()->sliceViews();
    const glm::ivec3 voxel(6, 3, 5);
    s.cursor = worldOf(voxel);
    s.hasCursor = true;
    window->document()->setSliceViews(s);
    QTest::qWait(50);
    const WindowLevel w = sliceWindow(*window->document());
    EXPECT_EQ(w, (WindowLevel{50.0, 350.0})) << "CT opens in the mediastinum window";
    const float value = expectedValue(voxel);
    for (SliceOrientation o : kSliceOrientations) {
        SliceView* v = view(*window, o);
        v->repaint();
        const QPointF p = pixelOf(v, worldOf(voxel));
        ASSERT_TRUE(v->rect().contains(p.toPoint())) << int(o);
        // The pixel whose centre is nearest the voxel's centre.
        const QPoint px(int(std::floor(p.x())), int(std::floor(p.y())));
        const QColor c = v->sliceImage().pixelColor(px);
        const int grey = windowGrey(value, w);
        EXPECT_NEAR(c.red(), grey, 1) << int(o);
        EXPECT_EQ(c.red(), c.green());
        const QString readout = v->readoutAt(QPointF(px) + QPointF(0.5, 0.5));
        EXPECT_TRUE(readout.contains(QStringLiteral("%1 HU").arg(value))) << readout.toStdString();
        EXPECT_TRUE(readout.contains(QStringLiteral("upper"))) << readout.toStdString();
        // x = 6 - 20 = -14 mm: the patient's right.
        EXPECT_TRUE(readout.startsWith(QStringLiteral("R 14.0 P 14.5 S 15.0 mm")))
            << readout.toStdString();
        // The real mouse over it: the status bar reads the same.
        QTest::mouseMove(v, px);
        const QString hovered = v->readoutAt(QPointF(px));  // the mouse is at the pixel's corner
        EXPECT_TRUE(test::waitFor([&] { return v->readout() == hovered; }, 2000));
        EXPECT_TRUE(hovered.contains(QStringLiteral("%1 HU").arg(value)));
        EXPECT_EQ(window->statusBar()->currentMessage(), hovered);
    }
}

TEST(SliceViewsGui, ClicksWheelKeysAndRightDragNavigate) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = syntheticCtFourUp();
    ASSERT_TRUE(window);
    QTest::qWait(50);
    SceneDocument* doc = window->document();
    SliceView* axial = view(*window, SliceOrientation::Axial);
    SliceView* coronal = view(*window, SliceOrientation::Coronal);
    SliceView* sagittal = view(*window, SliceOrientation::Sagittal);

    // A click on voxel (2, 7) of the axial slice moves the coronal and sagittal slices there.
    const double z =
        doc->sliceViews().hasCursor ? doc->sliceViews().cursor.z : axial->frame().position();
    QTest::mouseClick(axial, Qt::LeftButton, {},
                      pixelOf(axial, {worldOf({2, 7, 0}).x, worldOf({2, 7, 0}).y, z}).toPoint());
    EXPECT_NEAR(sagittal->frame().position(), worldOf({2, 7, 0}).x, 1e-9);
    EXPECT_NEAR(coronal->frame().position(), worldOf({2, 7, 0}).y, 1e-9);
    EXPECT_NEAR(axial->frame().position(), z, 1e-9) << "the clicked view stays on its slice";

    // The wheel and the keys scroll the axial view by whole slices (2 mm).
    QWheelEvent wheel(QPointF(50, 50), axial->mapToGlobal(QPointF(50, 50)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(axial, &wheel);
    EXPECT_NEAR(axial->frame().position(), z + 2.0, 1e-9);
    axial->setFocus();
    QTest::keyClick(axial, Qt::Key_Down);
    QTest::keyClick(axial, Qt::Key_Down);
    EXPECT_NEAR(axial->frame().position(), z - 2.0, 1e-9);
    QTest::keyClick(axial, Qt::Key_PageDown);
    EXPECT_NEAR(axial->frame().position(), worldOf({0, 0, 0}).z, 1e-9) << "clamped to the volume";

    // A right drag to the right widens the window.
    const WindowLevel before = sliceWindow(*doc);
    const QPoint c(axial->width() / 2, axial->height() / 2);
    QTest::mousePress(axial, Qt::RightButton, {}, c);
    QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(60, 0)),
                     axial->mapToGlobal(QPointF(c + QPoint(60, 0))), Qt::NoButton, Qt::RightButton,
                     Qt::NoModifier);
    QApplication::sendEvent(axial, &move);
    QTest::mouseRelease(axial, Qt::RightButton, {}, c + QPoint(60, 0));
    EXPECT_GT(sliceWindow(*doc).width, before.width);
    EXPECT_TRUE(doc->sliceViews().hasWindow);
    // A preset from the tool bar puts a radiologist's window back.
    QComboBox* presets = window->sliceControls()->windowBox();
    presets->setCurrentIndex(1);
    emit presets->activated(1);
    EXPECT_EQ(sliceWindow(*doc), (WindowLevel{-600.0, 1500.0})) << "lung";
}

TEST(SliceViewsGui, TheOverlayFollowsAMaterialEdit) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = syntheticCtFourUp();
    ASSERT_TRUE(window);
    window->sliceControls()->overlaySlider()->setValue(100);  // the material's colour alone
    QTest::qWait(50);
    SliceView* coronal = view(*window, SliceOrientation::Coronal);
    // Voxel (4, y, 6) holds 104 + 10 y > 0: in "upper"; (4, y, 2) holds -296 + 10 y: not.
    auto colorAt = [&](glm::ivec3 v) {
        coronal->repaint();
        SliceViewSettings s = window->document()->sliceViews();
        return coronal->sliceImage().pixelColor(pixelOf(coronal, worldOf(v)).toPoint());
    };
    SliceViewSettings s = window->document()->sliceViews();
    s.cursor = worldOf({4, 4, 4});
    s.hasCursor = true;
    window->document()->setSliceViews(s);
    QColor in = colorAt({4, 4, 6}), out = colorAt({4, 4, 2});
    EXPECT_GT(in.red(), 200);
    EXPECT_LT(in.green(), 30) << "tinted red";
    EXPECT_EQ(out.red(), out.green()) << "grey";
    // The material's interval moved above every value: the tint goes.
    window->document()->setMaterial(0, upperMaterial(5000.0), QStringLiteral("Move"));
    in = colorAt({4, 4, 6});
    EXPECT_EQ(in.red(), in.green()) << "no material takes the value any more";
    window->document()->undoStack()->undo();
    EXPECT_LT(colorAt({4, 4, 6}).green(), 30) << "undo brings the tint back";
}

TEST(SliceViewsGui, ARulerDrawnWithTheMouseIsListedAndUndone) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = syntheticCtFourUp();
    ASSERT_TRUE(window);
    QTest::qWait(50);
    SliceView* axial = dragToolOnAxial(*window, 1);  // ruler
    const Measurements& m = window->document()->measurements();
    ASSERT_EQ(m.rulers.size(), 1u);
    // 6 mm by 6 mm, within a pixel's size at each end.
    const double pixelMm = axial->frame().mmPerPixel();
    EXPECT_NEAR(m.rulers[0].lengthMm(), std::hypot(6.0, 6.0), 2.0 * pixelMm);
    EXPECT_EQ(m.rulers[0].view, SliceOrientation::Axial);
    EXPECT_EQ(window->document()->undoStack()->undoText(), QStringLiteral("Draw ruler"));
    window->document()->undoStack()->undo();
    EXPECT_TRUE(window->document()->measurements().empty());
}

TEST(SliceViewsGui, AnRoiDrawnWithTheMouseIsListedWithItsStatisticsAndDeleted) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = syntheticCtFourUp();
    ASSERT_TRUE(window);
    QTest::qWait(50);
    SliceView* axial = dragToolOnAxial(*window, 2);  // rectangle ROI
    const Measurements& m = window->document()->measurements();
    ASSERT_EQ(m.rois.size(), 1u);
    EXPECT_EQ(m.rois[0].shape, RoiShape::Rectangle);
    // Voxels (2..6, 2..4) lie inside for sure, whatever the pixel rounding at the corners.
    const RoiStatistics st = roiStatistics(*window->document()->scene().volume, m.rois[0]);
    EXPECT_GE(st.count, 15u);
    EXPECT_LE(st.count, 7u * 5u);
    QListWidget* list = window->measurementsPanel()->list();
    ASSERT_EQ(list->count(), 1);
    EXPECT_TRUE(list->item(0)->text().contains(QStringLiteral("mean %1").arg(st.mean, 0, 'f', 1)))
        << list->item(0)->text().toStdString();
    EXPECT_TRUE(list->item(0)->text().contains(QStringLiteral("HU")));
    list->setCurrentRow(0);
    QTest::mouseClick(window->measurementsPanel()->deleteButton(), Qt::LeftButton);
    EXPECT_TRUE(window->document()->measurements().empty());
    EXPECT_EQ(list->count(), 0);
    window->document()->undoStack()->undo();
    EXPECT_EQ(list->count(), 1);
}

TEST(SliceViewsGui, TheSliceStateSurvivesSaveAndReopen) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = test::showMainWindow(32, {}, true);
    ASSERT_TRUE(window);
    setLayout(*window, ViewLayout::OneSliceLarge);
    window->sliceControls()->overlaySlider()->setValue(70);
    QComboBox* convention = window->sliceControls()->conventionBox();
    convention->setCurrentIndex(1);
    emit convention->activated(1);
    SliceView* axial = view(*window, SliceOrientation::Axial);
    QTest::qWait(50);
    QTest::mouseClick(axial, Qt::LeftButton, {}, QPoint(axial->width() / 3, axial->height() / 3));
    axial->setFocus();
    QTest::keyClick(axial, Qt::Key_Plus);
    QTest::keyClick(axial, Qt::Key_Up);
    Measurements m;
    m.rois.push_back({SliceOrientation::Axial, RoiShape::Ellipse, {0, 0, 0}, {10, 10, 0}});
    window->document()->setMeasurements(m, QStringLiteral("Draw ROI"));
    const SliceViewSettings saved = window->document()->sliceViews();
    EXPECT_TRUE(saved.hasCursor);
    EXPECT_EQ(saved.convention, DisplayConvention::Neurological);
    EXPECT_GT(saved.view(SliceOrientation::Axial).zoom, 1.0);

    QTemporaryDir dir;
    ASSERT_TRUE(test::saveAndReopen(*window, dir.filePath(QStringLiteral("slices.diaphane"))));
    EXPECT_EQ(window->document()->sliceViews(), saved);
    EXPECT_EQ(window->document()->measurements(), m);
    EXPECT_EQ(window->sliceControls()->overlaySlider()->value(), 70);
    EXPECT_EQ(window->sliceControls()->conventionBox()->currentIndex(), 1);
    QTest::qWait(50);
    EXPECT_TRUE(view(*window, SliceOrientation::Axial)->isVisible());
}

// The real chest CT in the four-up layout: the axial slice through the chest shows air-dark
// lung and bright bone under the lung window, the readout gives HU and the letters' sides; a
// screenshot of the whole window (DIAPHANE_SCREENSHOT_DIR) for a person to look at. Then the
// colour demo in the same layout.
TEST(SliceViewsGui, FourUpOnTheChestCtAndTheColourDemo) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    const QString folder = test::lidcChestFolder();
    if (folder.isEmpty()) {
        GTEST_SKIP() << "no ../shared/data/lidc_idri_0314_ct_subset (set DIAPHANE_TEST_DATA)";
    }
    auto window = test::showMainWindow(96, {}, true);
    ASSERT_TRUE(window);
    setLayout(*window, ViewLayout::FourUp);
    test::waitForViewport(window->viewport());
    test::screenshot(QStringLiteral("slices-1-colour-demo-four-up"));
    SceneDocument* doc = window->document();
    QSignalSpy loaded(window->opener(), &OpenController::loaded);
    QSignalSpy failed(window->opener(), &OpenController::failed);
    window->opener()->openPath(folder, io::VolumeFormat::Dicom);
    ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }));
    ASSERT_EQ(failed.count(), 0);
    setLayout(*window, ViewLayout::FourUp);
    QComboBox* presets = window->sliceControls()->windowBox();
    presets->setCurrentIndex(1);
    emit presets->activated(1);  // lung
    ASSERT_TRUE(test::waitForViewport(window->viewport()));
    SliceView* axial = view(*window, SliceOrientation::Axial);
    axial->repaint();
    const QImage& image = axial->sliceImage();
    int dark = 0, bright = 0;
    for (int y = 0; y < image.height(); y += 2) {
        for (int x = 0; x < image.width(); x += 2) {
            const QColor c = image.pixelColor(x, y);
            // Lung window: air and lung (-1000 to -800 HU) grey 59 to 93, soft tissue and bone
            // white (or tinted, red kept high).
            dark += c.red() >= 50 && c.red() <= 100 && c.green() == c.red();
            bright += c.red() > 220;
        }
    }
    EXPECT_GT(dark, 2000) << "air and lung";
    EXPECT_GT(bright, 50) << "bone and soft tissue";
    const QString readout = axial->readoutAt(QPointF(axial->width() / 2.0, axial->height() / 2.0));
    EXPECT_TRUE(readout.contains(QStringLiteral(" HU"))) << readout.toStdString();
    QTest::mouseMove(axial, QPoint(axial->width() / 3, axial->height() / 2));
    QTest::qWait(100);
    test::screenshot(QStringLiteral("slices-2-chest-ct-four-up"));
    setLayout(*window, ViewLayout::OneSliceLarge);
    QTest::qWait(200);
    test::screenshot(QStringLiteral("slices-3-chest-ct-axial-large"));
    EXPECT_FALSE(doc->sliceViews().hasCursor);
}

// The slices redraw from the volume in memory on the UI thread at each edit of a drag: the
// event loop must still keep serving. The user drags the demo's skin band along the editor's
// material lane (its interval moves with the mouse), so the skin tint moves on the slices. The
// longest stall is printed and held below half a full frame's render time (plus 100 ms).
TEST(SliceViewsGui, DraggingAMaterialIntervalWithTheSlicesShownKeepsTheLoopServing) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = test::showMainWindow(128, {}, true);
    ASSERT_TRUE(window);
    setLayout(*window, ViewLayout::FourUp);
    window->sliceControls()->overlaySlider()->setValue(60);
    ASSERT_TRUE(test::waitForViewport(window->viewport()));
    TransferFunctionWidget* canvas = window->transferFunctionPanel()->canvas();
    const std::vector<Material>& materials = window->document()->scene().materials;
    int skin = -1;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        if (materials[i].name == "skin") skin = int(i);
    }
    ASSERT_GE(skin, 0);
    const Material before = materials[std::size_t(skin)];
    SliceView* axial = view(*window, SliceOrientation::Axial);
    axial->repaint();
    const QImage imageBefore = axial->sliceImage();
    const double middle = 0.5 * (before.lower + before.upper);
    const QPoint start(int(canvas->curvePixel(middle, 0.0).x()),
                       int(canvas->materialRect().center().y()));
    EventLoopLatencyProbe probe;
    probe.start();
    QTest::mousePress(canvas, Qt::LeftButton, {}, start);
    const int moves = 90;
    for (int i = 1; i <= moves; ++i) {
        const QPoint p = start + QPoint(int(-60.0 * std::min(1.0, i / 45.0)), 0);
        QMouseEvent move(QEvent::MouseMove, QPointF(p), canvas->mapToGlobal(QPointF(p)),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(canvas, &move);
        QTest::qWait(16);
    }
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, start + QPoint(-60, 0));
    ASSERT_TRUE(test::waitForViewport(window->viewport()));
    probe.stop();
    axial->repaint();
    std::printf(
        "[ UI stall ] four-up material drag: longest %.1f ms, %d gaps over %.0f ms, "
        "slices %dx%d\n",
        probe.longestStallMs(), probe.stutterCount(), EventLoopLatencyProbe::kStutterMs,
        axial->width(), axial->height());
    ::testing::Test::RecordProperty("longest_stall_ms", int(std::lround(probe.longestStallMs())));
    const Material after = window->document()->scene().materials[std::size_t(skin)];
    EXPECT_LT(after.lower, before.lower) << "the band moved down the scalar axis";
    EXPECT_NE(axial->sliceImage(), imageBefore) << "the overlay followed the material";
    // The three slices are redrawn on the UI thread (a few ms each on a free core), so the
    // bound is looser than UiStall's; a render on the UI thread would still exceed it.
    EXPECT_LT(probe.longestStallMs(), 0.5 * window->viewport()->lastFrame().renderMs + 100.0);
}

}  // namespace
}  // namespace diaphane::ui
