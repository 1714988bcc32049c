#pragma once
// Projects in the application: File > New, Open, Save and Save As with the .diaphane format
// (core/Project.h). It knows what data the document shows (the demo phantom, data opened
// through OpenController, a label map on it, or a project's data) so that a save names it.
// "Unsaved changes" is the undo stack's clean state: edits are undoable, navigation (the
// camera) is not an edit, so orbiting alone does not ask to save, but a save keeps the view.
// Opening reads the whole file first: a damaged or newer file shows a dialog naming the file
// and the reason and changes nothing; missing data offers to locate it; the data then loads on
// a worker thread behind a progress dialog with Cancel, and only then replaces the scene.

#include <QFutureWatcher>
#include <QMessageBox>
#include <QObject>
#include <QPointer>
#include <QProgressDialog>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>

#include "core/Project.h"
#include "core/ProjectDataMissing.h"
#include "core/Scene.h"
#include "io/VolumeMetadata.h"

class QWidget;

namespace diaphane::ui {

class OpenController;
class SceneDocument;

class ProjectController : public QObject {
    Q_OBJECT
public:
    enum class SaveChoice { Save, Discard, Cancel };
    /// The questions asked of the user, replaceable by tests.
    using SavePrompt = std::function<SaveChoice(const QString& documentName)>;
    /// Returns the new location of the missing path, or empty to give up.
    using LocatePrompt = std::function<QString(const ProjectDataMissing& missing)>;
    /// Returns a file name for "Save As", or empty to cancel.
    using SaveAsPrompt = std::function<QString(const QString& suggestion)>;

    /// opener may be null (then only projects and the initial demo are known sources).
    ProjectController(SceneDocument* document, OpenController* opener, QWidget* dialogParent);
    ~ProjectController() override;

    /// The project file the document was opened from or saved to; empty when untitled.
    QString currentFile() const { return currentFile_; }
    /// Edits since the last save, open or new (the undo stack is not clean).
    bool isModified() const;
    /// The document as a project (what Save writes).
    Project currentProject() const;
    const ProjectDataSource& dataSource() const { return data_; }

    /// Asks whether to save unsaved changes (Save, Discard, Cancel); false when the user
    /// cancels or the save fails, so the caller must not go on (quit, open).
    bool maybeSave();
    /// Writes the document to file; shows an error dialog and returns false on failure.
    bool saveTo(const QString& file);
    /// Opens a project file (asks to save changes first). Emits opened or failed later.
    void openProject(const QString& file);

    bool busy() const { return watcher_ != nullptr; }
    QMessageBox* errorDialog() const { return error_; }
    QProgressDialog* progressDialog() const { return progress_; }

    void setSavePrompt(SavePrompt prompt) { savePrompt_ = std::move(prompt); }
    void setLocatePrompt(LocatePrompt prompt) { locatePrompt_ = std::move(prompt); }
    void setSaveAsPrompt(SaveAsPrompt prompt) { saveAsPrompt_ = std::move(prompt); }

public slots:
    /// Back to the demo, untitled (after asking to save changes).
    void newProject();
    void openProjectDialog();
    bool save();
    bool saveAs();

signals:
    void currentFileChanged(const QString& file);
    void opened(const QString& file);
    void failed(const QString& file, const QString& message);
    void saved(const QString& file);

private:
    struct LoadResult {
        bool ok = false;
        bool cancelled = false;
        Scene scene;                  ///< its volume as loaded (the document turns it by data.axes)
        io::VolumeMetadata metadata;  ///< data on disk: modality, units, ...
        QString subject;
        QString reason;
    };

    void dataOpened(const QString& path);
    /// openProject after the question about unsaved changes.
    void load(const QString& file);
    void startLoad(Project project, const QString& file);
    void finishLoad();
    bool locateMissing(Project& project, ProjectDataMissing missing, const QString& file);
    void showError(const QString& subject, const QString& reason, const QString& what);
    void setCurrentFile(const QString& file);

    SceneDocument* document_;
    OpenController* opener_;
    QWidget* parent_;
    ProjectDataSource data_;
    QString currentFile_;
    /// The shipped example the untitled project was opened from (its name is Save As's
    /// suggestion); empty otherwise.
    QString templateFile_;

    // The running load.
    QFutureWatcher<LoadResult>* watcher_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancelled_;
    Project loading_;
    QString loadingFile_;
    QPointer<QProgressDialog> progress_;
    QPointer<QMessageBox> error_;

    SavePrompt savePrompt_;
    LocatePrompt locatePrompt_;
    SaveAsPrompt saveAsPrompt_;
};

}  // namespace diaphane::ui
