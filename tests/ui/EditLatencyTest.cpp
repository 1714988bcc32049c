// Issue 18: on the chest CT, applying the lungs preset or setting a material's opacity to 0 left
// the view unchanged for 10-15 s, with the old "full quality" in the status bar. Every edit must
// show first as a cheaper frame of the edited scene (a preview, said in the status bar), then
// refine to one full-quality frame. The time to the first frame of the edit is printed (on this
// shared 2-core machine it is a measurement, never an assertion; the goal is 500 ms).

#include <gtest/gtest.h>

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <cstdio>
#include <functional>
#include <memory>

#include "UiTestSupport.h"
#include "support/TestSupport.h"
#include "ui/MainWindow.h"
#include "ui/MaterialPanel.h"
#include "ui/OpenController.h"
#include "ui/SceneDocument.h"
#include "ui/TransferFunctionPanel.h"
#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

struct EditOutcome {
    double firstFrameMs = -1.0;  ///< edit to the first frame of the edited scene
    double fullFrameMs = -1.0;   ///< edit to its full-quality frame
    RenderedFrame first;
    QString firstStatus;
};

class EditLatencyTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
        const auto root = diaphane::test::testDataRoot();
        folder_ = root ? QDir(QString::fromStdString(*root))
                             .filePath(QStringLiteral("lidc_idri_0314_ct_subset"))
                       : QString();
        if (folder_.isEmpty() || !QFileInfo(folder_).isDir()) {
            GTEST_SKIP() << "no ../shared/data/lidc_idri_0314_ct_subset (set DIAPHANE_TEST_DATA)";
        }
        QSettings().clear();
        MainWindow::Options options;
        options.restoreLayout = false;
        options.demoSize = 64;
        window_ = std::make_unique<MainWindow>(options);  // the real window and viewport size
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
        ASSERT_TRUE(test::waitForViewport(window_->viewport()));
        OpenController* opener = window_->opener();
        QSignalSpy loaded(opener, &OpenController::loaded);
        QSignalSpy failed(opener, &OpenController::failed);
        opener->openPath(folder_, io::VolumeFormat::Dicom);
        ASSERT_TRUE(test::waitFor([&] { return loaded.count() + failed.count() > 0; }, 300000));
        ASSERT_EQ(failed.count(), 0);
        ASSERT_TRUE(test::waitForViewport(window_->viewport(), 600000));
    }

    /// Runs `edit` on an idle, up-to-date view and follows the frames it causes.
    /// With DIAPHANE_SCREENSHOT_DIR set, `shot` names a screenshot of the first frame.
    EditOutcome follow(const std::function<void()>& edit, const QString& shot = {}) {
        ViewportWidget* view = window_->viewport();
        EditOutcome out;
        const quint64 before = view->lastFrame().requestId;
        QElapsedTimer clock;
        // Timed when the frame is shown, not when the test next looks.
        const QMetaObject::Connection c =
            QObject::connect(view, &ViewportWidget::frameShown, view, [&](const RenderedFrame& f) {
                if (out.firstFrameMs >= 0 || f.requestId <= before || !f.error.isEmpty()) return;
                out.firstFrameMs = double(clock.nsecsElapsed()) / 1e6;
                out.first = f;
                out.firstStatus = window_->frameStatus();
            });
        clock.start();
        edit();
        const bool first = test::waitFor([&] { return out.firstFrameMs >= 0; }, 600000);
        QObject::disconnect(c);
        EXPECT_TRUE(first) << "no frame of the edited scene";
        if (first && !shot.isEmpty()) test::screenshot(shot);
        EXPECT_TRUE(test::waitForViewport(view, 600000));
        out.fullFrameMs = double(clock.nsecsElapsed()) / 1e6;
        return out;
    }

    void expectPreviewThenFull(const EditOutcome& o, const char* what) {
        SCOPED_TRACE(what);
        const RenderedFrame& last = window_->viewport()->lastFrame();
        std::printf(
            "[ edit latency ] %s: first frame %.0f ms (%s, %dx%d, status '%s'), full quality "
            "%.0f ms (%dx%d)\n",
            what, o.firstFrameMs, o.first.preview ? "preview" : "full", o.first.size.width(),
            o.first.size.height(), o.firstStatus.toStdString().c_str(), o.fullFrameMs,
            last.size.width(), last.size.height());
        // The first frame of the edit is a cheap one, and it says so.
        EXPECT_TRUE(o.first.preview || o.first.refining);
        EXPECT_FALSE(o.firstStatus.contains(QStringLiteral("full quality")))
            << o.firstStatus.toStdString();
        // Then the view refines to one full-quality frame of the same edit.
        EXPECT_FALSE(last.preview);
        EXPECT_FALSE(last.refining);
        EXPECT_TRUE(window_->frameStatus().contains(QStringLiteral("full quality")))
            << window_->frameStatus().toStdString();
        EXPECT_LE(o.firstFrameMs, o.fullFrameMs);
    }

    QString folder_;
    std::unique_ptr<MainWindow> window_;
};

TEST_F(EditLatencyTest, APresetAndAnOpacityOfZeroShowAtOnceThenRefine) {
    SceneDocument* doc = window_->document();
    // The lungs preset, picked from the transfer-function panel's box as a user does.
    QComboBox* presets = window_->transferFunctionPanel()->presetBox();
    int lung = -1;
    for (int i = 0; i < presets->count(); ++i) {
        if (presets->itemData(i).toString() == QStringLiteral("ct-lung") ||
            presets->itemText(i).contains(QStringLiteral("lung"), Qt::CaseInsensitive)) {
            lung = i;
        }
    }
    ASSERT_GE(lung, 0) << "a lungs preset in the box";
    presets->setCurrentIndex(lung);
    QPushButton* apply = nullptr;
    for (QPushButton* b : window_->transferFunctionPanel()->findChildren<QPushButton*>()) {
        if (b->text().remove(QLatin1Char('&')) == QStringLiteral("Apply preset")) apply = b;
    }
    ASSERT_NE(apply, nullptr);
    const int undoBefore = doc->undoStack()->count();
    const EditOutcome preset = follow([&] { QTest::mouseClick(apply, Qt::LeftButton); },
                                      QStringLiteral("18-11-preset-preview"));
    EXPECT_EQ(doc->undoStack()->count(), undoBefore + 1) << "the preset is one edit";
    expectPreviewThenFull(preset, "CT lungs preset");

    // A material's opacity typed to 0 in the materials panel.
    ASSERT_FALSE(doc->scene().materials.empty());
    QDoubleSpinBox* opacity = window_->materialPanel()->opacityBox();
    const EditOutcome zero =
        follow([&] { test::typeInto(opacity, QStringLiteral("0"), 20, test::Commit::Enter); },
               QStringLiteral("18-12-opacity-preview"));
    expectPreviewThenFull(zero, "opacity 0");
}

}  // namespace
}  // namespace diaphane::ui
