#include "ui/OpenController.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>

#include "ui/CameraController.h"
#include "ui/DemoScene.h"
#include "ui/RecentFiles.h"
#include "ui/SceneDocument.h"
#include "ui/SeriesChooserDialog.h"
#include "ui/SpacingDialog.h"
#include "ui/VolumeLoadJob.h"

namespace diaphane::ui {

OpenController::OpenController(SceneDocument* document, QWidget* dialogParent)
    : QObject(dialogParent), document_(document), parent_(dialogParent) {}

OpenController::~OpenController() { delete job_; }

void OpenController::openDicomFolderDialog() {
    const QString dir = QFileDialog::getExistingDirectory(parent_, tr("Open DICOM folder"),
                                                          RecentFiles::lastFolder());
    if (!dir.isEmpty()) openPath(dir, io::VolumeFormat::Dicom);
}

void OpenController::openFileDialog() {
    const QString file =
        QFileDialog::getOpenFileName(parent_, tr("Open volume"), RecentFiles::lastFolder(),
                                     tr("Volumes (*.nrrd *.nhdr *.mha *.mhd *.nii *.nii.gz *.hdr "
                                        "*.mgh *.mgz *.dcm *.DCM *.ima *.h5 "
                                        "*.xml);;All files (*)"));
    if (!file.isEmpty()) openPath(file);
}

void OpenController::openSliceStackDialog() {
    const QString dir = QFileDialog::getExistingDirectory(
        parent_, tr("Open colour slice stack (a folder of images)"), RecentFiles::lastFolder());
    if (dir.isEmpty()) return;
    SpacingDialog dialog(dir, parent_);
    if (dialog.exec() != QDialog::Accepted) return;
    openPath(dir, io::VolumeFormat::SliceStack, dialog.spacing(), dialog.options());
}

void OpenController::openLabelVolumeDialog() {
    if (!current_.volume) {
        showError(tr("Label volume"),
                  tr("a label volume classifies a loaded volume; open the data it belongs to "
                     "first (the demo phantom has no source grid)"));
        return;
    }
    const QString file =
        QFileDialog::getOpenFileName(parent_, tr("Open label volume"), RecentFiles::lastFolder(),
                                     tr("Label maps (*.nrrd *.nhdr *.mha *.mhd *.nii *.nii.gz "
                                        "*.hdr *.mgh *.mgz);;All files (*)"));
    if (!file.isEmpty()) openLabelVolume(file);
}

void OpenController::openDemo() {
    if (busy()) return;
    DemoScene demo = makeDemoScene();
    current_ = {};
    origin_ = {};
    document_->replaceScene(std::move(demo.scene), demo.settings, demo.info);
    emit loaded(QString());
}

void OpenController::openPath(const QString& path, io::VolumeFormat format,
                              std::optional<glm::dvec3> spacing,
                              const io::SliceStackOptions& stack) {
    if (busy()) return;
    io::LoadRequest request;
    request.path = path.toStdString();
    request.format = format;
    request.spacing = spacing;
    request.stack = stack;
    path_ = path;
    loading_ = {};
    startScan(std::move(request));
}

void OpenController::openRetrieved(const QString& folder,
                                   const ProjectDataSource::PacsOrigin& origin) {
    if (busy()) return;
    io::LoadRequest request;
    request.path = folder.toStdString();
    request.format = io::VolumeFormat::Dicom;
    request.seriesId = origin.seriesUid;
    path_ = folder;
    loading_ = origin;
    startLoad(std::move(request));
}

void OpenController::openLabelVolume(const QString& path) {
    if (busy()) return;
    io::LoadRequest request;
    request.path = path.toStdString();
    path_ = path;
    run(VolumeLoadJob::labels(request, current_, document_->info(), document_->renderSettings(),
                              this),
        tr("Reading labels %1").arg(QFileInfo(path).fileName()), &OpenController::labelsFinished);
}

void OpenController::run(VolumeLoadJob* job, const QString& what, void (OpenController::*done)()) {
    job_ = job;
    emit busyChanged(true);
    if (!progress_) {
        progress_ = new QProgressDialog(parent_);
        progress_->setWindowModality(Qt::WindowModal);
        progress_->setRange(0, 1000);
        progress_->setMinimumDuration(400);  // quick loads do not flash a dialog
        progress_->setAutoReset(false);
        progress_->setAutoClose(false);
        connect(progress_, &QProgressDialog::canceled, this, [this] {
            if (job_) job_->cancel();
        });
    }
    progress_->setWindowTitle(tr("Opening"));
    progress_->setLabelText(what);
    progress_->setValue(0);
    connect(job, &VolumeLoadJob::progress, this, [this, what](double f, const QString& stage) {
        if (!progress_) return;
        progress_->setLabelText(stage.isEmpty() ? what : QStringLiteral("%1\n%2").arg(what, stage));
        progress_->setValue(int(f * 1000));
    });
    connect(job, &VolumeLoadJob::finished, this, done);
}

void OpenController::startScan(io::LoadRequest request) {
    request_ = request;
    run(VolumeLoadJob::scan(std::move(request), this),
        tr("Looking at %1").arg(QFileInfo(path_).fileName()), &OpenController::scanFinished);
}

void OpenController::scanFinished() {
    const VolumeLoadJob::Result r = job_->result();
    endJob();
    if (r.cancelled) return;
    if (!r.ok) {
        showError(r.subject, r.reason);
        return;
    }
    io::LoadRequest request = request_;
    std::size_t chosen = 0;
    if (r.series.size() > 1) {
        SeriesChooserDialog chooser(r.series, path_, parent_);
        if (chooser.exec() != QDialog::Accepted || chooser.chosenIndex() < 0) return;
        chosen = std::size_t(chooser.chosenIndex());
        request.seriesId = r.series[chosen].id;
    }
    if (!r.series.empty() && r.series[chosen].resamplable && !request.resampleIrregularSpacing) {
        askToResample(r.series[chosen], std::move(request));
        return;
    }
    startLoad(std::move(request));
}

void OpenController::askToResample(const io::SeriesInfo& series, io::LoadRequest request) {
    const QString name =
        QFileInfo(path_).fileName().isEmpty() ? path_ : QFileInfo(path_).fileName();
    QString why = QString::fromStdString(series.problem).trimmed();
    // The loader's hint for the command line; the question itself offers it here.
    const qsizetype hint = why.indexOf(QStringLiteral(" (allow resampling"));
    if (hint > 0) why.truncate(hint);
    if (why.endsWith(QLatin1Char('.'))) why.chop(1);
    if (resampleQuestion_) resampleQuestion_->close();
    resampleQuestion_ = new QMessageBox(QMessageBox::Question, tr("Resample %1?").arg(name),
                                        tr("%1 does not load as it is: %2.").arg(name, why),
                                        QMessageBox::NoButton, parent_);
    resampleQuestion_->setInformativeText(
        tr("Diaphane can resample the series onto evenly spaced slices, interpolating linearly "
           "between the neighbouring slices where one is missing, damaged or off the grid. "
           "Interpolated slices are estimates, not measurements; the data panel lists them."));
    resampleQuestion_->setDetailedText(tr("Folder: %1\nSeries: %2\nReason: %3")
                                           .arg(path_, QString::fromStdString(series.description),
                                                QString::fromStdString(series.problem)));
    QPushButton* resample =
        resampleQuestion_->addButton(tr("Resample and open"), QMessageBox::AcceptRole);
    resampleQuestion_->addButton(QMessageBox::Cancel);
    resampleQuestion_->setDefaultButton(resample);
    resampleQuestion_->setAttribute(Qt::WA_DeleteOnClose);
    resampleQuestion_->setWindowModality(Qt::WindowModal);
    connect(resampleQuestion_, &QMessageBox::buttonClicked, this,
            [this, resample, request](QAbstractButton* clicked) mutable {
                if (clicked != resample || busy()) return;
                request.resampleIrregularSpacing = true;
                startLoad(std::move(request));
            });
    resampleQuestion_->open();
}

void OpenController::startLoad(io::LoadRequest request) {
    request_ = request;
    run(VolumeLoadJob::load(std::move(request), document_->renderSettings(), this),
        tr("Loading %1").arg(QFileInfo(path_).fileName()), &OpenController::finishLoad);
}

void OpenController::finishLoad() {
    VolumeLoadJob::Result r = job_->result();
    endJob();
    if (r.cancelled) return;
    if (!r.ok) {
        showError(r.subject, r.reason);
        return;
    }
    current_ = r.loaded;
    currentRequest_ = request_;
    currentRequest_.progress = nullptr;
    origin_ = loading_;
    if (!origin_.empty()) {
        // A cache folder is named by the series UID: say whose series it is and where from.
        const VolumeInfo& info = r.scene.info;
        const QString who = info.patient.trimmed().isEmpty()
                                ? QString::fromStdString(origin_.seriesUid)
                                : info.patient.trimmed();
        r.scene.info.title =
            tr("%1%2 from %3")
                .arg(who, info.series.isEmpty() ? QString() : QStringLiteral(" - ") + info.series,
                     QString::fromStdString(origin_.server));
    }
    document_->replaceScene(std::move(r.scene.scene), r.scene.settings, r.scene.info);
    RecentFiles::add(path_);
    emit loaded(path_);
}

void OpenController::labelsFinished() {
    VolumeLoadJob::Result r = job_->result();
    endJob();
    if (r.cancelled) return;
    if (!r.ok) {
        showError(r.subject, r.reason);
        return;
    }
    // The labels lie on the data's grid: turned as the user turned the data's axes.
    const VolumeAxes axes = document_->volumeAxes();
    document_->replaceScene(std::move(r.scene.scene), r.scene.settings, r.scene.info, axes);
    if (!axes.isIdentity()) document_->setCamera(CameraController::reset(document_->scene()));
    emit loaded(path_);
}

void OpenController::endJob() {
    if (progress_) {
        progress_->reset();
        progress_->hide();  // autoClose is off (a cancel must not close it early)
    }
    if (job_) job_->deleteLater();
    job_ = nullptr;
    emit busyChanged(false);
}

void OpenController::showError(const QString& subject, const QString& reason) {
    const QString name =
        QFileInfo(subject).fileName().isEmpty() ? subject : QFileInfo(subject).fileName();
    QString why = reason.trimmed();
    if (why.endsWith(QLatin1Char('.'))) why.chop(1);
    const QString message = tr("Could not open %1: %2.").arg(name, why);
    if (error_) error_->close();
    error_ = new QMessageBox(QMessageBox::Critical, tr("Could not open %1").arg(name), message,
                             QMessageBox::Ok, parent_);
    error_->setInformativeText(tr("The current data is still open."));
    error_->setDetailedText(tr("File: %1\nReason: %2").arg(subject, reason));
    error_->setAttribute(Qt::WA_DeleteOnClose);
    error_->setWindowModality(Qt::WindowModal);
    error_->open();
    emit failed(subject, message);
}

}  // namespace diaphane::ui
