#pragma once
// The status bar's progress of the viewport's long work (a light-volume build, a fluence solve):
// after a second of work, "Building the light volume" with a bar and a Cancel button, the words
// the CLI prints on stderr. Cancel stops the work; the view keeps its last (or coarse) image and
// the status bar says so; the next edit starts the work again. Work under a second shows
// nothing, as in the CLI.

#include <QElapsedTimer>
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;
class QStatusBar;

namespace diaphane::ui {

class ViewportWidget;

class WorkProgressWidget : public QWidget {
    Q_OBJECT
public:
    /// Work shorter than this shows no progress.
    static constexpr int kQuietMs = 1000;

    /// Adds itself to statusBar (hidden until work runs long) and follows viewport's work.
    WorkProgressWidget(ViewportWidget* viewport, QStatusBar* statusBar);

    QProgressBar* bar() const { return bar_; }
    QPushButton* cancelButton() const { return cancel_; }

private:
    void progress(double fraction);
    void ended(bool cancelled);

    ViewportWidget* viewport_;
    QStatusBar* statusBar_;
    QLabel* label_;
    QProgressBar* bar_;
    QPushButton* cancel_;
    QElapsedTimer clock_;  ///< since the work's first progress (invalid: no work running)
};

}  // namespace diaphane::ui
