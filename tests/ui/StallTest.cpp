// The longest UI-thread stall while the user drags an opacity point on the demo with the mouse:
// the event loop must keep serving (templates and frames are made on the render thread), and
// the viewport must keep showing previews of the edit while the drag runs.

#include <gtest/gtest.h>

#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <cstdio>

#include "UiTestSupport.h"
#include "ui/EventLoopLatencyProbe.h"
#include "ui/MainWindow.h"
#include "ui/SceneDocument.h"
#include "ui/TransferFunctionEditorModel.h"
#include "ui/TransferFunctionPanel.h"
#include "ui/TransferFunctionWidget.h"
#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

TEST(UiStall, DraggingAnOpacityPointOnTheDemoNeverBlocksTheEventLoop) {
    if (!test::haveDisplay()) GTEST_SKIP() << "no X display: run under xvfb-run -a";
    QSettings().clear();
    MainWindow::Options options;
    options.restoreLayout = false;
    MainWindow window(options);  // the real window size: a full-size viewport
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ASSERT_TRUE(test::waitForViewport(window.viewport()));

    TransferFunctionWidget* canvas = window.transferFunctionPanel()->canvas();
    TransferFunctionEditorModel* model = window.editorModel();
    const int index = model->addOpacityPoint(120.0, 0.8);
    ASSERT_TRUE(test::waitForViewport(window.viewport()));
    const auto& tf = window.document()->scene().transferFunction;
    const QPoint start = canvas->curvePixel(120.0, 0.8).toPoint();

    QSignalSpy frames(window.viewport(), &ViewportWidget::frameShown);
    EventLoopLatencyProbe probe;
    probe.start();
    QTest::mousePress(canvas, Qt::LeftButton, {}, start);
    // Three seconds of a hand moving the point up and down at 60 events per second.
    const int moves = 180;
    for (int i = 1; i <= moves; ++i) {
        const QPoint p =
            start + QPoint(int(20 * std::sin(i * 0.05)),
                           int(canvas->curveRect().height() * 0.35 * std::sin(i * 0.11)));
        QMouseEvent move(QEvent::MouseMove, QPointF(p), canvas->mapToGlobal(QPointF(p)),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(canvas, &move);
        QTest::qWait(16);
    }
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, start);
    const int framesDuringDrag = int(frames.count());
    ASSERT_TRUE(test::waitForViewport(window.viewport()));
    probe.stop();

    std::printf(
        "[ UI stall ] longest %.1f ms, %d gaps over %.0f ms; %d frames shown while "
        "dragging (%d moves), viewport %dx%d, full frame %dx%d in %.0f ms\n",
        probe.longestStallMs(), probe.stutterCount(), EventLoopLatencyProbe::kStutterMs,
        framesDuringDrag, moves, window.viewport()->width(), window.viewport()->height(),
        window.viewport()->lastFrame().size.width(), window.viewport()->lastFrame().size.height(),
        window.viewport()->lastFrame().renderMs);
    ::testing::Test::RecordProperty("longest_stall_ms", int(std::lround(probe.longestStallMs())));
    // The drag was one undo step that moved the point.
    EXPECT_EQ(window.document()->undoStack()->undoText(), QStringLiteral("Move opacity point"));
    EXPECT_NE(tf.opacityPoints()[std::size_t(index)].opacity, 0.8f);
    EXPECT_GE(framesDuringDrag, 3) << "the viewport kept updating while the point moved";
    // A full-quality frame takes seconds on the CPU; rendering it on the UI thread would stall
    // for that long. A stall of a quarter of that means the loop was never held by a render.
    EXPECT_LT(probe.longestStallMs(), 0.25 * window.viewport()->lastFrame().renderMs + 50.0);
}

}  // namespace
}  // namespace diaphane::ui
