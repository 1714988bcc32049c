#include "ui/ExportController.h"

#include <QFileInfo>
#include <QWidget>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/Error.h"
#include "export/CameraPath.h"
#include "export/MovieExporter.h"
#include "export/Screenshot.h"
#include "ui/MovieDialog.h"
#include "ui/SceneDocument.h"
#include "ui/ScreenshotDialog.h"

namespace diaphane::ui {
namespace {

// Thrown out of a screenshot's render when the user cancelled meanwhile: nothing is written.
struct Cancelled {};

}  // namespace

ExportController::ExportController(SceneDocument* document, QWidget* view, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), view_(view), parent_(dialogParent) {}

ExportController::~ExportController() {
    if (watcher_) {
        cancel();
        watcher_->waitForFinished();
    }
}

QSize ExportController::viewSize() const {
    if (!view_) return QSize(1280, 720);
    const qreal ratio = view_->devicePixelRatioF();
    return QSize(std::max(1, int(std::lround(view_->width() * ratio))),
                 std::max(1, int(std::lround(view_->height() * ratio))));
}

void ExportController::cancel() {
    if (cancelled_) cancelled_->store(true);
}

void ExportController::screenshotDialog() {
    if (busy()) return;
    ScreenshotDialog dialog(viewSize(), parent_);
    if (!lastScreenshot_.file.isEmpty()) {
        ScreenshotOptions o = lastScreenshot_;
        o.width = o.height = 0;  // the view's size unless chosen again
        dialog.setOptions(o);
    }
    if (dialog.exec() != QDialog::Accepted) return;
    lastScreenshot_ = dialog.options();
    exportScreenshot(lastScreenshot_);
}

void ExportController::movieDialog() {
    if (busy()) return;
    MovieDialog dialog(
        viewSize(), [this] { return document_->scene().camera; }, parent_);
    if (haveLastMovie_) dialog.setOptions(lastMovie_);
    if (dialog.exec() != QDialog::Accepted) return;
    lastMovie_ = dialog.options();
    haveLastMovie_ = true;
    exportMovie(lastMovie_);
}

bool ExportController::exportScreenshot(const ScreenshotOptions& options) {
    if (busy()) return false;
    // Copies: the document may change while the worker renders.
    const Scene scene = document_->scene();
    const RenderSettings settings = document_->renderSettings();
    ToneMapping tone = document_->toneMapping();
    tone.transparentBackground = options.transparentBackground;
    const std::string file = options.file.toStdString();
    const int w = options.width, h = options.height;
    ScreenshotDialog::rememberFolder(options.file);
    run(tr("Exporting screenshot"), options.file, 0,
        [scene, settings, tone, file, w, h, this](const std::function<bool(int)>& progress) {
            Outcome out;
            // The render cannot be interrupted; a cancel during it writes nothing.
            const exporting::FrameRenderer render = exporting::cpuFrameRenderer(scene, settings);
            const exporting::FrameRenderer checked = [&](const Camera& c, int width, int height) {
                Image image = render(c, width, height);
                if (!progress(1)) throw Cancelled{};
                return image;
            };
            try {
                exporting::writeScreenshot(checked, scene.camera, w, h, tone, file);
                out.ok = true;
            } catch (const Cancelled&) {
                out.cancelled = true;
            } catch (const Error& e) {
                out.message = QString::fromStdString(e.what());
            } catch (const std::bad_alloc&) {
                out.message = tr("not enough memory for a %1 x %2 image").arg(w).arg(h);
            }
            return out;
        });
    return true;
}

bool ExportController::exportMovie(const MovieOptions& options) {
    if (busy()) return false;
    const Scene scene = document_->scene();
    const RenderSettings settings = document_->renderSettings();
    const ToneMapping tone = document_->toneMapping();
    exporting::MovieSettings movie;
    movie.format = options.format;
    movie.out = options.out.toStdString();
    movie.width = options.width;
    movie.height = options.height;
    movie.fps = options.fps;
    std::optional<exporting::CameraPath> path;
    try {
        if (options.path == MovieOptions::Path::Turntable) {
            path = exporting::CameraPath::turntable(scene.camera, options.durationSec,
                                                    options.azimuthSweepDeg,
                                                    options.elevationSwingDeg);
        } else {
            if (options.keys.size() < 2) throw Error(movie.out, "a movie needs two keyframes");
            // Keys evenly over the duration: the path ends on the last key.
            std::vector<exporting::CameraKey> keys;
            for (std::size_t i = 0; i < options.keys.size(); ++i) {
                keys.push_back({options.durationSec * double(i) / double(options.keys.size() - 1),
                                options.keys[i]});
            }
            path = exporting::CameraPath::keyframes(std::move(keys));
        }
    } catch (const Error& e) {
        error_ = new QMessageBox(QMessageBox::Warning, tr("Export movie"),
                                 QString::fromStdString(e.what()), QMessageBox::Ok, parent_);
        error_->setAttribute(Qt::WA_DeleteOnClose);
        error_->open();
        emit finished(false, false, options.out, QString::fromStdString(e.what()));
        return false;
    }
    MovieDialog::rememberFolder(options.out);
    const int frames = exporting::frameCount(*path, movie);
    run(tr("Exporting movie"), options.out, frames,
        [scene, settings, tone, movie, p = *path, this](const std::function<bool(int)>& progress) {
            Outcome out;
            try {
                const exporting::MovieResult r =
                    exporting::exportMovie(p, movie, exporting::cpuFrameRenderer(scene, settings),
                                           tone, [&](int done, int) { return progress(done); });
                out.ok = r == exporting::MovieResult::Written;
                out.cancelled = !out.ok;
            } catch (const Error& e) {
                out.message = QString::fromStdString(e.what());
            } catch (const std::bad_alloc&) {
                out.message = tr("not enough memory");
            }
            return out;
        });
    return true;
}

void ExportController::run(const QString& title, const QString& file, int steps,
                           std::function<Outcome(std::function<bool(int)>)> work) {
    file_ = file;
    cancelled_ = std::make_shared<std::atomic<bool>>(false);
    if (!progress_) {
        progress_ = new QProgressDialog(parent_);
        progress_->setWindowModality(Qt::WindowModal);
        progress_->setMinimumDuration(300);
        progress_->setAutoReset(false);
        progress_->setAutoClose(false);
        connect(progress_, &QProgressDialog::canceled, this, &ExportController::cancel);
    }
    progress_->setWindowTitle(title);
    progress_->setLabelText(
        steps > 0 ? tr("Rendering %1 frames of %2").arg(steps).arg(QFileInfo(file).fileName())
                  : tr("Rendering %1").arg(QFileInfo(file).fileName()));
    progress_->setRange(0, steps);  // 0..0: busy, for a single render
    progress_->setValue(0);
    watcher_ = new QFutureWatcher<Outcome>(this);
    connect(watcher_, &QFutureWatcher<Outcome>::finished, this, &ExportController::done);
    auto cancelled = cancelled_;
    QPointer<QProgressDialog> dialog = progress_;
    watcher_->setFuture(QtConcurrent::run([work, cancelled, dialog, this] {
        return work([cancelled, dialog, this](int done) {
            QMetaObject::invokeMethod(
                this,
                [dialog, done] {
                    if (dialog && dialog->maximum() > 0) dialog->setValue(done);
                },
                Qt::QueuedConnection);
            return !cancelled->load();
        });
    }));
}

void ExportController::done() {
    const Outcome r = watcher_->result();
    watcher_->deleteLater();
    watcher_ = nullptr;
    if (progress_) {
        progress_->reset();
        progress_->hide();  // autoClose is off (a cancel must not close it early)
    }
    if (!r.ok && !r.cancelled) {
        if (error_) error_->close();
        error_ = new QMessageBox(QMessageBox::Critical, tr("Export failed"),
                                 tr("Could not export %1.").arg(QFileInfo(file_).fileName()),
                                 QMessageBox::Ok, parent_);
        error_->setInformativeText(r.message);
        error_->setAttribute(Qt::WA_DeleteOnClose);
        error_->setWindowModality(Qt::WindowModal);
        error_->open();
    }
    emit finished(r.ok, r.cancelled, file_, r.message);
}

}  // namespace diaphane::ui
