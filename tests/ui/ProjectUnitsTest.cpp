// What the loader said about the data survives a project round trip (issue 18): the "HU" of a
// CT on the transfer function's axis, the modality and the patient in the data panel, as when
// the data was opened directly.

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "UiTestSupport.h"
#include "support/TestSupport.h"
#include "ui/MainWindow.h"
#include "ui/OpenController.h"
#include "ui/ProjectController.h"
#include "ui/SceneDocument.h"
#include "ui/TransferFunctionPanel.h"
#include "ui/TransferFunctionWidget.h"

namespace diaphane::ui {
namespace {

// What the editor's readout says under the mouse (its axis labels use the same units).
QString hoverReadout(TransferFunctionWidget* canvas) {
    QSignalSpy hover(canvas, &TransferFunctionWidget::hoverText);
    QTest::mouseMove(canvas, QPoint(canvas->width() / 2, canvas->height() / 3));
    QTest::mouseMove(canvas, QPoint(canvas->width() / 2 + 5, canvas->height() / 3));
    return hover.isEmpty() ? QString() : hover.last().at(0).toString();
}

TEST(ProjectUnits, TheCtUnitsAndModalitySurviveSavingAndReopening) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    const QString folder = test::lidcChestFolder();
    if (folder.isEmpty()) {
        GTEST_SKIP() << "no ../shared/data/lidc_idri_0314_ct_subset (set DIAPHANE_TEST_DATA)";
    }
    const auto shown = test::showMainWindow(32, QSize(160, 120));
    ASSERT_TRUE(shown);
    MainWindow& window = *shown;
    SceneDocument* doc = window.document();
    RenderSettings s = doc->renderSettings();
    s.method = Method::Unlit;  // carried over to the CT: cheap frames
    doc->setRenderSettings(s, QStringLiteral("unlit"));

    OpenController* opener = window.opener();
    QSignalSpy loaded(opener, &OpenController::loaded);
    QSignalSpy failed(opener, &OpenController::failed);
    opener->openPath(folder, io::VolumeFormat::Dicom);
    ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }));
    ASSERT_EQ(failed.count(), 0);
    ASSERT_EQ(doc->info().units, QStringLiteral("HU"));
    TransferFunctionWidget* canvas = window.transferFunctionPanel()->canvas();
    const QString opened = hoverReadout(canvas);
    EXPECT_TRUE(opened.contains(QStringLiteral(" HU"))) << opened.toStdString();
    const VolumeInfo before = doc->info();

    QTemporaryDir dir;
    ASSERT_TRUE(test::saveAndReopen(window, dir.filePath(QStringLiteral("chest.diaphane"))));
    const VolumeInfo& after = doc->info();
    EXPECT_EQ(after.units, QStringLiteral("HU")) << "was empty after reopening";
    EXPECT_EQ(after.modality, before.modality);
    EXPECT_EQ(after.patient, before.patient);
    EXPECT_EQ(after.series, before.series);
    EXPECT_EQ(after.format, before.format);
    EXPECT_EQ(after.sourcePath, before.sourcePath);
    EXPECT_EQ(after.title, QStringLiteral("chest.diaphane")) << "the project names the window";
    const QString readout = hoverReadout(canvas);
    EXPECT_TRUE(readout.contains(QStringLiteral(" HU"))) << readout.toStdString();
    if (!qgetenv("DIAPHANE_SCREENSHOT_DIR").isEmpty()) {
        EXPECT_TRUE(test::waitForViewport(window.viewport(), 300000));
        test::screenshot(QStringLiteral("18-14-hu-after-reopening"));
    }
}

TEST(ProjectUnits, APhantomProjectKeepsItsUnitsToo) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    const auto window = test::showMainWindow(32);
    ASSERT_TRUE(window);
    const QString units = window->document()->info().units;
    ASSERT_EQ(units, QStringLiteral("luminance"));
    QTemporaryDir dir;
    ASSERT_TRUE(test::saveAndReopen(*window, dir.filePath(QStringLiteral("demo.diaphane"))));
    EXPECT_EQ(window->document()->info().units, units);
    EXPECT_EQ(window->document()->info().kind, DataKind::Color);
}

}  // namespace
}  // namespace diaphane::ui
