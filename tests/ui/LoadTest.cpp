// Opening data through the same path as File > Open: a real chest CT series shows the chest, a
// broken file shows an error dialog naming it and the reason and leaves the scene alone.

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QUrl>
#include <cmath>
#include <filesystem>

#include "DicomWriter.h"
#include "UiTestSupport.h"
#include "core/Presets.h"
#include "support/TestSupport.h"
#include "ui/DataInfoPanel.h"
#include "ui/MainWindow.h"
#include "ui/MinipAdvisor.h"
#include "ui/OpenController.h"
#include "ui/ProjectController.h"
#include "ui/RecentFiles.h"
#include "ui/SceneDocument.h"
#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

constexpr int kW = 160, kH = 120;

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly)) << path.toStdString();
    ASSERT_EQ(f.write(bytes), bytes.size());
}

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
    /// Opens a file as File > Open does and waits until it is loaded.
    bool openAndWait(const QString& path) {
        QSignalSpy loaded(window_->opener(), &OpenController::loaded);
        window_->opener()->openPath(path);
        return test::waitFor([&] { return loaded.count() > 0; });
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
    writeFile(bad, "NRRD0004\ntype: short\ndimension: 3\nsizes: 64 64\nencoding: raw\n\n");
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
    test::screenshot(QStringLiteral("18-6-bad-file"));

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

// The error dialog of a file whose cause is in the file itself names that file and the cause:
// colour slices of different sizes name the odd slices and their sizes; an NRRD whose sizes
// disagree with its payload names the header and the bytes actually missing.
TEST_F(LoadTest, ErrorDialogsNameTheFileAndTheCause) {
    const QString dir = QString::fromStdString(diaphane::test::makeTempDir("ui-error-cause"));
    const QString stack = QDir(dir).filePath(QStringLiteral("stack"));
    QDir().mkpath(stack);
    for (int k = 0; k < 4; ++k) {
        QImage slice(k == 2 ? QSize(40, 30) : QSize(32, 32), QImage::Format_RGB888);
        slice.fill(QColor(180, 90, 60));
        ASSERT_TRUE(slice.save(QDir(stack).filePath(QStringLiteral("s%1.png").arg(k))));
    }
    writeFile(QDir(stack).filePath(QStringLiteral("spacing.txt")), "1 1 1\n");
    const QString nrrd = QDir(dir).filePath(QStringLiteral("short.nrrd"));
    writeFile(nrrd, QByteArray("NRRD0004\ntype: short\ndimension: 3\nsizes: 64 64 64\n"
                               "encoding: raw\nendian: little\n\n") +
                        QByteArray(64 * 64 * 2 * 10, '\0'));  // 10 of 64 slices
    OpenController* opener = window_->opener();
    QSignalSpy failed(opener, &OpenController::failed);
    const auto dialogFor = [&](const QString& path, io::VolumeFormat format, const char* shot) {
        const int before = int(failed.count());
        opener->openPath(path, format);
        EXPECT_TRUE(test::waitFor([&] { return failed.count() > before; }, 30000)) << shot;
        QMessageBox* box = opener->errorDialog();
        if (!box) return QString();
        test::screenshot(QString::fromLatin1(shot));
        const QString text = box->text() + QLatin1Char('\n') + box->informativeText();
        box->close();
        return text;
    };

    const QString sizes = dialogFor(stack, io::VolumeFormat::SliceStack, "18-7-slice-sizes");
    EXPECT_TRUE(sizes.contains(QStringLiteral("differ in size"))) << sizes.toStdString();
    EXPECT_TRUE(sizes.contains(QStringLiteral("s2.png"))) << "names the odd slice";
    EXPECT_TRUE(sizes.contains(QStringLiteral("40x30"))) << sizes.toStdString();
    EXPECT_FALSE(sizes.contains(QStringLiteral("memory budget"))) << sizes.toStdString();

    const QString shortText = dialogFor(nrrd, io::VolumeFormat::Nrrd, "18-8-nrrd-short");
    EXPECT_TRUE(shortText.contains(QStringLiteral("short.nrrd"))) << shortText.toStdString();
    // 54 slices of 8 KiB are missing: 442,368 bytes, not one slice's 8192.
    EXPECT_TRUE(shortText.contains(QStringLiteral("442368 bytes"))) << shortText.toStdString();
    EXPECT_FALSE(shortText.contains(QStringLiteral("8192 bytes"))) << shortText.toStdString();
    QDir(dir).removeRecursively();
}

// 8x8 MR slices at these z positions, z<k>.dcm, each holding 10 * z.
void writeSeries(const QString& dir, const std::vector<double>& z) {
    for (std::size_t k = 0; k < z.size(); ++k) {
        diaphane::test::DicomSpec s;
        s.rows = s.columns = 8;
        s.modality = "MR";
        s.position = glm::dvec3(-4, -4, z[k]);
        s.instanceNumber = int(k) + 1;
        s.pixels.assign(64, int(std::lround(10.0 * z[k])));
        diaphane::test::writeDicom(
            QDir(dir).filePath(QStringLiteral("z%1.dcm").arg(k)).toStdString(), s);
    }
}

QAbstractButton* buttonLabelled(QMessageBox* box, const QString& text) {
    for (QAbstractButton* b : box->buttons()) {
        if (b->text() == text) return b;
    }
    return nullptr;
}

// A series with a truncated slice: a question names the damaged file and says what resampling
// does; Cancel leaves the scene alone, "Resample and open" loads it with the slice interpolated,
// and the data panel says so, naming the file.
TEST_F(LoadTest, ADamagedSliceIsNamedAndResampledOnlyWhenTheUserAgrees) {
    const QString dir = QString::fromStdString(diaphane::test::makeTempDir("ui-damaged"));
    writeSeries(dir, {0, 2, 4, 6, 8});
    const std::string z2 = QDir(dir).filePath(QStringLiteral("z2.dcm")).toStdString();
    std::filesystem::resize_file(z2, std::filesystem::file_size(z2) - 20);
    SceneDocument* doc = window_->document();
    const auto volumeBefore = doc->scene().volume;
    OpenController* opener = window_->opener();
    QSignalSpy loaded(opener, &OpenController::loaded);
    QSignalSpy failed(opener, &OpenController::failed);
    opener->openPath(dir, io::VolumeFormat::Dicom);
    ASSERT_TRUE(test::waitFor([&] { return opener->resampleDialog() || failed.count() > 0; }));
    ASSERT_EQ(failed.count(), 0) << failed.first().at(1).toString().toStdString();
    QMessageBox* box = opener->resampleDialog();
    ASSERT_TRUE(test::waitFor([&] { return box->isVisible(); }));
    EXPECT_TRUE(box->text().contains(QStringLiteral("z2.dcm is damaged")))
        << box->text().toStdString();
    test::screenshot(QStringLiteral("18-9-damaged-slice"));
    EXPECT_FALSE(box->text().contains(QStringLiteral("allow resampling"))) << "no CLI hint";
    EXPECT_TRUE(box->informativeText().contains(QStringLiteral("interpolating")))
        << box->informativeText().toStdString();
    QAbstractButton* cancel = box->button(QMessageBox::Cancel);
    ASSERT_TRUE(cancel);
    QTest::mouseClick(cancel, Qt::LeftButton);
    ASSERT_TRUE(test::waitFor([&] { return !opener->resampleDialog(); }));
    QTest::qWait(200);
    EXPECT_EQ(loaded.count(), 0);
    EXPECT_EQ(doc->scene().volume, volumeBefore) << "cancelled: the scene is untouched";

    opener->openPath(dir, io::VolumeFormat::Dicom);
    ASSERT_TRUE(test::waitFor([&] { return opener->resampleDialog() != nullptr; }));
    box = opener->resampleDialog();
    ASSERT_TRUE(test::waitFor([&] { return box->isVisible(); }));
    QAbstractButton* resample = buttonLabelled(box, QStringLiteral("Resample and open"));
    ASSERT_TRUE(resample);
    QTest::mouseClick(resample, Qt::LeftButton);
    ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }));
    ASSERT_EQ(failed.count(), 0) << failed.first().at(1).toString().toStdString();
    EXPECT_EQ(doc->scene().volume->dims(), glm::ivec3(8, 8, 5));
    EXPECT_FLOAT_EQ(doc->scene().volume->scalar(3, 3, 2), 40.0f) << "interpolated from z1 and z3";
    const QString panel = window_->dataInfoPanel()->text();
    EXPECT_TRUE(panel.contains(QStringLiteral("z2.dcm is damaged"))) << panel.toStdString();
    EXPECT_TRUE(panel.contains(QStringLiteral("interpolated from its neighbours")))
        << panel.toStdString();
    test::screenshot(QStringLiteral("18-10-damaged-slice-resampled"));
    EXPECT_TRUE(opener->currentRequest().resampleIrregularSpacing)
        << "a project saved now reopens with the same resampling";
    QDir(dir).removeRecursively();
}

// Spacing that varies by a few percent opens without a question and says so in the data panel;
// more irregular spacing asks first, saying why.
TEST_F(LoadTest, UnevenSpacingOpensWithANoteOrAsksToResample) {
    const QString root = QString::fromStdString(diaphane::test::makeTempDir("ui-spacing"));
    const QString jitter = QDir(root).filePath(QStringLiteral("jitter"));
    const QString drift = QDir(root).filePath(QStringLiteral("drift"));
    QDir().mkpath(jitter);
    QDir().mkpath(drift);
    writeSeries(jitter, {0.0, 5.1, 9.9, 15.05, 20.0, 24.9, 30.0});
    writeSeries(drift, {0.0, 4.8, 9.6, 14.4, 19.6, 24.8, 30.0});
    OpenController* opener = window_->opener();
    QSignalSpy loaded(opener, &OpenController::loaded);
    opener->openPath(jitter, io::VolumeFormat::Dicom);
    ASSERT_TRUE(test::waitFor([&] { return loaded.count() > 0 || opener->resampleDialog(); }));
    ASSERT_FALSE(opener->resampleDialog()) << "no question for a few percent";
    EXPECT_EQ(window_->document()->scene().volume->dims(), glm::ivec3(8, 8, 7));
    const QString panel = window_->dataInfoPanel()->text();
    EXPECT_TRUE(panel.contains(QStringLiteral("slice spacing varies from 4.8 to 5.15 mm")))
        << panel.toStdString();

    opener->openPath(drift, io::VolumeFormat::Dicom);
    ASSERT_TRUE(test::waitFor([&] { return opener->resampleDialog() != nullptr; }));
    QMessageBox* box = opener->resampleDialog();
    EXPECT_TRUE(box->text().contains(QStringLiteral("more than the 10% tolerance")))
        << box->text().toStdString();
    QTest::mouseClick(buttonLabelled(box, QStringLiteral("Resample and open")), Qt::LeftButton);
    ASSERT_TRUE(test::waitFor([&] { return loaded.count() > 1; }));
    EXPECT_TRUE(window_->dataInfoPanel()->text().contains(
        QStringLiteral("resampled by linear interpolation to 7 slices")));
    QDir(root).removeRecursively();
}

// A NRRD without space directions: the data panel says the orientation is assumed, after
// File > Open and after the project is saved and reopened.
TEST_F(LoadTest, AVolumeWithoutOrientationSaysSoInTheDataPanel) {
    const QString dir = QString::fromStdString(diaphane::test::makeTempDir("ui-orientation"));
    const QString nrrd = QDir(dir).filePath(QStringLiteral("head.nrrd"));
    QByteArray voxels(512, '\0');
    for (int i = 0; i < 512; ++i) voxels[i] = char((i * 7) % 200);
    writeFile(nrrd, QByteArray("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 8 8 8\n"
                               "spacings: 1 1 2\nencoding: raw\n\n") +
                        voxels);
    ASSERT_TRUE(openAndWait(nrrd));
    auto panelSaysSo = [&] {
        const QString panel = window_->dataInfoPanel()->text();
        EXPECT_TRUE(panel.contains(QStringLiteral("Orientation unknown"))) << panel.toStdString();
        EXPECT_TRUE(panel.contains(QStringLiteral("no space directions"))) << panel.toStdString();
    };
    panelSaysSo();
    ProjectController* projects = window_->projects();
    projects->setSavePrompt([](const QString&) { return ProjectController::SaveChoice::Discard; });
    const QString project = QDir(dir).filePath(QStringLiteral("head.diaphane"));
    ASSERT_TRUE(projects->saveTo(project));
    QSignalSpy opened(projects, &ProjectController::opened);
    window_->opener()->openDemo();
    EXPECT_FALSE(window_->dataInfoPanel()->text().contains(QStringLiteral("Orientation unknown")));
    projects->openProject(project);
    ASSERT_TRUE(test::waitFor([&] { return opened.count() > 0; }));
    panelSaysSo();
    QDir(dir).removeRecursively();
}

// An NRRD says nothing of its modality: the data panel shows the one inferred (MR: unsigned
// values over a dark background) with a choice of another, which applies the preset that suits
// it as one undo step and is saved in the project.
TEST_F(LoadTest, AnInferredModalityIsShownAndCanBeChanged) {
    const QString dir = QString::fromStdString(diaphane::test::makeTempDir("ui-modality"));
    const QString nrrd = QDir(dir).filePath(QStringLiteral("scan.nrrd"));
    QByteArray voxels(16 * 16 * 16, '\0');
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i) {
                const int r2 = (i - 8) * (i - 8) + (j - 8) * (j - 8) + (k - 8) * (k - 8);
                voxels[(k * 16 + j) * 16 + i] = char(r2 < 30 ? 120 + (i * 7 + j) % 60 : 3);
            }
    writeFile(nrrd, QByteArray("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 16 16 16\n"
                               "spacings: 2 2 2\nencoding: raw\n\n") +
                        voxels);
    ASSERT_TRUE(openAndWait(nrrd));
    SceneDocument* doc = window_->document();
    DataInfoPanel* panel = window_->dataInfoPanel();
    EXPECT_EQ(doc->info().modality, QStringLiteral("MR"));
    EXPECT_TRUE(panel->text().contains(QStringLiteral("MR (inferred from the value range)")))
        << panel->text().toStdString();
    QComboBox* box = panel->modalityBox();
    ASSERT_TRUE(box->isVisibleTo(panel));
    EXPECT_EQ(box->currentData().toString(), QStringLiteral("MR"));
    const std::vector<Material> mr = doc->scene().materials;
    EXPECT_EQ(mr.back().name, "bright tissue") << "an MR preset, not the foreground blob";

    // Choose PET: the PET preset, one undo step.
    const int pet = box->findData(QStringLiteral("PT"));
    box->setCurrentIndex(pet);
    emit box->activated(pet);
    EXPECT_EQ(doc->info().modality, QStringLiteral("PT"));
    EXPECT_EQ(doc->scene().materials.back().name, "hot spots");
    EXPECT_TRUE(panel->text().contains(QStringLiteral("PET (chosen; inferred MR from")))
        << panel->text().toStdString();
    doc->undoStack()->undo();
    EXPECT_EQ(doc->info().modality, QStringLiteral("MR"));
    EXPECT_EQ(doc->scene().materials, mr);
    EXPECT_EQ(box->currentData().toString(), QStringLiteral("MR"));
    doc->undoStack()->redo();
    EXPECT_EQ(doc->info().modality, QStringLiteral("PT"));

    // Saved in the project and back on opening it.
    ProjectController* projects = window_->projects();
    projects->setSavePrompt([](const QString&) { return ProjectController::SaveChoice::Discard; });
    const QString project = QDir(dir).filePath(QStringLiteral("scan.diaphane"));
    ASSERT_TRUE(projects->saveTo(project));
    EXPECT_EQ(projects->currentProject().data.modality, "PT");
    QSignalSpy opened(projects, &ProjectController::opened);
    window_->opener()->openDemo();
    EXPECT_FALSE(box->isVisibleTo(panel)) << "the demo's modality is not inferred";
    projects->openProject(project);
    ASSERT_TRUE(test::waitFor([&] { return opened.count() > 0; }));
    EXPECT_EQ(doc->info().modality, QStringLiteral("PT"));
    EXPECT_EQ(doc->info().inferredModality, QStringLiteral("MR"));
    EXPECT_EQ(doc->scene().materials.back().name, "hot spots");
    EXPECT_EQ(box->currentData().toString(), QStringLiteral("PT"));
    QDir(dir).removeRecursively();
}

// MinIP on a CT with the bone preset shows nothing (the darkest value on every ray is the air
// around the body, which the preset makes transparent): the status bar offers the lung window
// inside the body, which applies the lung preset and crops to the body in one undo step.
TEST_F(LoadTest, MinipOnCtOffersTheLungWindowInsideTheBody) {
    const QString dir = QString::fromStdString(diaphane::test::makeTempDir("ui-minip"));
    const QString nrrd = QDir(dir).filePath(QStringLiteral("chest.nrrd"));
    constexpr int n = 24;
    QByteArray voxels(n * n * n * 2, '\0');
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                // Air around a body (40 HU) from i, j = 6 to 17 with a lung (-850) inside.
                const bool body = i >= 6 && i < 18 && j >= 6 && j < 18;
                const bool lung = i >= 9 && i < 15 && j >= 9 && j < 15;
                const qint16 hu = lung ? -850 : body ? 40 : -1000;
                const int at = 2 * ((k * n + j) * n + i);
                voxels[at] = char(hu & 0xff);
                voxels[at + 1] = char((hu >> 8) & 0xff);
            }
    writeFile(nrrd, QByteArray("NRRD0004\ntype: int16\ndimension: 3\nsizes: 24 24 24\n"
                               "spacings: 2 2 2\nendian: little\nencoding: raw\n\n") +
                        voxels);
    ASSERT_TRUE(openAndWait(nrrd));
    SceneDocument* doc = window_->document();
    ASSERT_EQ(doc->info().modality, QStringLiteral("CT"));
    MinipAdvisor* advisor = window_->minipAdvisor();
    EXPECT_TRUE(advisor->button()->isHidden()) << "no advice before MinIP";
    const std::vector<Material> bone = doc->scene().materials;
    RenderSettings s = doc->renderSettings();
    s.method = Method::MinIntensity;
    doc->setRenderSettings(s, QStringLiteral("MinIP"));
    EXPECT_TRUE(advisor->applies());
    EXPECT_FALSE(advisor->button()->isHidden());
    advisor->button()->click();
    EXPECT_EQ(doc->scene().materials, presetMaterials("ct-lung", *doc->scene().volume));
    const Clipping& c = doc->renderSettings().clipping;
    ASSERT_TRUE(c.cropEnabled);
    const glm::dvec3 inBody = doc->scene().volume->worldFromVoxel(glm::dvec3(7, 7, 12));
    const glm::dvec3 outside = doc->scene().volume->worldFromVoxel(glm::dvec3(2, 2, 12));
    EXPECT_TRUE(c.keeps(inBody));
    EXPECT_FALSE(c.keeps(outside)) << "the air around the body is cropped away";
    EXPECT_TRUE(advisor->button()->isHidden()) << "applied: the advice goes";
    doc->undoStack()->undo();
    EXPECT_EQ(doc->scene().materials, bone);
    EXPECT_FALSE(doc->renderSettings().clipping.cropEnabled);
    EXPECT_EQ(doc->renderSettings().method, Method::MinIntensity) << "one undo step";
    QDir(dir).removeRecursively();
}

}  // namespace
}  // namespace diaphane::ui
