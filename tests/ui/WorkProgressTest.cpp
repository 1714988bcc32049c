// Long work in the GUI shows progress with Cancel in the status bar (issue 17): a light-volume
// build of more than a second shows "Building the light volume" with a rising bar; Cancel stops
// it, the view keeps its (coarse) image and says so, and the next edit starts the work again.

#include <gtest/gtest.h>

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>

#include "UiTestSupport.h"
#include "ui/MainWindow.h"
#include "ui/SceneDocument.h"
#include "ui/ViewportWidget.h"
#include "ui/WorkProgressWidget.h"

namespace diaphane::ui {
namespace {

// A light volume at full resolution (one cell per voxel) of a 112-voxel phantom: several
// seconds of work on a few cores, most of it after the coarse first frame.
constexpr int kDemoVoxels = 112;
// The render threads run below the UI's priority: on a loaded machine the build may take long.
constexpr int kWaitMs = 300000;

void turnTheLight(SceneDocument* doc, double dx) {
    Lighting lighting = doc->scene().lighting;
    glm::dvec3 d = lighting.lights.at(0).direction;
    d.x += dx;
    lighting.lights.at(0).direction = glm::normalize(d);
    doc->setLighting(lighting, QStringLiteral("Light direction"));
}

TEST(UiWorkProgress, ALightVolumeBuildShowsRisingProgressAndCancelStopsIt) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = test::showMainWindow(kDemoVoxels, QSize(200, 150));
    ASSERT_TRUE(window);
    ViewportWidget* viewport = window->viewport();
    SceneDocument* doc = window->document();
    viewport->setGpuPolicy(ViewportWidget::GpuPolicy::Never);
    ASSERT_TRUE(test::waitForViewport(viewport));
    WorkProgressWidget* work = window->workProgress();
    ASSERT_NE(work, nullptr);
    EXPECT_FALSE(work->isVisible()) << "nothing shown while no work runs";

    RenderSettings fine = doc->renderSettings();
    fine.method = Method::TemplatesCached;
    fine.lightVolume.downsample = 1;
    QSignalSpy reports(viewport, &ViewportWidget::workProgress);
    QSignalSpy ends(viewport, &ViewportWidget::workEnded);
    doc->setRenderSettings(fine, QStringLiteral("Light volume resolution"));
    // The build runs past a second: the bar appears with the CLI's words, and its value rises.
    ASSERT_TRUE(test::waitFor([&] { return work->isVisible(); }, kWaitMs))
        << "no progress shown; last frame: " << window->frameStatus().toStdString() << ", "
        << reports.count() << " progress reports, " << ends.count() << " ends";
    const int first = work->bar()->value();
    EXPECT_TRUE(
        work->findChild<QLabel*>()->text().startsWith(QStringLiteral("Building the light volume")));
    EXPECT_TRUE(work->cancelButton()->isVisible());
    ASSERT_TRUE(test::waitFor([&] { return work->bar()->value() > first; }, kWaitMs))
        << "the bar stayed at " << first << "%";
    EXPECT_LT(work->bar()->value(), 100);
    test::screenshot(QStringLiteral("work-progress"));

    // Cancel: the bar goes, the view keeps its image and says it was cancelled, and no more
    // frames come while the document stays as it is.
    QSignalSpy frames(viewport, &ViewportWidget::frameShown);
    QTest::mouseClick(work->cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(test::waitFor([&] { return !work->isVisible(); }, 10000));
    EXPECT_TRUE(viewport->lastFrame().cancelled);
    EXPECT_FALSE(viewport->lastFrame().image.isNull()) << "the last image stays";
    EXPECT_FALSE(viewport->upToDate()) << "a cancelled build is no full-quality frame";
    EXPECT_TRUE(window->frameStatus().contains(QStringLiteral("cancelled")))
        << window->frameStatus().toStdString();
    EXPECT_TRUE(window->statusBar()->currentMessage().contains(QStringLiteral("cancelled")))
        << window->statusBar()->currentMessage().toStdString();
    test::screenshot(QStringLiteral("work-cancelled"));
    frames.clear();
    QTest::qWait(1500);
    EXPECT_EQ(frames.count(), 0) << "the cancelled build went on";

    // A new edit starts the work again (and Cancel stops it again).
    QSignalSpy progress(viewport, &ViewportWidget::workProgress);
    turnTheLight(doc, 0.3);
    ASSERT_TRUE(test::waitFor([&] { return work->isVisible(); }, kWaitMs));
    EXPECT_GT(progress.count(), 0);
    QTest::mouseClick(work->cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(test::waitFor([&] { return !work->isVisible(); }, 10000));
    EXPECT_TRUE(viewport->lastFrame().cancelled);

    // An edit after a cancel renders to full quality in the end.
    fine.lightVolume.downsample = 4;
    doc->setRenderSettings(fine, QStringLiteral("Light volume resolution"));
    ASSERT_TRUE(test::waitForViewport(viewport));
    EXPECT_FALSE(viewport->lastFrame().cancelled);
    EXPECT_FALSE(work->isVisible());
}

}  // namespace
}  // namespace diaphane::ui
