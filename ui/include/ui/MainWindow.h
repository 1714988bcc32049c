#pragma once
// The main window: wiring only. It builds the document, the viewport and the panels, puts the
// panels in docks, and connects menus, shortcuts and the status bar; the work is in the
// classes it wires (SceneDocument, ViewportWidget, the panels, OpenController).

#include <QMainWindow>

#include "ui/ViewportWidget.h"

class QAction;
class QMenu;

namespace diaphane::ui {

class CropClipPanel;
class DataInfoPanel;
class ElidedLabel;
class ExportController;
class LightingPanel;
class MaterialPanel;
class MinipAdvisor;
class MeasurementsPanel;
class OpenController;
class PacsDialog;
class ProjectController;
class ScatteringPanel;
class SceneDocument;
class ScissorsController;
class SliceControls;
class SurfacePicker;
class TransferFunctionEditorModel;
class TransferFunctionPanel;
class ViewLayoutWidget;
class WorkProgressWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        /// Auto, Never (--cpu) or Always (--gpu: also on a software rasteriser).
        ViewportWidget::GpuPolicy gpuPolicy = ViewportWidget::GpuPolicy::Auto;
        /// Where the GPU renderer's light volume is built (ViewportWidget::setGpuLightingPolicy).
        ViewportWidget::GpuPolicy gpuLightingPolicy = ViewportWidget::GpuPolicy::Auto;
        bool restoreLayout = true;  ///< restore window geometry and docks from QSettings
        /// 0: start on the shipped real CT (ExampleFiles.h demoProject(); the colour head
        /// phantom when it is missing); else the phantom at this many voxels along its largest
        /// axis (tests).
        int demoSize = 0;
        /// A path given on the command line opens instead of the demo project.
        bool openDemoProject = true;
    };

    explicit MainWindow(const Options& options, QWidget* parent = nullptr);
    MainWindow() : MainWindow(Options{}) {}

    SceneDocument* document() const { return document_; }
    ViewportWidget* viewport() const { return viewport_; }
    /// The 3D view and the slice views in their layout (the central widget).
    ViewLayoutWidget* viewLayout() const { return viewLayout_; }
    SliceControls* sliceControls() const { return sliceControls_; }
    SurfacePicker* surfacePicker() const { return picker_; }
    ScissorsController* scissors() const { return scissors_; }
    /// "New material from here": a material on the interval grown around the value at the
    /// crosshairs (core/MaterialFromPoint.h), one undo step.
    void newMaterialFromCursor();
    TransferFunctionEditorModel* editorModel() const { return editorModel_; }
    TransferFunctionPanel* transferFunctionPanel() const { return tfPanel_; }
    /// The status bar's MinIP advice (lung window inside the body).
    MinipAdvisor* minipAdvisor() const { return minipAdvisor_; }
    /// The status bar's progress and Cancel of light-volume and fluence work.
    WorkProgressWidget* workProgress() const { return workProgress_; }
    MaterialPanel* materialPanel() const { return materialPanel_; }
    LightingPanel* lightingPanel() const { return lightingPanel_; }
    ScatteringPanel* scatteringPanel() const { return scatteringPanel_; }
    CropClipPanel* cropClipPanel() const { return cropClipPanel_; }
    DataInfoPanel* dataInfoPanel() const { return dataInfoPanel_; }
    MeasurementsPanel* measurementsPanel() const { return measurementsPanel_; }
    OpenController* opener() const { return opener_; }
    ProjectController* projects() const { return projects_; }
    ExportController* exporter() const { return exporter_; }
    /// Opens what path holds: a .diaphane project through ProjectController (asking to save
    /// unsaved changes), anything else through OpenController. The command line, drag and
    /// drop and the recent-files menu come here.
    void openAny(const QString& path);
    /// Status bar texts: which renderer draws, the last frame, the last template update.
    QString rendererStatus() const;
    QString frameStatus() const;
    QString templateStatus() const;

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createDocks();
    void createMenus();
    void createStatusBar();
    void rebuildRecentMenu();
    void updateTitle();
    /// Runs an open action after asking to save unsaved changes (false: the user cancelled).
    bool confirmDiscard();
    void showMouseHelp();
    /// File > Open from PACS: the (non-modal) dialog, made on first use.
    void showPacsDialog();

    SceneDocument* document_;
    TransferFunctionEditorModel* editorModel_;
    ViewportWidget* viewport_;
    ViewLayoutWidget* viewLayout_;
    SliceControls* sliceControls_;
    SurfacePicker* picker_;
    ScissorsController* scissors_;
    TransferFunctionPanel* tfPanel_;
    MinipAdvisor* minipAdvisor_ = nullptr;
    WorkProgressWidget* workProgress_ = nullptr;
    MaterialPanel* materialPanel_;
    LightingPanel* lightingPanel_;
    ScatteringPanel* scatteringPanel_;
    CropClipPanel* cropClipPanel_;
    DataInfoPanel* dataInfoPanel_;
    MeasurementsPanel* measurementsPanel_;
    OpenController* opener_;
    ProjectController* projects_;
    ExportController* exporter_;
    PacsDialog* pacsDialog_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    ElidedLabel* rendererLabel_;
    ElidedLabel* frameLabel_;
    ElidedLabel* templateLabel_;
};

}  // namespace diaphane::ui
