// A label map opened with File > Open (issue 17): shown as labels, one colour per label, the
// data panel saying so, with "Show as: Scalar values" to render its numbers instead; the
// choice is kept in the project. On the real masks of ../shared/data too.

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <map>
#include <tuple>

#include "UiTestSupport.h"
#include "support/TestSupport.h"
#include "ui/DataInfoPanel.h"
#include "ui/MainWindow.h"
#include "ui/OpenController.h"
#include "ui/SceneDocument.h"
#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

constexpr int kN = 32;

// Nested shells labelled 1, 2 and 5 in a 0 background, as a uint8 NRRD.
void writeShells(const QString& file) {
    QByteArray bytes(
        "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 32 32 32\n"
        "spacings: 1 1 1\nencoding: raw\n\n");
    for (int k = 0; k < kN; ++k)
        for (int j = 0; j < kN; ++j)
            for (int i = 0; i < kN; ++i) {
                const double r = std::sqrt(
                    double((i - 16) * (i - 16) + (j - 16) * (j - 16) + (k - 16) * (k - 16)));
                bytes.append(char(r < 5 ? 5 : r < 9 ? 2 : r < 13 ? 1 : 0));
            }
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

bool openAndWait(MainWindow& window, const QString& path) {
    QSignalSpy loaded(window.opener(), &OpenController::loaded);
    QSignalSpy failed(window.opener(), &OpenController::failed);
    window.opener()->openPath(path);
    return test::waitFor([&] { return loaded.count() + failed.count() > 0; }) &&
           loaded.count() == 1;
}

// Hues (30-degree bins) of the saturated foreground pixels, with how many pixels fall in each.
std::map<int, int> hues(const QImage& image) {
    std::map<int, int> seen;
    const QRgb bg = image.pixel(0, 0);
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::abs(qRed(p) - qRed(bg)) + std::abs(qGreen(p) - qGreen(bg)) +
                    std::abs(qBlue(p) - qBlue(bg)) <
                40) {
                continue;
            }
            const QColor c(p);
            if (c.hsvHue() >= 0 && c.hsvSaturation() > 60) ++seen[c.hsvHue() / 30];
        }
    return seen;
}

// The commonest hue bin of the foreground (-1: none saturated).
int dominantHue(const QImage& image) {
    int best = -1, most = 0;
    for (const auto& [bin, n] : hues(image)) {
        if (n > most) std::tie(best, most) = std::tie(bin, n);
    }
    return best;
}

int hueBin(glm::vec3 linear) {
    return QColor::fromRgbF(std::pow(linear.r, 1 / 2.2f), std::pow(linear.g, 1 / 2.2f),
                            std::pow(linear.b, 1 / 2.2f))
               .hsvHue() /
           30;
}

void chooseShowAs(DataInfoPanel* panel, DataKind kind) {
    QComboBox* box = panel->showAsBox();
    const int index = box->findData(int(kind));
    box->setCurrentIndex(index);
    emit box->activated(index);
}

TEST(LabelMapGui, ALabelFileOpensAsLabelsAndCanBeShownAsScalarValues) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    auto window = test::showMainWindow(32, QSize(200, 160));
    ASSERT_TRUE(window);
    SceneDocument* doc = window->document();
    DataInfoPanel* panel = window->dataInfoPanel();
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("shells.nrrd"));
    writeShells(file);
    ASSERT_TRUE(openAndWait(*window, file));

    EXPECT_EQ(doc->info().kind, DataKind::Labels);
    EXPECT_TRUE(doc->scene().volume->labelMap);
    EXPECT_EQ(doc->scene().materials.size(), 3u) << "one material per label";
    EXPECT_TRUE(panel->text().contains(QStringLiteral("shown as labels (4 integer values")))
        << panel->text().toStdString();
    ASSERT_TRUE(panel->showAsBox()->isVisibleTo(panel));
    EXPECT_EQ(panel->showAsBox()->currentData().toInt(), int(DataKind::Labels));
    ASSERT_TRUE(test::waitForViewport(window->viewport()));
    const QImage labels = test::viewportImage(window->viewport());
    // The outer shell (label 1) hides the others: the view is in its colour.
    const int labelHue = hueBin(doc->scene().materials.front().color);
    EXPECT_LE(std::abs(dominantHue(labels) - labelHue), 1)
        << "view hue bin " << dominantHue(labels) << ", label 1's " << labelHue;
    EXPECT_GT(test::foregroundFraction(labels), 0.05);
    test::screenshot(QStringLiteral("label-map-shells-as-labels"));

    // Show as scalar values: a preset over the numbers, the modality choice back.
    chooseShowAs(panel, DataKind::Scalar);
    EXPECT_EQ(doc->info().kind, DataKind::Scalar);
    EXPECT_FALSE(doc->scene().volume->labelMap);
    EXPECT_TRUE(panel->text().contains(QStringLiteral("shown as scalar values")));
    EXPECT_EQ(panel->showAsBox()->currentData().toInt(), int(DataKind::Scalar));
    EXPECT_TRUE(doc->scene().volume->sharesVoxelsWith(*doc->loadedVolume()));
    ASSERT_TRUE(test::waitForViewport(window->viewport()));
    test::screenshot(QStringLiteral("label-map-shells-as-scalar-values"));
    EXPECT_NE(dominantHue(test::viewportImage(window->viewport())), dominantHue(labels))
        << "the numbers under a preset, not label 1's colour";

    // Each choice comes back with the project.
    ASSERT_TRUE(test::saveAndReopen(*window, dir.filePath(QStringLiteral("scalar.diaphane"))));
    EXPECT_EQ(doc->info().kind, DataKind::Scalar);
    EXPECT_FALSE(doc->scene().volume->labelMap);
    ASSERT_TRUE(panel->showAsBox()->isVisibleTo(panel)) << "and the way back to labels";
    EXPECT_EQ(panel->showAsBox()->currentData().toInt(), int(DataKind::Scalar));
    ASSERT_TRUE(openAndWait(*window, file));
    ASSERT_EQ(doc->info().kind, DataKind::Labels);
    ASSERT_TRUE(test::saveAndReopen(*window, dir.filePath(QStringLiteral("labels.diaphane"))));
    EXPECT_EQ(doc->info().kind, DataKind::Labels);
    EXPECT_TRUE(doc->scene().volume->labelMap);
    EXPECT_EQ(doc->scene().materials.size(), 3u);
    ASSERT_TRUE(panel->showAsBox()->isVisibleTo(panel)) << "and the way back to scalar values";
    chooseShowAs(panel, DataKind::Scalar);
    EXPECT_FALSE(doc->scene().volume->labelMap);
}

// The real masks: the seg3d brain-and-skull mask (one label) and the TotalSegmentator map (32
// labels), each in colours of its labels instead of an opaque dome or scattered fragments.
TEST(LabelMapGui, RealMasksOpenAsLabels) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    const auto root = diaphane::test::testDataRoot();
    if (!root) GTEST_SKIP() << "no ../shared/data (set DIAPHANE_TEST_DATA)";
    const QDir data(QString::fromStdString(*root));
    const QString files[] = {data.filePath(QStringLiteral("seg3d_tooth_and_masks/BrainSkull.nrrd")),
                             data.filePath(QStringLiteral("totalseg_example/example_seg.nii.gz"))};
    auto window = test::showMainWindow(32, QSize(320, 260));
    ASSERT_TRUE(window);
    SceneDocument* doc = window->document();
    for (const QString& file : files) {
        if (!QFileInfo::exists(file)) {
            std::printf("[ label map ] skipped: %s is absent\n", qPrintable(file));
            continue;
        }
        ASSERT_TRUE(openAndWait(*window, file)) << file.toStdString();
        EXPECT_EQ(doc->info().kind, DataKind::Labels) << file.toStdString();
        EXPECT_TRUE(doc->scene().volume->labelMap);
        EXPECT_FALSE(doc->scene().materials.empty());
        EXPECT_TRUE(window->dataInfoPanel()->text().contains(QStringLiteral("shown as labels")));
        ASSERT_TRUE(test::waitForViewport(window->viewport(), 600000));
        const QImage image = test::viewportImage(window->viewport());
        EXPECT_GT(test::foregroundFraction(image), 0.05) << file.toStdString();
        std::printf("[ label map ] %s: %zu materials, %zu hues, %s\n", qPrintable(file),
                    doc->scene().materials.size(), hues(image).size(),
                    qPrintable(window->frameStatus()));
        test::screenshot(QStringLiteral("label-map-") + QFileInfo(file).baseName());
    }
}

}  // namespace
}  // namespace diaphane::ui
