#include "ui/ProjectController.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/ProjectScene.h"
#include "export/ProjectVolume.h"
#include "io/LabelMapDetection.h"
#include "io/LoadCancelled.h"
#include "io/SceneBuilder.h"
#include "io/VolumeFormat.h"
#include "ui/ExampleFiles.h"
#include "ui/OpenController.h"
#include "ui/SceneDocument.h"
#include "ui/SceneFromVolume.h"

namespace diaphane::ui {
namespace {

constexpr const char* kFolderKey = "projects/lastFolder";

QString q(const std::string& s) { return QString::fromStdString(s); }

QString projectFolder() {
    const QString folder = QSettings().value(kFolderKey).toString();
    return !folder.isEmpty() && QFileInfo(folder).isDir() ? folder : QDir::homePath();
}

void rememberFolder(const QString& file) {
    QSettings().setValue(kFolderKey, QFileInfo(file).absolutePath());
}

QString withExtension(QString file) {
    const QString ext =
        QString::fromUtf8(Project::kExtension.data(), int(Project::kExtension.size()));
    if (!file.endsWith(ext, Qt::CaseInsensitive)) file += ext;
    return file;
}

// The demo and every built-in phantom: its options from the volume itself (makePhantom puts
// `size` voxels along the largest axis).
ProjectDataSource phantomSource(const Scene& scene) {
    ProjectDataSource d;
    d.kind = ProjectDataSource::Kind::Phantom;
    d.phantom = "head";
    if (scene.volume) {
        const glm::ivec3 dims = scene.volume->dims();
        d.phantomSize = std::max({dims.x, dims.y, dims.z});
        d.phantomColor = scene.volume->isColor();
    }
    return d;
}

// The anatomical letters of a slice stack's axes, read back from its direction matrix (the
// loader built it from them); "LPS" when the axes are not along the patient's.
std::string axisCodes(const glm::dmat3& direction) {
    static const char kPlus[3] = {'L', 'P', 'S'}, kMinus[3] = {'R', 'A', 'I'};
    std::string codes;
    for (int c = 0; c < 3; ++c) {
        int axis = -1;
        for (int a = 0; a < 3; ++a) {
            if (std::abs(std::abs(direction[c][a]) - 1.0) < 1e-9) axis = a;
        }
        if (axis < 0) return "LPS";
        codes += direction[c][axis] > 0 ? kPlus[axis] : kMinus[axis];
    }
    return codes;
}

}  // namespace

ProjectController::ProjectController(SceneDocument* document, OpenController* opener,
                                     QWidget* dialogParent)
    : QObject(dialogParent), document_(document), opener_(opener), parent_(dialogParent) {
    data_ = phantomSource(document_->scene());
    if (opener_) connect(opener_, &OpenController::loaded, this, &ProjectController::dataOpened);
}

ProjectController::~ProjectController() {
    if (watcher_) {
        cancelled_->store(true);
        watcher_->waitForFinished();
    }
}

bool ProjectController::isModified() const {
    return !const_cast<SceneDocument*>(document_)->undoStack()->isClean();
}

Project ProjectController::currentProject() const {
    ProjectDataSource data = data_;
    if (data.kind == ProjectDataSource::Kind::Phantom) {
        // The phantom's size and colour are the volume's, whoever built it.
        const ProjectDataSource shown = phantomSource(document_->scene());
        data.phantomSize = shown.phantomSize;
        data.phantomColor = shown.phantomColor;
    }
    data.axes = document_->volumeAxes();
    // The modality as the user sees it, whenever the file gives none or another one: what was
    // inferred or chosen comes back exactly, whatever a later inference would say.
    const VolumeInfo& info = document_->info();
    const bool saveModality = !info.inferredModality.isEmpty() ||
                              (!info.fileModality.isEmpty() && info.modality != info.fileModality);
    data.modality = saveModality ? info.modality.toStdString() : std::string();
    // A label map opened as the volume and shown as scalar values is saved as the volume.
    if (!info.labelMapReason.isEmpty() && info.kind != DataKind::Labels) data.labelsPath.clear();
    Project p = projectFromScene(document_->scene(), document_->renderSettings(),
                                 document_->toneMapping(), data);
    p.slices = document_->sliceViews();
    p.measurements = document_->measurements();
    return p;
}

void ProjectController::dataOpened(const QString& path) {
    templateFile_.clear();
    // New data is a new, untitled project.
    setCurrentFile(QString());
    if (path.isEmpty()) {
        data_ = phantomSource(document_->scene());
        return;
    }
    // Labels put on the open volume (Materials from label volume); a label map opened as the
    // volume is both the volume and its labels.
    const bool labelMap = !document_->info().labelMapReason.isEmpty();
    if (document_->info().kind == DataKind::Labels && !labelMap) {
        data_.labelsPath = QFileInfo(path).absoluteFilePath().toStdString();
        return;
    }
    ProjectDataSource d;
    d.kind = ProjectDataSource::Kind::Path;
    d.path = QFileInfo(path).absoluteFilePath().toStdString();
    const io::LoadedVolume& loaded = opener_->currentVolume();
    const io::VolumeMetadata& md = loaded.metadata;
    d.format = std::string(io::formatName(md.format));
    d.seriesUid = md.format == io::VolumeFormat::Dicom ? md.seriesUid : std::string();
    // Reopening must resample as the user agreed to (uneven or damaged slices).
    d.resampleIrregularSpacing = opener_->currentRequest().resampleIrregularSpacing;
    d.pacs = opener_->currentOrigin();
    if (md.format == io::VolumeFormat::SliceStack && loaded.volume) {
        // The spacing the user gave, before any downsampling to fit memory.
        d.spacing = loaded.volume->spacing() / glm::dvec3(md.downsample);
        d.orientation = axisCodes(loaded.volume->direction());
    }
    if (labelMap) d.labelsPath = d.path;
    data_ = d;
}

bool ProjectController::maybeSave() {
    if (!isModified()) return true;
    const QString name =
        currentFile_.isEmpty() ? tr("The untitled project") : QFileInfo(currentFile_).fileName();
    SaveChoice choice = SaveChoice::Cancel;
    if (savePrompt_) {
        choice = savePrompt_(name);
    } else {
        QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                        tr("%1 has changes that are not saved.").arg(name),
                        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, parent_);
        box.setInformativeText(tr("Save them before going on?"));
        box.setDefaultButton(QMessageBox::Save);
        const int answer = box.exec();
        choice = answer == QMessageBox::Save      ? SaveChoice::Save
                 : answer == QMessageBox::Discard ? SaveChoice::Discard
                                                  : SaveChoice::Cancel;
    }
    if (choice == SaveChoice::Cancel) return false;
    if (choice == SaveChoice::Discard) return true;
    return save();
}

bool ProjectController::save() {
    if (currentFile_.isEmpty()) return saveAs();
    return saveTo(currentFile_);
}

bool ProjectController::saveAs() {
    const QString suggestion =
        currentFile_.isEmpty() ? QDir(projectFolder())
                                     .filePath((templateFile_.isEmpty()
                                                    ? tr("untitled")
                                                    : QFileInfo(templateFile_).completeBaseName()) +
                                               QStringLiteral(".diaphane"))
                               : currentFile_;
    const QString file = saveAsPrompt_
                             ? saveAsPrompt_(suggestion)
                             : QFileDialog::getSaveFileName(parent_, tr("Save project"), suggestion,
                                                            tr("Diaphane projects (*.diaphane)"));
    if (file.isEmpty()) return false;
    return saveTo(withExtension(file));
}

bool ProjectController::saveTo(const QString& file) {
    try {
        writeProject(currentProject(), file.toStdString());
    } catch (const Error& e) {
        showError(file, q(e.reason()), tr("save"));
        return false;
    }
    document_->undoStack()->setClean();
    rememberFolder(file);
    setCurrentFile(QFileInfo(file).absoluteFilePath());
    emit saved(currentFile_);
    return true;
}

void ProjectController::newProject() {
    if (busy() || !maybeSave()) return;
    templateFile_.clear();
    if (opener_) {
        opener_->openDemo();  // emits loaded(""): the demo phantom, untitled
    }
    setCurrentFile(QString());
}

void ProjectController::openProjectDialog() {
    if (busy() || !maybeSave()) return;
    const QString file =
        QFileDialog::getOpenFileName(parent_, tr("Open project"), projectFolder(),
                                     tr("Diaphane projects (*.diaphane);;All files (*)"));
    if (!file.isEmpty()) load(file);
}

void ProjectController::openProject(const QString& file) {
    if (busy() || !maybeSave()) return;
    load(file);
}

void ProjectController::load(const QString& file) {
    Project project;
    try {
        project = readProject(file.toStdString());
    } catch (const ProjectDataMissing& missing) {
        project = missing.project();
        if (!locateMissing(project, missing, file)) return;
    } catch (const Error& e) {
        showError(file, q(e.reason()), tr("open"));
        return;
    }
    // Not the examples' folder: saving there would offer to overwrite what was shipped.
    if (!isShippedExample(file)) rememberFolder(file);
    startLoad(std::move(project), QFileInfo(file).absoluteFilePath());
}

bool ProjectController::locateMissing(Project& project, ProjectDataMissing missing,
                                      const QString& file) {
    for (;;) {
        QString found;
        if (locatePrompt_) {
            found = locatePrompt_(missing);
        } else {
            const bool labels = missing.role() == ProjectDataMissing::Role::Labels;
            QMessageBox box(QMessageBox::Warning, tr("Data not found"),
                            tr("The %1 of %2 was not found:\n%3")
                                .arg(labels ? tr("label map") : tr("data"),
                                     QFileInfo(file).fileName(), q(missing.missingPath())),
                            QMessageBox::Cancel, parent_);
            QPushButton* locate = box.addButton(tr("Locate..."), QMessageBox::AcceptRole);
            const ProjectDataSource::PacsOrigin& pacs = project.data.pacs;
            box.setInformativeText(
                !labels && !pacs.empty()
                    ? tr("It was retrieved from %1 (series %2) into the local cache, which no "
                         "longer holds it: retrieve it again with File > Open from PACS, then "
                         "locate it here; the current project stays open otherwise.")
                          .arg(q(pacs.server), q(pacs.seriesUid))
                    : tr("Locate it to open the project; the current project stays "
                         "open otherwise."));
            box.exec();
            if (box.clickedButton() != locate) return false;
            const QFileInfo was(q(missing.missingPath()));
            const QString start =
                QFileInfo(was.absolutePath()).isDir() ? was.absolutePath() : projectFolder();
            // A path without an extension was most likely a folder (DICOM, slice stack).
            found = was.suffix().isEmpty()
                        ? QFileDialog::getExistingDirectory(parent_, tr("Locate the data"), start)
                        : QFileDialog::getOpenFileName(parent_, tr("Locate %1").arg(was.fileName()),
                                                       start);
        }
        if (found.isEmpty()) return false;
        const std::string path = QFileInfo(found).absoluteFilePath().toStdString();
        if (missing.role() == ProjectDataMissing::Role::Labels) {
            project.data.labelsPath = path;
        } else {
            project.data.path = path;
        }
        const std::vector<std::string> still = missingDataPaths(project);
        if (still.empty()) return true;
        missing = ProjectDataMissing(file.toStdString(), project, still.front(),
                                     still.front() == project.data.path
                                         ? ProjectDataMissing::Role::Data
                                         : ProjectDataMissing::Role::Labels);
    }
}

void ProjectController::startLoad(Project project, const QString& file) {
    loading_ = std::move(project);
    loadingFile_ = file;
    cancelled_ = std::make_shared<std::atomic<bool>>(false);
    auto cancelled = cancelled_;
    watcher_ = new QFutureWatcher<LoadResult>(this);
    connect(watcher_, &QFutureWatcher<LoadResult>::finished, this, &ProjectController::finishLoad);

    if (!progress_) {
        progress_ = new QProgressDialog(parent_);
        progress_->setWindowModality(Qt::WindowModal);
        progress_->setRange(0, 1000);
        progress_->setMinimumDuration(400);
        progress_->setAutoReset(false);
        progress_->setAutoClose(false);
        connect(progress_, &QProgressDialog::canceled, this, [this] {
            if (cancelled_) cancelled_->store(true);
        });
    }
    progress_->setWindowTitle(tr("Opening project"));
    progress_->setLabelText(tr("Loading the data of %1").arg(QFileInfo(file).fileName()));
    progress_->setValue(0);

    QPointer<QProgressDialog> dialog = progress_;
    const Project p = loading_;
    watcher_->setFuture(QtConcurrent::run([p, file, cancelled, dialog, this] {
        LoadResult r;
        const io::ProgressCallback progress = [cancelled, dialog, this](double f,
                                                                        const std::string&) {
            QMetaObject::invokeMethod(
                this,
                [dialog, f] {
                    if (dialog) dialog->setValue(int(f * 1000));
                },
                Qt::QueuedConnection);
            return !cancelled->load();
        };
        try {
            // The scene keeps the volume as loaded: the document turns it by data.axes itself,
            // so that the axes stay an edit the user can undo. (Missing data was dealt with
            // before the load started.)
            const std::shared_ptr<const Volume> loaded =
                p.data.kind == ProjectDataSource::Kind::Phantom
                    ? phantomVolume(p.data)
                    : exporting::loadProjectVolume(p.data, progress, nullptr, &r.metadata);
            r.scene = sceneFromProject(p, loaded);
            r.scene.volume = loaded;
            r.ok = true;
        } catch (const io::LoadCancelled&) {
            r.cancelled = true;
        } catch (const Error& e) {
            r.subject = e.subject().empty() ? file : q(e.subject());
            r.reason = q(e.reason());
        } catch (const std::bad_alloc&) {
            r.subject = file;
            r.reason = tr("not enough memory to load the data");
        }
        return r;
    }));
}

void ProjectController::finishLoad() {
    const LoadResult r = watcher_->result();
    watcher_->deleteLater();
    watcher_ = nullptr;
    if (progress_) {
        progress_->reset();
        progress_->hide();  // autoClose is off (a cancel must not close it early)
    }
    if (r.cancelled) return;
    if (!r.ok) {
        showError(r.subject, r.reason, tr("open"));
        return;
    }
    // What the data panel and the editor's axis show, as when the data was first opened (the
    // units, "HU" for CT, come from the loader's metadata: issue 18).
    const ProjectDataSource& d = loading_.data;
    const bool color = r.scene.volume && r.scene.volume->isColor();
    VolumeInfo info;
    if (d.kind == ProjectDataSource::Kind::Phantom) {
        info.format = tr("built-in phantom");
        info.kind = color ? DataKind::Color : DataKind::Scalar;
        // The phantoms' scalars: luminance (colour) or HU-like values (core/Phantoms.h).
        info.units = color ? tr("luminance") : QStringLiteral("HU");
    } else {
        info = volumeInfo(r.metadata, q(d.path), color);
    }
    if (r.scene.volume && d.kind != ProjectDataSource::Kind::Phantom) {
        info.headScan = isHeadScan(*r.scene.volume, io::modalityHints(r.metadata, *r.scene.volume));
    }
    if (!d.labelsPath.empty()) {
        info.kind = DataKind::Labels;
        info.units = tr("label");
    }
    // A label map opened as the volume, shown as labels or as its values: Show as offers both.
    if (r.scene.volume && d.kind != ProjectDataSource::Kind::Phantom &&
        (d.labelsPath.empty() || d.labelsPath == d.path)) {
        const io::LabelMapEvidence labels = io::detectLabelMap(*r.scene.volume, r.metadata);
        if (labels.isLabelMap) info.labelMapReason = q(labels.reason);
        if (!d.labelsPath.empty() && info.labelMapReason.isEmpty()) {
            info.labelMapReason = tr("the project shows it as labels");
        }
    }
    // A shipped example opens as an untitled project made from it: Save asks where to save
    // and never overwrites the shipped file (nor fails on a read-only install).
    const bool example = isShippedExample(loadingFile_);
    info.title = example ? tr("%1 (example)").arg(QFileInfo(loadingFile_).completeBaseName())
                         : QFileInfo(loadingFile_).fileName();
    if (!d.modality.empty()) info.modality = q(d.modality);
    document_->replaceScene(r.scene, loading_.settings, info, d.axes);
    document_->restoreSliceState(loading_.slices, loading_.measurements);
    document_->restoreToneMapping(loading_.toneMapping);
    data_ = d;
    templateFile_ = example ? loadingFile_ : QString();
    setCurrentFile(example ? QString() : loadingFile_);
    emit opened(loadingFile_);
}

void ProjectController::showError(const QString& subject, const QString& reason,
                                  const QString& what) {
    const QString name =
        QFileInfo(subject).fileName().isEmpty() ? subject : QFileInfo(subject).fileName();
    QString why = reason.trimmed();
    if (why.endsWith(QLatin1Char('.'))) why.chop(1);
    const QString message = tr("Could not %1 %2: %3.").arg(what, name, why);
    if (error_) error_->close();
    error_ = new QMessageBox(QMessageBox::Critical, tr("Could not %1 %2").arg(what, name), message,
                             QMessageBox::Ok, parent_);
    error_->setInformativeText(what == tr("open") ? tr("The current project is still open.")
                                                  : tr("The file on disk was not changed."));
    error_->setDetailedText(tr("File: %1\nReason: %2").arg(subject, reason));
    error_->setAttribute(Qt::WA_DeleteOnClose);
    error_->setWindowModality(Qt::WindowModal);
    error_->open();
    emit failed(subject, message);
}

void ProjectController::setCurrentFile(const QString& file) {
    if (file == currentFile_) return;
    currentFile_ = file;
    emit currentFileChanged(file);
}

}  // namespace diaphane::ui
