// Opening data through the same path as File > Open: a real chest CT series shows the chest, a
// broken file shows an error dialog naming it and the reason and leaves the scene alone.

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QUrl>

#include "UiTestSupport.h"
#include "support/TestSupport.h"
#include "ui/DataInfoPanel.h"
#include "ui/MainWindow.h"
#include "ui/OpenController.h"
#include "ui/RecentFiles.h"
#include "ui/SceneDocument.h"
#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

constexpr int kW = 160, kH = 120;

class LoadTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
        QSettings().clear();
        MainWindow::Options options;
        options.restoreLayout = false;
        options.demoSize = 64;
        window_ = std::make_unique<MainWindow>(options);
        window_->viewport()->setFixedSize(kW, kH);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
        ASSERT_TRUE(test::waitForViewport(window_->viewport()));
    }
    std::unique_ptr<MainWindow> window_;
};

TEST_F(LoadTest, ARealDicomFolderShowsTheChest) {
    const auto root = diaphane::test::testDataRoot();
    const QString folder = root ? QDir(QString::fromStdString(*root))
                                      .filePath(QStringLiteral("lidc_idri_0314_ct_subset"))
                                : QString();
    if (folder.isEmpty() || !QFileInfo(folder).isDir()) {
        GTEST_SKIP() << "no ../shared/data/lidc_idri_0314_ct_subset (set DIAPHANE_TEST_DATA)";
    }
    OpenController* opener = window_->opener();
    QSignalSpy loaded(opener, &OpenController::loaded);
    QSignalSpy failed(opener, &OpenController::failed);
    opener->openPath(folder, io::VolumeFormat::Dicom);  // what File > Open DICOM Folder calls
    ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }))
        << "the load neither finished nor failed";
    ASSERT_EQ(failed.count(), 0) << failed.first().at(1).toString().toStdString();
    SceneDocument* doc = window_->document();
    EXPECT_EQ(doc->info().modality, QStringLiteral("CT"));
    const Volume& v = *doc->scene().volume;
    EXPECT_EQ(v.dims(), glm::ivec3(512, 512, 48));
    EXPECT_NEAR(v.spacing().x, 0.78125, 1e-6);
    EXPECT_NEAR(v.spacing().z, 1.0, 1e-3);
    EXPECT_LE(doc->scalarRange().x, -1000.0 + 1.0) << "Hounsfield units: air";
    EXPECT_EQ(doc->undoStack()->count(), 0);
    EXPECT_TRUE(window_->dataInfoPanel()->text().contains(QStringLiteral("512 x 512 x 48")));
    EXPECT_TRUE(window_->windowTitle().contains(QStringLiteral("lidc_idri_0314_ct_subset")));
    EXPECT_EQ(RecentFiles::entries().value(0), QFileInfo(folder).absoluteFilePath());
    EXPECT_TRUE(!opener->progressDialog() || !opener->progressDialog()->isVisible())
        << "the progress dialog goes away when the load is done";

    ASSERT_TRUE(test::waitForViewport(window_->viewport(), 300000));
    const QImage shown = test::viewportImage(window_->viewport());
    // The chest slab (48 mm of a 400 mm field) seen from the front: a wide band of tissue.
    EXPECT_GT(test::foregroundFraction(shown), 0.15);
    const QImage reference = test::rendererReference(*window_->viewport(), *doc, kW, kH);
    const test::ImageDiff d = test::compare(shown, reference);
    EXPECT_LE(d.maxChannel, 2) << "mean " << d.meanAbs;
    if (d.maxChannel > 2) test::saveForFailure(QStringLiteral("dicom"), shown, reference);
}

TEST_F(LoadTest, ABadFileShowsWhyAndLeavesTheSceneUntouched) {
    const QString dir = QString::fromStdString(diaphane::test::makeTempDir("ui-bad-file"));
    const QString bad = QDir(dir).filePath(QStringLiteral("broken.nrrd"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("NRRD0004\ntype: short\ndimension: 3\nsizes: 64 64\nencoding: raw\n\n");
    }
    SceneDocument* doc = window_->document();
    const auto volumeBefore = doc->scene().volume;
    const quint64 serialBefore = doc->volumeSerial();
    const QString titleBefore = window_->windowTitle();
    const QImage imageBefore = test::viewportImage(window_->viewport());
    OpenController* opener = window_->opener();
    QSignalSpy failed(opener, &OpenController::failed);
    opener->openPath(bad);  // what File > Open File calls with the chosen file
    ASSERT_TRUE(test::waitFor([&] { return failed.count() > 0 || !opener->busy(); }));
    ASSERT_EQ(failed.count(), 1);
    QMessageBox* box = opener->errorDialog();
    ASSERT_TRUE(box);
    EXPECT_TRUE(box->isVisible());
    const QString text = box->text();
    EXPECT_TRUE(text.startsWith(QStringLiteral("Could not open broken.nrrd: ")))
        << text.toStdString();
    EXPECT_GT(text.size(), QStringLiteral("Could not open broken.nrrd: .").size() + 5)
        << "and a reason: " << text.toStdString();
    EXPECT_TRUE(box->detailedText().contains(bad)) << box->detailedText().toStdString();

    EXPECT_EQ(doc->scene().volume, volumeBefore) << "the scene is untouched";
    EXPECT_EQ(doc->volumeSerial(), serialBefore);
    EXPECT_EQ(window_->windowTitle(), titleBefore);
    ASSERT_TRUE(test::waitForViewport(window_->viewport()));
    EXPECT_EQ(test::compare(test::viewportImage(window_->viewport()), imageBefore).maxChannel, 0);
    box->close();

    // Dropping it on the window goes the same way (Qt delivers a drop to the widget that
    // accepted the drag's enter event).
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(bad)});
    QDragEnterEvent enter(QPoint(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    EXPECT_TRUE(enter.isAccepted()) << "the window takes dropped files";
    QDropEvent drop(QPointF(20, 20), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
    ASSERT_TRUE(test::waitFor([&] { return failed.count() > 1; }, 30000));
    ASSERT_TRUE(opener->errorDialog());
    EXPECT_TRUE(opener->errorDialog()->text().contains(QStringLiteral("broken.nrrd")));
    EXPECT_EQ(doc->scene().volume, volumeBefore);
    QDir(dir).removeRecursively();
}

}  // namespace
}  // namespace diaphane::ui
