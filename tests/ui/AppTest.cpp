// The application as a user sees it, under Xvfb: the window opens on the demo, its viewport
// shows the renderer's image, edits change it and regenerate only what they touch, undo brings
// the picture back, the standard views and the saved layout work.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <memory>

#include "UiTestSupport.h"
#include "core/WorkCounters.h"
#include "render/GpuRayCaster.h"
#include "ui/ExampleFiles.h"
#include "ui/MainWindow.h"
#include "ui/OrientationMarker.h"
#include "ui/ProjectController.h"
#include "ui/ScatteringPanel.h"
#include "ui/SceneDocument.h"
#include "ui/TransferFunctionEditorModel.h"
#include "ui/ViewportWidget.h"
#include "ui/ViewportWindow.h"

namespace diaphane::ui {
namespace {

using test::compare;

constexpr int kW = 160, kH = 120;  // small: llvmpipe and the CPU reference are slow

class AppTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
        QSettings().clear();
        MainWindow::Options options;
        options.restoreLayout = false;
        // The colour head phantom (fast on llvmpipe); AppDemoTest starts as a user does.
        options.demoSize = demoSize_;
        window_ = std::make_unique<MainWindow>(options);
        window_->viewport()->setFixedSize(kW, kH);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
        ASSERT_TRUE(test::waitForViewport(viewport())) << window_->rendererStatus().toStdString();
    }
    ViewportWidget* viewport() const { return window_->viewport(); }
    SceneDocument* doc() const { return window_->document(); }
    std::unique_ptr<MainWindow> window_;
    int demoSize_ = 128;
};

// The application as started without arguments: on the shipped real CT.
class AppDemoTest : public AppTest {
protected:
    AppDemoTest() { demoSize_ = 0; }
};

TEST_F(AppDemoTest, StartsOnTheRealChestCtExample) {
    ASSERT_TRUE(test::waitFor([&] {
        return window_->windowTitle().contains(QStringLiteral("chest-ct (example)"));
    })) << window_->windowTitle().toStdString();
    EXPECT_FALSE(doc()->scene().volume->isColor());
    EXPECT_EQ(doc()->scene().volume->dims(), glm::ivec3(256, 256, 48));
    EXPECT_EQ(doc()->renderSettings().method, Method::TemplatesCached);
    EXPECT_TRUE(doc()->toneMapping().autoExposure);
    EXPECT_EQ(doc()->toneMapping().curve, ToneCurve::Aces);
    ASSERT_TRUE(test::waitForViewport(viewport(), 600000));
    EXPECT_TRUE(doc()->exposureMeasured()) << "a full frame measured the exposure";
    EXPECT_FALSE(window_->isWindowModified()) << "a measured exposure is not an edit";
    const QImage shown = test::viewportImage(viewport());
    EXPECT_GT(test::foregroundFraction(shown), 0.1) << "the chest is in view";

    // File > Save on the shipped example asks where to save, as Save As does, suggesting its
    // name elsewhere, and leaves the shipped file as it was; the next Save goes to the copy.
    ProjectController* projects = window_->projects();
    EXPECT_TRUE(projects->currentFile().isEmpty()) << "opened as untitled, from the example";
    const QString shipped = demoProject();
    QFile original(shipped);
    ASSERT_TRUE(original.open(QIODevice::ReadOnly));
    const QByteArray before = original.readAll();
    original.close();
    QTemporaryDir dir;
    const QString mine = dir.filePath(QStringLiteral("mine.diaphane"));
    QStringList suggestions;
    projects->setSaveAsPrompt([&](const QString& suggestion) {
        suggestions << suggestion;
        return mine;
    });
    window_->editorModel()->editMaterial(0, QStringLiteral("Change opacity"), 0,
                                         [](Material& m) { m.opacity *= 0.5f; });
    auto* save = window_->findChild<QAction*>(QStringLiteral("action.save"));
    ASSERT_TRUE(save);
    save->trigger();
    ASSERT_EQ(suggestions.size(), 1) << "Save asked where to save";
    EXPECT_EQ(QFileInfo(suggestions.front()).fileName(), QStringLiteral("chest-ct.diaphane"));
    EXPECT_NE(QFileInfo(suggestions.front()).absolutePath(), QFileInfo(shipped).absolutePath());
    ASSERT_TRUE(original.open(QIODevice::ReadOnly));
    EXPECT_EQ(original.readAll(), before) << "the shipped example is untouched";
    EXPECT_TRUE(QFileInfo::exists(mine));
    EXPECT_EQ(QFileInfo(projects->currentFile()), QFileInfo(mine));
    EXPECT_FALSE(window_->isWindowModified());
    window_->editorModel()->editMaterial(0, QStringLiteral("Change opacity"), 0,
                                         [](Material& m) { m.opacity *= 0.5f; });
    save->trigger();
    EXPECT_EQ(suggestions.size(), 1) << "saved to the copy without asking";
    EXPECT_FALSE(window_->isWindowModified());
}

TEST_F(AppTest, StartsOnTheDemoAndItsViewportShowsTheRenderersImage) {
    EXPECT_TRUE(window_->windowTitle().contains(QStringLiteral("Demo")))
        << window_->windowTitle().toStdString();
    EXPECT_EQ(doc()->renderSettings().method, Method::TemplatesCached);
    EXPECT_TRUE(doc()->scene().volume->isColor());
    // The light volume is prepared on the render worker, off the UI thread, so a hardware GPU
    // draws the demo; a software rasteriser (llvmpipe here) leaves it to the CPU reference. The
    // status bar says which renderer draws and why.
    const bool gpu = viewport()->backend() == ViewportWidget::Backend::Gpu;
    if (viewport()->softwareGl()) EXPECT_FALSE(gpu);
    EXPECT_TRUE(window_->rendererStatus().contains(gpu ? QStringLiteral("GPU ray caster")
                                                       : QStringLiteral("CPU reference")))
        << window_->rendererStatus().toStdString();
    EXPECT_TRUE(window_->frameStatus().contains(QStringLiteral("templates")))
        << window_->frameStatus().toStdString();

    const QImage shown = test::viewportImage(viewport());
    ASSERT_EQ(shown.size(), QSize(kW, kH));
    const double foreground = test::foregroundFraction(shown);
    EXPECT_GT(foreground, 0.2) << "the head fills much of the view";
    const QImage reference = test::rendererReference(*viewport(), *doc(), kW, kH);
    const test::ImageDiff d = compare(shown, reference);
    EXPECT_LE(d.maxChannel, 2) << "mean " << d.meanAbs;
    if (d.maxChannel > 2) test::saveForFailure(QStringLiteral("demo"), shown, reference);
}

TEST_F(AppTest, AnEditChangesTheImageRegeneratesOnlyThatMaterialAndUndoRestoresIt) {
    const QImage before = test::viewportImage(viewport());
    QSignalSpy templates(viewport(), &ViewportWidget::templatesUpdated);
    TransferFunctionEditorModel* model = window_->editorModel();
    const auto& mats = doc()->scene().materials;
    const int skin = int(
        std::find_if(mats.begin(), mats.end(), [](const Material& m) { return m.name == "skin"; }) -
        mats.begin());
    ASSERT_LT(skin, int(mats.size()));
    model->editMaterial(skin, QStringLiteral("Change opacity of skin"), 0,
                        [](Material& m) { m.opacity = 0.8f; });
    ASSERT_TRUE(test::waitForViewport(viewport()));
    ASSERT_GE(templates.count(), 1);
    const auto stats = templates.last().at(0).value<TemplateLibrary::UpdateStats>();
    EXPECT_EQ(stats.regenerated, std::vector<int>{skin}) << "exactly the edited material";
    EXPECT_FALSE(stats.reused.empty()) << "the others kept their templates";
    EXPECT_TRUE(window_->templateStatus().contains(QStringLiteral("1 regenerated")))
        << window_->templateStatus().toStdString();

    const QImage edited = test::viewportImage(viewport());
    const test::ImageDiff changed = compare(before, edited);
    EXPECT_GT(changed.meanAbs, 1.0) << "denser skin must show";
    EXPECT_GT(changed.fractionOver2, 0.1);
    EXPECT_LE(compare(edited, test::rendererReference(*viewport(), *doc(), kW, kH)).maxChannel, 2);

    window_->document()->undoStack()->undo();
    ASSERT_TRUE(test::waitForViewport(viewport()));
    const QImage undone = test::viewportImage(viewport());
    const test::ImageDiff back = compare(undone, before);
    EXPECT_EQ(back.maxChannel, 0) << "undo restores the previous image exactly";
    if (back.maxChannel) test::saveForFailure(QStringLiteral("undo"), undone, before);
}

TEST_F(AppTest, TheFileMenuSavesAndReopensProjectsAndAsksBeforeLosingChanges) {
    ProjectController* projects = window_->projects();
    ASSERT_NE(projects, nullptr);
    int asked = 0;
    ProjectController::SaveChoice answer = ProjectController::SaveChoice::Cancel;
    projects->setSavePrompt([&](const QString&) {
        ++asked;
        return answer;
    });
    // An edit marks the window modified; quitting asks, and Cancel keeps the window open.
    window_->editorModel()->editMaterial(0, QStringLiteral("Change opacity"), 0,
                                         [](Material& m) { m.opacity *= 0.5f; });
    EXPECT_TRUE(window_->isWindowModified());
    EXPECT_FALSE(window_->close());
    EXPECT_EQ(asked, 1);
    EXPECT_TRUE(window_->isVisible());
    const float edited = doc()->scene().materials[0].opacity;

    // Save, as File > Save As does once the name is chosen: the title names the file.
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("edited.diaphane"));
    ASSERT_TRUE(projects->saveTo(file));
    EXPECT_FALSE(window_->isWindowModified());
    EXPECT_TRUE(window_->windowTitle().contains(QStringLiteral("edited.diaphane")))
        << window_->windowTitle().toStdString();

    // Opening another project (the way the command line, drag and drop and Open Recent do)
    // replaces the scene; the saved one brings the edit back.
    QSignalSpy opened(projects, &ProjectController::opened);
    window_->openAny(
        QStringLiteral(DIAPHANE_SOURCE_DIR "/tests/project/data/head-templates.diaphane"));
    ASSERT_TRUE(test::waitFor([&] { return opened.count() == 1; }));
    EXPECT_EQ(asked, 1) << "nothing unsaved, nothing asked";
    EXPECT_TRUE(window_->windowTitle().contains(QStringLiteral("head-templates.diaphane")));
    EXPECT_NE(doc()->scene().materials[0].opacity, edited);
    window_->openAny(file);
    ASSERT_TRUE(test::waitFor([&] { return opened.count() == 2; }));
    EXPECT_EQ(doc()->scene().materials[0].opacity, edited);
    ASSERT_TRUE(test::waitForViewport(viewport()));

    // With changes, opening asks too; Discard goes on.
    window_->editorModel()->editMaterial(0, QStringLiteral("Change opacity"), 0,
                                         [](Material& m) { m.opacity = 0.9f; });
    answer = ProjectController::SaveChoice::Discard;
    window_->openAny(file);
    EXPECT_EQ(asked, 2);
    ASSERT_TRUE(test::waitFor([&] { return opened.count() == 3; }));
    EXPECT_EQ(doc()->scene().materials[0].opacity, edited);
    EXPECT_EQ(QFileInfo(projects->currentFile()), QFileInfo(file));
}

// Idle costs nothing: once the view is up to date (after the demo opened with templates-cached,
// after a Ctrl+drag of the light) no frame is rendered during 2 s of idle, on either backend.
// (The render worker used to refine a finished request again and again: the same frame ten
// times a second, both cores busy.)
TEST_F(AppTest, AnIdleViewRendersNothing) {
    for (ViewportWidget::GpuPolicy policy :
         {ViewportWidget::GpuPolicy::Never, ViewportWidget::GpuPolicy::Always}) {
        viewport()->setGpuPolicy(policy);
        ASSERT_TRUE(test::waitForViewport(viewport()));
        QSignalSpy frames(viewport(), &ViewportWidget::frameShown);
        QTest::qWait(2000);
        EXPECT_EQ(frames.count(), 0) << "frames while idle after opening";
        const QPoint c(kW / 2, kH / 2);
        QWidget* target = viewport();
        QWindow* surface = viewport()->surface();
        const bool gpu = viewport()->backend() == ViewportWidget::Backend::Gpu;
        if (gpu) {
            QTest::mousePress(surface, Qt::LeftButton, Qt::ControlModifier, c);
            for (int i = 1; i <= 5; ++i) {
                QTest::mouseMove(surface, c + QPoint(6 * i, -3 * i));
                QTest::qWait(20);
            }
            QTest::mouseRelease(surface, Qt::LeftButton, Qt::ControlModifier, c + QPoint(30, -15));
        } else {
            QTest::mousePress(target, Qt::LeftButton, Qt::ControlModifier, c);
            for (int i = 1; i <= 5; ++i) {
                QTest::mouseMove(target, c + QPoint(6 * i, -3 * i));
                QTest::qWait(20);
            }
            QTest::mouseRelease(target, Qt::LeftButton, Qt::ControlModifier, c + QPoint(30, -15));
        }
        ASSERT_TRUE(test::waitForViewport(viewport()));
        frames.clear();
        QTest::qWait(2000);
        EXPECT_EQ(frames.count(), 0)
            << "frames while idle after a light drag, " << (gpu ? "gpu" : "cpu");
    }
}

TEST_F(AppTest, ALightDragPreviewsPerSampleAndTheLightVolumeRefinesCoarseFirst) {
    viewport()->setGpuPolicy(ViewportWidget::GpuPolicy::Never);
    ASSERT_TRUE(test::waitForViewport(viewport()));
    QSignalSpy frames(viewport(), &ViewportWidget::frameShown);
    const glm::dvec3 before = doc()->scene().lighting.lights.at(0).direction;
    const QPoint c(kW / 2, kH / 2);
    QTest::mousePress(viewport(), Qt::LeftButton, Qt::ControlModifier, c);
    for (int i = 1; i <= 5; ++i) {
        QTest::mouseMove(viewport(), c + QPoint(6 * i, -3 * i));
        QTest::qWait(20);
    }
    QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::ControlModifier, c + QPoint(30, -15));
    EXPECT_GT(glm::length(doc()->scene().lighting.lights.at(0).direction - before), 1e-3);
    ASSERT_TRUE(test::waitForViewport(viewport()));
    bool sawPreview = false, previewsPerSample = true, sawCoarse = false;
    for (const auto& args : frames) {
        const RenderedFrame f = args.at(0).value<RenderedFrame>();
        if (f.preview) {
            sawPreview = true;
            previewsPerSample &= f.method == Method::Templates;
        } else if (f.refining) {
            sawCoarse |= f.method == Method::TemplatesCached;
        }
    }
    EXPECT_TRUE(sawPreview);
    EXPECT_TRUE(previewsPerSample) << "no light-volume rebuild per preview of a light drag";
    EXPECT_TRUE(sawCoarse) << "a frame from the coarse light volume before the fine one";
    EXPECT_FALSE(viewport()->lastFrame().refining);
    EXPECT_EQ(viewport()->lastFrame().method, Method::TemplatesCached);
    const QImage shown = test::viewportImage(viewport());
    EXPECT_LE(compare(shown, test::cpuReference(*doc(), kW, kH)).maxChannel, 2);
}

// Nothing heavy on the UI thread, on either backend: for every method, a light change and a
// material edit are prepared by the render worker; the UI thread generates no template and
// evaluates no light-volume cell (it only uploads, for the GPU). llvmpipe stands in for the GPU
// with --gpu (GpuPolicy::Always).
TEST_F(AppTest, TheUiThreadNeverComputesLightingOnEitherBackend) {
    for (ViewportWidget::GpuPolicy policy :
         {ViewportWidget::GpuPolicy::Never, ViewportWidget::GpuPolicy::Always}) {
        viewport()->setGpuPolicy(policy);
        for (const MethodInfo& m : methods()) {
            const work::Counts uiBefore = work::thisThread();
            const work::Counts allBefore = work::allThreads();
            RenderSettings s = doc()->renderSettings();
            s.method = m.method;
            s.lightVolume.downsample = 4;  // small: llvmpipe and the CPU are slow
            doc()->setRenderSettings(s, QStringLiteral("method"));
            // A progressive path trace converges for long; its first frames suffice here.
            auto settled = [&] {
                return m.rayCast ? test::waitForViewport(viewport()) : test::waitFor([&] {
                    return viewport()->lastFrame().method == m.method &&
                           viewport()->lastFrame().samplesPerPixel >= 4;
                });
            };
            ASSERT_TRUE(settled()) << m.name;
            Lighting lighting = doc()->scene().lighting;
            lighting.lights.at(0).direction =
                glm::normalize(lighting.lights.at(0).direction + glm::dvec3(0.3, 0.0, 0.1));
            doc()->setLighting(lighting, QStringLiteral("light"));
            ASSERT_TRUE(settled()) << m.name;
            window_->editorModel()->editMaterial(0, QStringLiteral("opacity"), 0,
                                                 [](Material& mat) { mat.opacity *= 0.9f; });
            ASSERT_TRUE(settled()) << m.name;
            const work::Counts ui = work::thisThread();
            const work::Counts all = work::allThreads();
            const char* backend =
                viewport()->backend() == ViewportWidget::Backend::Gpu ? "gpu" : "cpu";
            std::printf(
                "[ threads  ] %-16s %s: UI thread %llu templates, %llu cells; all threads "
                "%llu templates, %llu cells\n",
                std::string(m.name).c_str(), backend,
                (unsigned long long)(ui.templateGenerations - uiBefore.templateGenerations),
                (unsigned long long)(ui.lightVolumeCells - uiBefore.lightVolumeCells),
                (unsigned long long)(all.templateGenerations - allBefore.templateGenerations),
                (unsigned long long)(all.lightVolumeCells - allBefore.lightVolumeCells));
            EXPECT_EQ(ui.templateGenerations, uiBefore.templateGenerations) << m.name << backend;
            EXPECT_EQ(ui.lightVolumeCells, uiBefore.lightVolumeCells) << m.name << backend;
            EXPECT_EQ(ui.fluenceBuilds, uiBefore.fluenceBuilds) << m.name << backend;
            if (m.needsTemplates) {
                EXPECT_GT(all.templateGenerations, allBefore.templateGenerations) << m.name;
            }
            if (m.needsLightVolume) {
                EXPECT_GT(all.lightVolumeCells, allBefore.lightVolumeCells) << m.name;
            }
            if (m.needsFluence) {
                EXPECT_GT(all.fluenceBuilds, allBefore.fluenceBuilds) << m.name;
            }
            if (policy == ViewportWidget::GpuPolicy::Always && m.gpu) {
                EXPECT_EQ(viewport()->backend(), ViewportWidget::Backend::Gpu) << m.name;
            }
        }
    }
}

TEST_F(AppTest, StandardViewsTurnTheCameraAndTheMarker) {
    // Shortcuts go to the active window (there is no window manager under Xvfb to activate it).
    window_->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_2, Qt::ControlModifier);  // View > Posterior
    EXPECT_DOUBLE_EQ(doc()->scene().camera.azimuthDeg, 180.0);
    EXPECT_EQ(OrientationMarker::letterToward(doc()->scene().camera, {1, 0}), 'R');
    ASSERT_TRUE(test::waitForViewport(viewport()));
    const QImage back = test::viewportImage(viewport());
    QTest::keyClick(window_.get(), Qt::Key_0, Qt::ControlModifier);  // View > Reset
    EXPECT_DOUBLE_EQ(doc()->scene().camera.azimuthDeg, 0.0);
    ASSERT_TRUE(test::waitForViewport(viewport()));
    EXPECT_GT(compare(back, test::viewportImage(viewport())).meanAbs, 0.5)
        << "the face and the back of the head differ";
}

TEST_F(AppTest, DraggingInTheViewOrbitsWithPreviewsThenRefines) {
    const double azimuth = doc()->scene().camera.azimuthDeg;
    QSignalSpy frames(viewport(), &ViewportWidget::frameShown);
    // CPU frames are painted by the widget itself, so the mouse goes to it (over GPU frames the
    // native surface receives it and passes it on).
    viewport()->setGpuPolicy(ViewportWidget::GpuPolicy::Never);
    ASSERT_TRUE(test::waitForViewport(viewport()));
    const QPoint c(kW / 2, kH / 2);
    QTest::mousePress(viewport(), Qt::LeftButton, {}, c);
    for (int i = 1; i <= 5; ++i) {
        QTest::mouseMove(viewport(), c + QPoint(6 * i, 0));
        QTest::qWait(20);
    }
    QTest::mouseRelease(viewport(), Qt::LeftButton, {}, c + QPoint(30, 0));
    EXPECT_NEAR(doc()->scene().camera.azimuthDeg, azimuth - 30 * 0.4, 1e-9);
    ASSERT_TRUE(test::waitForViewport(viewport()));
    bool sawPreview = false, previewsCached = true;
    for (const auto& args : frames) {
        const RenderedFrame f = args.at(0).value<RenderedFrame>();
        sawPreview |= f.preview;
        if (f.preview) previewsCached &= f.method == Method::TemplatesCached;
    }
    EXPECT_TRUE(sawPreview) << "a preview while dragging";
    EXPECT_TRUE(previewsCached) << "camera-move previews read the light volume";
    EXPECT_FALSE(viewport()->lastFrame().preview) << "full quality when idle";
    EXPECT_EQ(viewport()->lastFrame().method, Method::TemplatesCached);
    EXPECT_EQ(viewport()->lastFrame().size, QSize(kW, kH));
    EXPECT_EQ(doc()->undoStack()->count(), 0) << "navigation is not an undoable edit";
}

// Issue 18: the still frame had about 58% of the view's pixels. It has every device pixel now, or
// the fraction the user picks in the scattering panel (a preference of the machine, kept).
TEST_F(AppTest, TheStillFrameHasEveryScreenPixelOrTheResolutionTheUserPicks) {
    viewport()->setGpuPolicy(ViewportWidget::GpuPolicy::Never);
    viewport()->setFixedSize(440, 330);  // 145200 pixels: more than the old 420 x 320 budget
    ASSERT_TRUE(test::waitForViewport(viewport()));
    const double dpr = viewport()->devicePixelRatioF();
    const QSize device(int(std::lround(440 * dpr)), int(std::lround(330 * dpr)));
    EXPECT_FALSE(viewport()->lastFrame().preview);
    EXPECT_EQ(viewport()->lastFrame().size, device);

    window_->activateWindow();  // no window manager here: keys go to the active window
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    QComboBox* box = window_->scatteringPanel()->viewResolutionBox();
    const int half = box->findData(0.5);
    ASSERT_GE(half, 0);
    box->setFocus();
    while (box->currentIndex() < half) QTest::keyClick(box, Qt::Key_Down);
    ASSERT_TRUE(test::waitForViewport(viewport()));
    EXPECT_EQ(viewport()->lastFrame().size, device / 2);
    EXPECT_EQ(QSettings().value("view/scale").toDouble(), 0.5);
    EXPECT_EQ(doc()->undoStack()->count(), 0) << "a view preference, not a scene edit";

    // The light-volume resolution is a scene setting: undoable, and the frame follows it.
    QComboBox* light = window_->scatteringPanel()->lightResolutionBox();
    ASSERT_TRUE(light->isEnabled()) << "the demo renders templates-cached";
    const int before = doc()->renderSettings().lightVolume.downsample;
    EXPECT_EQ(light->currentData().toInt(), before);
    light->setFocus();
    ASSERT_EQ(QApplication::focusWidget(), light);
    // Coarser where it can (cheap to build), else finer.
    QTest::keyClick(light, light->currentIndex() + 1 < light->count() ? Qt::Key_Down : Qt::Key_Up);
    const int picked = light->currentData().toInt();
    EXPECT_NE(picked, before);
    EXPECT_EQ(doc()->renderSettings().lightVolume.downsample, picked);
    EXPECT_EQ(doc()->undoStack()->count(), 1);
    ASSERT_TRUE(test::waitForViewport(viewport(), 300000));
    EXPECT_EQ(viewport()->lastFrame().lightVolumeDownsample, picked);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(doc()->renderSettings().lightVolume.downsample, before);
    EXPECT_EQ(light->currentData().toInt(), before) << "the box follows undo";
}

// Phong runs on the GPU ray caster in the viewport's own context; its image must match the same
// renderer's headless (EGL) image of the same scene.
TEST_F(AppTest, GpuViewportMatchesTheGpuRenderersOffscreenImage) {
    // On llvmpipe the application prefers the CPU reference (a software "GPU" frame would block
    // the window); --gpu, as here, uses the GPU renderer anyway.
    viewport()->setGpuPolicy(ViewportWidget::GpuPolicy::Always);
    RenderSettings s = doc()->renderSettings();
    s.method = Method::Phong;
    doc()->setRenderSettings(s, QStringLiteral("Phong"));
    ASSERT_TRUE(test::waitForViewport(viewport()));
    if (viewport()->backend() != ViewportWidget::Backend::Gpu) {
        GTEST_SKIP() << "the viewport has no GPU renderer: "
                     << viewport()->rendererDescription().toStdString();
    }
    EXPECT_TRUE(window_->rendererStatus().startsWith(QStringLiteral("GPU ray caster")));
    // Over GPU frames the mouse reaches the native surface, which hands it to the viewport.
    const double azimuth = doc()->scene().camera.azimuthDeg;
    QWindow* surface = viewport()->surface();
    QTest::mousePress(surface, Qt::LeftButton, {}, QPoint(kW / 2, kH / 2));
    QTest::mouseMove(surface, QPoint(kW / 2 + 20, kH / 2));
    QTest::mouseRelease(surface, Qt::LeftButton, {}, QPoint(kW / 2 + 20, kH / 2));
    EXPECT_NEAR(doc()->scene().camera.azimuthDeg, azimuth - 20 * 0.4, 1e-9);
    viewport()->showStandardView(StandardView::Anterior);
    ASSERT_TRUE(test::waitForViewport(viewport()));
    const QImage shown = test::viewportImage(viewport());
    std::string why;
    const QImage reference = test::gpuReference(*doc(), kW, kH, &why);
    if (reference.isNull()) GTEST_SKIP() << "no headless GPU context: " << why;
    EXPECT_GT(test::foregroundFraction(shown), 0.2);
    const test::ImageDiff d = compare(shown, reference);
    EXPECT_LE(d.maxChannel, 2) << "mean " << d.meanAbs;
    if (d.maxChannel > 2) test::saveForFailure(QStringLiteral("gpu"), shown, reference);
    // And the CPU reference agrees within the GPU renderer's own tolerance.
    EXPECT_LT(compare(shown, test::cpuReference(*doc(), kW, kH)).meanAbs, 2.0);
}

// With the lighting on the GPU (--gpu-lighting) the viewport's templates-cached frames read a
// light volume the GPU built in compute shaders: the worker prepares templates only, the status
// bar names the GPU stages, the image is the CPU-lit one within the GPU renderer's tolerance, a
// camera move builds nothing and a light change builds again.
TEST_F(AppTest, GpuLightingBuildsTheLightVolumeOnTheGpu) {
    viewport()->setGpuPolicy(ViewportWidget::GpuPolicy::Always);
    viewport()->setGpuLightingPolicy(ViewportWidget::GpuPolicy::Always);
    RenderSettings s = doc()->renderSettings();
    s.method = Method::TemplatesCached;
    s.lightVolume.downsample = 4;  // a few seconds on llvmpipe
    doc()->setRenderSettings(s, QStringLiteral("Templates, cached"));
    ASSERT_TRUE(test::waitForViewport(viewport(), 120000));
    if (viewport()->backend() != ViewportWidget::Backend::Gpu) {
        GTEST_SKIP() << "the viewport has no GPU renderer: "
                     << viewport()->rendererDescription().toStdString();
    }
    ASSERT_TRUE(viewport()->lightingOnGpu());
    const QString status = window_->frameStatus();
    EXPECT_TRUE(status.contains(QStringLiteral("light volume built on the GPU: sweep")))
        << status.toStdString();
    const QImage lit = test::viewportImage(viewport());
    EXPECT_GT(test::foregroundFraction(lit), 0.2);
    std::string why;
    const QImage reference = test::gpuReference(*doc(), kW, kH, &why);  // the CPU's light volume
    if (reference.isNull()) GTEST_SKIP() << "no headless GPU context: " << why;
    const test::ImageDiff d = compare(lit, reference);
    EXPECT_LE(d.maxChannel, 3) << "mean " << d.meanAbs;
    EXPECT_LT(d.meanAbs, 0.5);
    if (d.maxChannel > 3) test::saveForFailure(QStringLiteral("gpu-lighting"), lit, reference);

    // A camera move draws from what the GPU has; a light change builds it again.
    const int builds = viewport()->gpuLightVolumeBuilds();
    EXPECT_GE(builds, 1);
    viewport()->showStandardView(StandardView::Left);
    ASSERT_TRUE(test::waitForViewport(viewport(), 120000));
    EXPECT_EQ(viewport()->gpuLightVolumeBuilds(), builds) << "a camera move builds nothing";
    Lighting lighting = doc()->scene().lighting;
    lighting.lights.at(0).direction =
        glm::normalize(lighting.lights.at(0).direction + glm::dvec3(0.6, -0.2, 0.3));
    doc()->setLighting(lighting, QStringLiteral("Light"));
    ASSERT_TRUE(test::waitForViewport(viewport(), 120000));
    EXPECT_EQ(viewport()->gpuLightVolumeBuilds(), builds + 1);
    const QImage relit = test::viewportImage(viewport());
    EXPECT_GT(compare(relit, lit).meanAbs, 0.5) << "the new light shows";
    const QImage relitReference = test::gpuReference(*doc(), kW, kH, &why);
    EXPECT_LE(compare(relit, relitReference).maxChannel, 3);
    if (!qgetenv("DIAPHANE_SCREENSHOT_DIR").isEmpty()) {
        test::screenshot(QStringLiteral("20-gpu-lighting-status"));
    }
}

TEST_F(AppTest, CropAndClipCutTheVolumeInTheView) {
    const QImage whole = test::viewportImage(viewport());
    Clipping c;
    c.cropEnabled = true;
    glm::dvec3 lo, hi;
    doc()->scene().worldBounds(lo, hi);
    c.cropMin = lo;
    c.cropMax = hi;
    c.cropMax.x = 0.5 * (lo.x + hi.x);  // keep the patient's right half: the left of the view
    doc()->setClipping(c, QStringLiteral("Crop"));
    ASSERT_TRUE(test::waitForViewport(viewport()));
    const QImage cropped = test::viewportImage(viewport());
    const QImage right = cropped.copy(kW / 2 + 8, 0, kW / 2 - 8, kH);
    const QImage left = cropped.copy(0, 0, kW / 2 - 8, kH);
    EXPECT_LT(test::foregroundFraction(right), 0.02) << "the patient's left half is gone";
    EXPECT_GT(test::foregroundFraction(left), 0.2);
    EXPECT_LE(compare(cropped, test::rendererReference(*viewport(), *doc(), kW, kH)).maxChannel, 2);
    doc()->undoStack()->undo();
    ASSERT_TRUE(test::waitForViewport(viewport()));
    EXPECT_EQ(compare(test::viewportImage(viewport()), whole).maxChannel, 0);
}

TEST(AppLayout, TheWindowLayoutPersists) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    QSettings().clear();
    MainWindow::Options phantom;  // the layout, not the demo's load, is under test
    phantom.demoSize = 32;
    {
        MainWindow window(phantom);
        window.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
        auto* data = window.findChild<QDockWidget*>(QStringLiteral("dock.data"));
        ASSERT_TRUE(data);
        data->hide();
        window.close();
    }
    MainWindow restored(phantom);
    restored.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&restored));
    EXPECT_FALSE(restored.findChild<QDockWidget*>(QStringLiteral("dock.data"))->isVisible());
    EXPECT_TRUE(restored.findChild<QDockWidget*>(QStringLiteral("dock.materials"))->isVisible());
    QSettings().clear();
}

}  // namespace
}  // namespace diaphane::ui
