#pragma once
// File > Export Screenshot and File > Export Movie: the dialogs, then the work on a worker
// thread behind a progress dialog with Cancel. Frames are rendered offscreen by the CPU
// reference (exporting::cpuFrameRenderer) at full quality, so an export is what
// `diaphane-cli render/movie --project` writes for the same project; the files are written
// under a temporary name and renamed when complete, so Cancel or a failure leaves nothing
// under the chosen name.

#include <QFutureWatcher>
#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QProgressDialog>
#include <QSize>
#include <atomic>
#include <functional>
#include <memory>

#include "ui/ExportOptions.h"

class QWidget;

namespace diaphane::ui {

class SceneDocument;

class ExportController : public QObject {
    Q_OBJECT
public:
    /// view: its size is the screenshot's default size and its camera the movie's keys' source.
    ExportController(SceneDocument* document, QWidget* view, QWidget* dialogParent);
    ~ExportController() override;

    /// Starts an export of the document as it is now; finished() follows. False when one is
    /// already running.
    bool exportScreenshot(const ScreenshotOptions& options);
    bool exportMovie(const MovieOptions& options);

    bool busy() const { return watcher_ != nullptr; }
    void cancel();
    QProgressDialog* progressDialog() const { return progress_; }
    QMessageBox* errorDialog() const { return error_; }
    /// The view's size in device pixels.
    QSize viewSize() const;

public slots:
    void screenshotDialog();
    void movieDialog();

signals:
    /// ok: written; cancelled: stopped by the user, nothing written; else message says why.
    void finished(bool ok, bool cancelled, const QString& file, const QString& message);

private:
    struct Outcome {
        bool ok = false;
        bool cancelled = false;
        QString message;
    };
    void run(const QString& title, const QString& file, int steps,
             std::function<Outcome(std::function<bool(int)> progress)> work);
    void done();

    SceneDocument* document_;
    QWidget* view_;
    QWidget* parent_;
    QFutureWatcher<Outcome>* watcher_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancelled_;
    QString file_;
    QPointer<QProgressDialog> progress_;
    QPointer<QMessageBox> error_;
    ScreenshotOptions lastScreenshot_;
    MovieOptions lastMovie_;
    bool haveLastMovie_ = false;
};

}  // namespace diaphane::ui
