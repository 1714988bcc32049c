// Screenshots of the real window under Xvfb at each stage, for people to look at: only when
// DIAPHANE_SCREENSHOT_DIR names a folder (`import -window root` writes there).
//   DIAPHANE_SCREENSHOT_DIR=/tmp/shots xvfb-run -a -s "-screen 0 1280x900x24"
//       build/tests/ui/ui_tests --gtest_filter='Screenshots.*'

#include <gtest/gtest.h>

#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QGroupBox>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QToolButton>

#include "UiTestSupport.h"
#include "core/Methods.h"
#include "support/TestSupport.h"
#include "ui/CropClipPanel.h"
#include "ui/DataInfoPanel.h"
#include "ui/MainWindow.h"
#include "ui/OpenController.h"
#include "ui/SceneDocument.h"
#include "ui/TransferFunctionEditorModel.h"
#include "ui/ViewportWidget.h"
#include "ui/VolumeAxesWidget.h"

namespace diaphane::ui {
namespace {

// Only with DIAPHANE_SCREENSHOT_DIR set and a display.
class Screenshots : public ::testing::Test {
protected:
    void SetUp() override {
        if (qgetenv("DIAPHANE_SCREENSHOT_DIR").isEmpty()) {
            GTEST_SKIP() << "set DIAPHANE_SCREENSHOT_DIR to take screenshots";
        }
        if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    }
};

TEST_F(Screenshots, DemoEditDicomAndError) {
    QSettings().clear();
    MainWindow::Options options;
    options.restoreLayout = false;
    MainWindow window(options);
    window.move(0, 0);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(test::waitForViewport(window.viewport()));
    EXPECT_FALSE(test::screenshot(QStringLiteral("1-demo")).isEmpty());

    // An edit: fainter skin lets the skull and brain show through; a curve point dims fat.
    TransferFunctionEditorModel* model = window.editorModel();
    model->editMaterial(0, QStringLiteral("Change opacity of skin"), 0,
                        [](Material& m) { m.opacity = 0.06f; });
    model->addOpacityPoint(150.0, 0.6);
    model->selectMaterial(0);
    ASSERT_TRUE(test::waitForViewport(window.viewport()));
    EXPECT_FALSE(test::screenshot(QStringLiteral("2-after-edit")).isEmpty());

    const auto root = diaphane::test::testDataRoot();
    const QString folder = root ? QDir(QString::fromStdString(*root))
                                      .filePath(QStringLiteral("lidc_idri_0314_ct_subset"))
                                : QString();
    OpenController* opener = window.opener();
    QSignalSpy loaded(opener, &OpenController::loaded);
    QSignalSpy failed(opener, &OpenController::failed);
    if (QFileInfo(folder).isDir()) {
        opener->openPath(folder, io::VolumeFormat::Dicom);
        ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }));
        ASSERT_EQ(failed.count(), 0);
        ASSERT_TRUE(test::waitForViewport(window.viewport(), 300000));
        EXPECT_FALSE(test::screenshot(QStringLiteral("3-dicom")).isEmpty());
    }

    const QString dir = QString::fromStdString(diaphane::test::makeTempDir("ui-shot"));
    const QString bad = QDir(dir).filePath(QStringLiteral("broken.nrrd"));
    QFile f(bad);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("NRRD0004\ntype: short\ndimension: 3\nsizes: 64 64\nencoding: raw\n\n");
    f.close();
    opener->openPath(bad);
    ASSERT_TRUE(test::waitFor([&] { return failed.count() > 0; }, 30000));
    ASSERT_TRUE(opener->errorDialog());
    EXPECT_FALSE(test::screenshot(QStringLiteral("4-error-dialog")).isEmpty());
    opener->errorDialog()->close();
    QDir(dir).removeRecursively();
}

// Issue 18's fixed states at 1280 x 800 (run with -screen 0 1280x800x24): the window with its
// docks and status bar, the scattering dock, the clipping plane while edited, and a volume
// without orientation (Stanford CThead, NRRD without space directions) before and after
// Flip S-I.
TEST_F(Screenshots, LayoutClippingPlaneAndAxisControls) {
    const auto window = test::showMainWindow(128);
    ASSERT_TRUE(window);
    window->move(0, 0);
    ASSERT_TRUE(test::waitForViewport(window->viewport()));
    EXPECT_FALSE(test::screenshot(QStringLiteral("18-1-window")).isEmpty());
    window->findChild<QDockWidget*>(QStringLiteral("dock.scattering"))->raise();
    EXPECT_FALSE(test::screenshot(QStringLiteral("18-2-scattering")).isEmpty());

    QGroupBox* plane = nullptr;
    for (auto* g : window->cropClipPanel()->findChildren<QGroupBox*>()) {
        if (g->title() == QStringLiteral("Clipping plane")) plane = g;
    }
    ASSERT_TRUE(plane);
    test::clickCheckOf(plane);
    ASSERT_TRUE(test::waitForViewport(window->viewport()));
    EXPECT_FALSE(test::screenshot(QStringLiteral("18-3-clipping-plane")).isEmpty());
    test::clickCheckOf(plane);

    const auto root = diaphane::test::testDataRoot();
    const QString head = root ? QDir(QString::fromStdString(*root))
                                    .filePath(QStringLiteral("stanford_cthead/CThead.nhdr"))
                              : QString();
    if (!QFileInfo(head).isFile()) return;
    OpenController* opener = window->opener();
    QSignalSpy loaded(opener, &OpenController::loaded);
    QSignalSpy failed(opener, &OpenController::failed);
    opener->openPath(head);
    ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }));
    ASSERT_EQ(failed.count(), 0);
    window->findChild<QDockWidget*>(QStringLiteral("dock.data"))->raise();
    ASSERT_TRUE(test::waitForViewport(window->viewport(), 300000));
    EXPECT_FALSE(test::screenshot(QStringLiteral("18-4-no-orientation")).isEmpty());
    window->dataInfoPanel()->axesWidget()->flipButton(2)->click();
    ASSERT_TRUE(test::waitForViewport(window->viewport(), 300000));
    EXPECT_FALSE(test::screenshot(QStringLiteral("18-5-flipped-upright")).isEmpty());
}

// Issue 17's look at real data as a user meets it (run with -screen 0 1280x800x24): the demo
// window with every CPU ray-casting method, then every real volume in ../shared/data at
// default settings (the preset, method and light the scene builder picks).
TEST_F(Screenshots, TheDemoWithEveryMethodAndEveryRealVolume) {
    QSettings().clear();
    MainWindow::Options options;
    options.restoreLayout = false;
    options.gpuPolicy = ViewportWidget::GpuPolicy::Never;
    MainWindow window(options);
    window.move(0, 0);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(test::waitForViewport(window.viewport(), 900000));
    SceneDocument* doc = window.document();
    const RenderSettings initial = doc->renderSettings();
    for (const MethodInfo& m : methods()) {
        if (!m.cpu || !m.rayCast) continue;
        RenderSettings s = initial;
        s.method = m.method;
        doc->setRenderSettings(s, QStringLiteral("method"));
        ASSERT_TRUE(test::waitForViewport(window.viewport(), 900000)) << m.name;
        test::screenshot(QStringLiteral("17-demo-") +
                         QString::fromUtf8(m.name.data(), qsizetype(m.name.size())));
    }
    doc->setRenderSettings(initial, QStringLiteral("method"));

    const auto root = diaphane::test::testDataRoot();
    if (!root) return;
    const QDir data(QString::fromStdString(*root));
    struct Real {
        const char* shot;
        const char* path;
        io::VolumeFormat format;
    };
    const Real reals[] = {
        {"lidc-chest-ct", "lidc_idri_0314_ct_subset", io::VolumeFormat::Dicom},
        {"totalseg-ct-j2k", "totalseg_example/example_ct_dicom", io::VolumeFormat::Dicom},
        {"totalseg-ct-nifti", "totalseg_example/example_ct_sm.nii.gz", io::VolumeFormat::Auto},
        {"totalseg-mr-nifti", "totalseg_example/example_mr_sm.nii.gz", io::VolumeFormat::Auto},
        {"totalseg-labels", "totalseg_example/example_seg_dicom.nii.gz", io::VolumeFormat::Auto},
        {"stanford-ct-head", "stanford_cthead/CThead.nhdr", io::VolumeFormat::Auto},
        {"seg3d-tooth", "seg3d_tooth_and_masks/tooth.nhdr", io::VolumeFormat::Auto},
        {"seg3d-brain-skull", "seg3d_tooth_and_masks/BrainSkull.nrrd", io::VolumeFormat::Auto},
        {"pyradiomics-brain-mr", "pyradiomics_nrrd/brain1_image.nrrd", io::VolumeFormat::Auto},
        {"pyradiomics-prostate", "pyradiomics_nrrd/prostate_phantom_subvolume.nrrd",
         io::VolumeFormat::Auto},
        {"i2nii-epi-mr", "i2nii_format_zoo/mha.mha", io::VolumeFormat::Auto},
        {"dicom2nifti-mr-rle", "dicom2nifti_tests/generic/compressed_rle/001",
         io::VolumeFormat::Dicom},
    };
    OpenController* opener = window.opener();
    for (const Real& r : reals) {
        const QString path = data.filePath(QString::fromLatin1(r.path));
        if (!QFileInfo::exists(path)) continue;
        QSignalSpy loaded(opener, &OpenController::loaded);
        QSignalSpy failed(opener, &OpenController::failed);
        opener->openPath(path, r.format);
        ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }, 300000))
            << r.path;
        if (failed.count() > 0) {
            test::screenshot(QStringLiteral("17-refused-") + QString::fromLatin1(r.shot));
            if (opener->errorDialog()) opener->errorDialog()->close();
            ADD_FAILURE() << r.path << " was refused";
            continue;
        }
        EXPECT_TRUE(test::waitForViewport(window.viewport(), 900000)) << r.path;
        test::screenshot(QStringLiteral("17-") + QString::fromLatin1(r.shot));
    }
}

}  // namespace
}  // namespace diaphane::ui
