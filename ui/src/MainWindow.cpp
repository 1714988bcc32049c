#include "ui/MainWindow.h"

#include <QAbstractButton>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabBar>
#include <QTimer>
#include <QUndoView>
#include <algorithm>
#include <cmath>

#include "core/MaterialFromPoint.h"
#include "ui/ConvertDialog.h"
#include "ui/CropClipPanel.h"
#include "ui/DataInfoPanel.h"
#include "ui/DemoScene.h"
#include "ui/ElidedLabel.h"
#include "ui/ExampleFiles.h"
#include "ui/ExportController.h"
#include "ui/LightingPanel.h"
#include "ui/MaterialPanel.h"
#include "ui/MeasurementsPanel.h"
#include "ui/MethodText.h"
#include "ui/MinipAdvisor.h"
#include "ui/OpenController.h"
#include "ui/PacsDialog.h"
#include "ui/ProjectController.h"
#include "ui/RecentFiles.h"
#include "ui/ScatteringPanel.h"
#include "ui/SceneDocument.h"
#include "ui/ScissorsController.h"
#include "ui/SliceControls.h"
#include "ui/SliceView.h"
#include "ui/SliceWindow.h"
#include "ui/SurfacePicker.h"
#include "ui/TransferFunctionEditorModel.h"
#include "ui/TransferFunctionPanel.h"
#include "ui/TransferFunctionWidget.h"
#include "ui/UndoShortcutFilter.h"
#include "ui/ViewLayoutWidget.h"
#include "ui/ViewportWidget.h"
#include "ui/WorkProgressWidget.h"

namespace diaphane::ui {
namespace {

// A panel in a scroll area, so a short screen still reaches every control.
QWidget* scrollable(QWidget* panel) {
    auto* scroll = new QScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    return scroll;
}

}  // namespace

MainWindow::MainWindow(const Options& options, QWidget* parent) : QMainWindow(parent) {
    setObjectName(QStringLiteral("MainWindow"));
    document_ = new SceneDocument(this);
    // The real CT opens on a worker once the window exists; until then (and when it is not
    // installed) the phantom stands in.
    const QString demoFile =
        options.demoSize == 0 && options.openDemoProject ? demoProject() : QString();
    DemoScene demo = makeDemoScene(options.demoSize > 0 ? options.demoSize
                                   : demoFile.isEmpty() ? 128
                                                        : 32);
    document_->replaceScene(std::move(demo.scene), demo.settings, demo.info);

    editorModel_ = new TransferFunctionEditorModel(document_, this);
    viewport_ = new ViewportWidget(document_, this);
    viewport_->setGpuPolicy(options.gpuPolicy);
    viewport_->setGpuLightingPolicy(options.gpuLightingPolicy);
    viewLayout_ = new ViewLayoutWidget(document_, viewport_, this);
    setCentralWidget(viewLayout_);
    sliceControls_ = new SliceControls(document_, viewLayout_, this);
    addToolBar(Qt::TopToolBarArea, sliceControls_);
    picker_ = new SurfacePicker(document_, this);
    scissors_ = new ScissorsController(document_, this);
    tfPanel_ = new TransferFunctionPanel(editorModel_);
    materialPanel_ = new MaterialPanel(editorModel_);
    lightingPanel_ = new LightingPanel(document_);
    scatteringPanel_ = new ScatteringPanel(document_);
    cropClipPanel_ = new CropClipPanel(document_);
    dataInfoPanel_ = new DataInfoPanel(document_);
    measurementsPanel_ = new MeasurementsPanel(document_);
    opener_ = new OpenController(document_, this);
    projects_ = new ProjectController(document_, opener_, this);
    exporter_ = new ExportController(document_, viewport_, this);

    createDocks();
    createMenus();
    createStatusBar();
    setAcceptDrops(true);
    qApp->installEventFilter(new UndoShortcutFilter(this));

    connect(cropClipPanel_, &CropClipPanel::handlesVisibleChanged, viewport_,
            &ViewportWidget::setCropClipHandlesVisible);
    connect(viewLayout_, &ViewLayoutWidget::valuePicked, tfPanel_->canvas(),
            &TransferFunctionWidget::setMarkedValue);
    connect(viewport_, &ViewportWidget::pickRequested, this,
            [this](QPointF pos) { picker_->pick(pos, viewport_->width(), viewport_->height()); });
    connect(picker_, &SurfacePicker::picked, this, [this](const SurfacePick& p) {
        if (!p.hit) {
            statusBar()->showMessage(tr("Nothing visible under the click"), 4000);
            return;
        }
        const std::vector<Material>& materials = document_->scene().materials;
        const QString material = p.material >= 0 && p.material < int(materials.size())
                                     ? QString::fromStdString(materials[p.material].name)
                                     : tr("no material");
        statusBar()->showMessage(tr("Picked %1 %2 at (%3, %4, %5) mm: %6")
                                     .arg(double(p.value), 0, 'f', 0)
                                     .arg(document_->info().units)
                                     .arg(p.world.x, 0, 'f', 1)
                                     .arg(p.world.y, 0, 'f', 1)
                                     .arg(p.world.z, 0, 'f', 1)
                                     .arg(material),
                                 8000);
    });
    connect(viewport_, &ViewportWidget::scissorsDrawn, this, [this](const QPolygonF& shape) {
        scissors_->cut(shape, viewport_->width(), viewport_->height());
    });
    connect(scissors_, &ScissorsController::cutMade, this, [this](std::size_t voxels) {
        statusBar()->showMessage(tr("Cut away %1 voxels (Edit > Undo puts them back)").arg(voxels),
                                 6000);
    });
    connect(tfPanel_, &TransferFunctionPanel::labelVolumeRequested, opener_,
            &OpenController::openLabelVolumeDialog);
    connect(opener_, &OpenController::loaded, this, [this] {
        rebuildRecentMenu();
        updateTitle();
    });
    connect(document_, &SceneDocument::sceneReplaced, this, &MainWindow::updateTitle);
    connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(projects_, &ProjectController::currentFileChanged, this, &MainWindow::updateTitle);
    connect(projects_, &ProjectController::opened, this, [this](const QString& file) {
        RecentFiles::add(file);
        rebuildRecentMenu();
        updateTitle();
    });
    connect(projects_, &ProjectController::saved, this, [this](const QString& file) {
        RecentFiles::add(file);
        rebuildRecentMenu();
        statusBar()->showMessage(tr("Saved %1").arg(file), 5000);
    });
    connect(exporter_, &ExportController::finished, this,
            [this](bool ok, bool, const QString& file, const QString&) {
                if (ok) statusBar()->showMessage(tr("Exported %1").arg(file), 5000);
            });
    updateTitle();

    // 1280 x 860, or the screen where it is smaller (a 1280 x 800 laptop): the status bar
    // and the editor's bottom row must not fall off the screen.
    resize(QSize(1280, 860).boundedTo(screen()->availableGeometry().size()));
    if (!demoFile.isEmpty()) {
        QTimer::singleShot(0, this, [this, demoFile] { projects_->openProject(demoFile); });
    }
    if (options.restoreLayout) {
        QSettings settings;
        restoreGeometry(settings.value("window/geometry").toByteArray());
        restoreState(settings.value("window/state").toByteArray());
        scatteringPanel_->setViewScale(settings.value("view/scale", 1.0).toDouble());
    }
    viewport_->setViewScale(scatteringPanel_->viewScale());
    // A preference of this machine (speed against sharpness), not part of the project.
    connect(scatteringPanel_, &ScatteringPanel::viewScaleChanged, this, [this](double scale) {
        viewport_->setViewScale(scale);
        QSettings().setValue("view/scale", scale);
    });
}

void MainWindow::createDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* w,
                       Qt::DockWidgetArea a) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(a, d);
        return d;
    };
    auto* tf = dock(tr("Transfer function"), QStringLiteral("dock.transferFunction"), tfPanel_,
                    Qt::BottomDockWidgetArea);
    auto* materials = dock(tr("Materials"), QStringLiteral("dock.materials"),
                           scrollable(materialPanel_), Qt::RightDockWidgetArea);
    auto* scattering = dock(tr("Scattering"), QStringLiteral("dock.scattering"),
                            scrollable(scatteringPanel_), Qt::RightDockWidgetArea);
    auto* lighting = dock(tr("Lighting"), QStringLiteral("dock.lighting"),
                          scrollable(lightingPanel_), Qt::RightDockWidgetArea);
    auto* crop = dock(tr("Crop and clip"), QStringLiteral("dock.cropClip"),
                      scrollable(cropClipPanel_), Qt::RightDockWidgetArea);
    auto* info =
        dock(tr("Data"), QStringLiteral("dock.data"), dataInfoPanel_, Qt::LeftDockWidgetArea);
    auto* measurements = dock(tr("Measurements"), QStringLiteral("dock.measurements"),
                              measurementsPanel_, Qt::LeftDockWidgetArea);
    auto* history = dock(tr("History"), QStringLiteral("dock.history"),
                         new QUndoView(document_->undoStack()), Qt::LeftDockWidgetArea);
    tabifyDockWidget(materials, scattering);
    tabifyDockWidget(scattering, lighting);
    tabifyDockWidget(lighting, crop);
    materials->raise();
    tabifyDockWidget(info, history);
    tabifyDockWidget(history, measurements);
    info->raise();
    resizeDocks({tf}, {250}, Qt::Vertical);
    // The right docks' tabs show their whole titles: a tab bar of them, measured, sets the
    // area's width (at least 330 px).
    QTabBar tabs;
    for (QDockWidget* d : {materials, scattering, lighting, crop}) tabs.addTab(d->windowTitle());
    const int right = std::max(330, tabs.sizeHint().width() + 12);
    resizeDocks({materials, info}, {right, 240}, Qt::Horizontal);
    connect(tfPanel_, &TransferFunctionPanel::materialActivated, this, [this, materials](int i) {
        editorModel_->selectMaterial(i);
        materials->raise();
    });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    // Every action that replaces the scene asks to save unsaved changes first.
    auto guarded = [this](auto action) {
        return [this, action] {
            if (confirmDiscard()) action();
        };
    };
    QAction* newProject =
        file->addAction(tr("&New Project (Demo)"), projects_, &ProjectController::newProject);
    newProject->setShortcut(QKeySequence::New);
    QAction* openProject =
        file->addAction(tr("Open &Project..."), projects_, &ProjectController::openProjectDialog);
    openProject->setShortcut(QKeySequence(tr("Ctrl+Shift+P")));
    file->addSeparator();
    QAction* openDicom = file->addAction(tr("Open &DICOM Folder..."), this,
                                         guarded([this] { opener_->openDicomFolderDialog(); }));
    openDicom->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
    QAction* openFile =
        file->addAction(tr("&Open File..."), this, guarded([this] { opener_->openFileDialog(); }));
    openFile->setShortcut(QKeySequence::Open);
    file->addAction(tr("Open &Colour Slice Stack..."), this,
                    guarded([this] { opener_->openSliceStackDialog(); }));
    file->addAction(tr("Open &Label Volume..."), opener_, &OpenController::openLabelVolumeDialog);
    QAction* pacs = file->addAction(tr("Open from P&ACS..."), this, &MainWindow::showPacsDialog);
    pacs->setObjectName(QStringLiteral("action.openFromPacs"));
    pacs->setShortcut(QKeySequence(tr("Ctrl+Shift+A")));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    file->addSeparator();
    QAction* save = file->addAction(tr("&Save Project"), projects_, &ProjectController::save);
    save->setObjectName(QStringLiteral("action.save"));
    save->setShortcut(QKeySequence::Save);
    QAction* saveAs =
        file->addAction(tr("Save Project &As..."), projects_, &ProjectController::saveAs);
    saveAs->setShortcut(QKeySequence(tr("Ctrl+Shift+S")));
    file->addSeparator();
    QAction* shot = file->addAction(tr("Export &Screenshot..."), exporter_,
                                    &ExportController::screenshotDialog);
    shot->setShortcut(QKeySequence(tr("Ctrl+E")));
    QAction* movie =
        file->addAction(tr("Export &Movie..."), exporter_, &ExportController::movieDialog);
    movie->setShortcut(QKeySequence(tr("Ctrl+Shift+E")));
    file->addAction(tr("Con&vert to Brick Store..."), this, [this] { ConvertDialog(this).exec(); });
    file->addSeparator();
    file->addAction(tr("Show the &Demo"), this, guarded([this] { opener_->openDemo(); }));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(tr("Ctrl+Y"))});
    edit->addAction(undo);
    edit->addAction(redo);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    int key = 1;
    for (StandardView v : kStandardViews) {
        QAction* a = viewMenu_->addAction(standardViewName(v), viewport_,
                                          [this, v] { viewport_->showStandardView(v); });
        a->setShortcut(QKeySequence(tr("Ctrl+%1").arg(key++)));
    }
    QAction* reset = viewMenu_->addAction(tr("&Reset View"), viewport_, &ViewportWidget::resetView);
    reset->setShortcut(QKeySequence(tr("Ctrl+0")));
    viewMenu_->addSeparator();
    const std::pair<QString, ViewLayout> layouts[] = {
        {tr("3D &Only"), ViewLayout::ThreeD},
        {tr("3D and Three &Slices"), ViewLayout::FourUp},
        {tr("One Slice &Large"), ViewLayout::OneSliceLarge},
    };
    int layoutKey = 1;
    for (const auto& [text, layout] : layouts) {
        QAction* a = viewMenu_->addAction(text, this, [this, layout] {
            SliceViewSettings s = document_->sliceViews();
            s.layout = layout;
            document_->setSliceViews(s);
        });
        a->setShortcut(QKeySequence(tr("Ctrl+Alt+%1").arg(layoutKey++)));
    }
    viewMenu_->addSeparator();
    QAction* scissors = viewMenu_->addAction(tr("3D &Scissors"));
    scissors->setObjectName(QStringLiteral("action.scissors"));
    scissors->setCheckable(true);
    scissors->setShortcut(QKeySequence(tr("Ctrl+Shift+X")));
    scissors->setToolTip(tr("Draw a closed shape in the 3D view to cut away what lies behind it"));
    connect(scissors, &QAction::toggled, viewport_, &ViewportWidget::setScissorsMode);
    sliceControls_->addAction(scissors);
    QAction* uncut =
        viewMenu_->addAction(tr("Remove Scissors Cut"), scissors_, &ScissorsController::removeCut);
    uncut->setObjectName(QStringLiteral("action.removeCut"));
    QAction* fromHere = viewMenu_->addAction(tr("New &Material from Crosshairs"), this,
                                             &MainWindow::newMaterialFromCursor);
    fromHere->setObjectName(QStringLiteral("action.materialFromHere"));
    fromHere->setShortcut(QKeySequence(tr("Ctrl+Shift+M")));
    sliceControls_->addAction(fromHere);
    QAction* handles = viewMenu_->addAction(tr("Crop and Clip &Handles"));
    handles->setCheckable(true);
    handles->setShortcut(QKeySequence(tr("Ctrl+H")));
    connect(handles, &QAction::toggled, cropClipPanel_->handlesBox(), &QAbstractButton::setChecked);
    connect(cropClipPanel_, &CropClipPanel::handlesVisibleChanged, handles, &QAction::setChecked);
    viewMenu_->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) viewMenu_->addAction(d->toggleViewAction());

    QMenu* renderMenu = menuBar()->addMenu(tr("&Render"));
    auto* methodGroup = new QActionGroup(this);
    int methodKey = 1;
    for (const MethodInfo& info : methods()) {
        const Method m = info.method;
        QAction* a = renderMenu->addAction(methodLabel(m));
        a->setToolTip(methodDescription(m));
        a->setCheckable(true);
        a->setShortcut(QKeySequence(tr("Alt+%1").arg(methodKey++)));
        methodGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, m, a] {
            RenderSettings s = document_->renderSettings();
            s.method = m;
            document_->setRenderSettings(s, tr("Method %1").arg(a->text()));
        });
        auto sync = [this, m, a] { a->setChecked(document_->renderSettings().method == m); };
        connect(document_, &SceneDocument::renderSettingsChanged, a, sync);
        sync();
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QMenu* examples = help->addMenu(tr("&Examples"));
    examples->setObjectName(QStringLiteral("menu.examples"));
    for (const QString& file : exampleProjects()) {
        examples->addAction(QFileInfo(file).completeBaseName(), this,
                            [this, file] { openAny(file); });
    }
    examples->addAction(tr("Colour head phantom (synthetic)"), this, [this] {
        if (confirmDiscard()) opener_->openDemo();
    });
    help->addAction(tr("&Mouse and Keys"), this, &MainWindow::showMouseHelp);
    help->addAction(tr("&About Diaphane"), this, [this] {
        QMessageBox::about(this, tr("About Diaphane"),
                           tr("<b>Diaphane %1</b><p>Volume rendering of CT, MR and colour "
                              "cryosection data with light scattering by scatterer "
                              "templates.</p>")
                               .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::createStatusBar() {
    // Three sections that share the bar's width: each is cut with "..." when the window is
    // narrow, its whole text then in its tooltip. The renderer gives way to messages.
    rendererLabel_ = new ElidedLabel(this);
    frameLabel_ = new ElidedLabel(this);
    templateLabel_ = new ElidedLabel(this);
    statusBar()->addWidget(rendererLabel_, 1);
    statusBar()->addPermanentWidget(templateLabel_);
    statusBar()->addPermanentWidget(frameLabel_);
    minipAdvisor_ = new MinipAdvisor(document_, statusBar());
    workProgress_ = new WorkProgressWidget(viewport_, statusBar());
    rendererLabel_->setText(viewport_->rendererDescription());
    // The voxel under the mouse on a slice: position, value and material.
    connect(viewLayout_, &ViewLayoutWidget::hovered, this, [this](const QString& readout) {
        if (readout.isEmpty()) {
            statusBar()->clearMessage();
        } else {
            statusBar()->showMessage(readout);
        }
    });
    connect(viewport_, &ViewportWidget::rendererChanged, rendererLabel_, &ElidedLabel::setText);
    connect(viewport_, &ViewportWidget::frameShown, this, [this](const RenderedFrame& f) {
        if (!f.error.isEmpty()) {
            frameLabel_->setText(tr("Frame failed: %1").arg(f.error));
            return;
        }
        const QString quality = frameQuality(f);
        const std::string_view name = methodName(f.method);
        frameLabel_->setText(tr("%1: %2 ms, %3 x %4, %5")
                                 .arg(QString::fromUtf8(name.data(), int(name.size())))
                                 .arg(f.renderMs, 0, 'f', 0)
                                 .arg(f.size.width())
                                 .arg(f.size.height())
                                 .arg(quality));
        frameLabel_->setToolTip(f.fluencePlan);
    });
    connect(viewport_, &ViewportWidget::templatesUpdated, this,
            [this](const TemplateLibrary::UpdateStats& s, double ms) {
                scatteringPanel_->showTemplateUpdate(s, ms);
                templateLabel_->setText(tr("Templates: %1 regenerated (%2 ms), %3 reused")
                                            .arg(s.regenerated.size())
                                            .arg(s.milliseconds, 0, 'f', 0)
                                            .arg(s.reused.size()));
            });
}

QString MainWindow::rendererStatus() const { return rendererLabel_->text(); }
QString MainWindow::frameStatus() const { return frameLabel_->text(); }
QString MainWindow::templateStatus() const { return templateLabel_->text(); }

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList entries = RecentFiles::entries();
    for (const QString& path : entries) {
        recentMenu_->addAction(path, this, [this, path] { openAny(path); });
    }
    if (entries.isEmpty()) recentMenu_->addAction(tr("(none)"))->setEnabled(false);
    recentMenu_->addSeparator();
    recentMenu_->addAction(tr("Clear"), this, [this] {
        RecentFiles::clear();
        rebuildRecentMenu();
    });
}

void MainWindow::updateTitle() {
    // "[*]" shows the unsaved-changes mark where the platform draws one.
    const QString project = projects_ ? projects_->currentFile() : QString();
    QString title = project.isEmpty() ? document_->info().title : QFileInfo(project).fileName();
    title = title.isEmpty() ? tr("Diaphane") : tr("%1[*] - Diaphane").arg(title);
    setWindowTitle(title);
    setWindowModified(projects_ && projects_->isModified());
}

bool MainWindow::confirmDiscard() { return !projects_->busy() && projects_->maybeSave(); }

void MainWindow::openAny(const QString& path) {
    if (path.endsWith(QStringLiteral(".diaphane"), Qt::CaseInsensitive)) {
        projects_->openProject(path);  // asks to save unsaved changes itself
        return;
    }
    if (confirmDiscard()) opener_->openPath(path);
}

void MainWindow::showMouseHelp() {
    QMessageBox::information(
        this, tr("Mouse and keys"),
        tr("<table>"
           "<tr><td><b>Left drag</b></td><td>orbit</td></tr>"
           "<tr><td><b>Shift+left or middle drag</b></td><td>pan</td></tr>"
           "<tr><td><b>Right drag, wheel</b></td><td>zoom</td></tr>"
           "<tr><td><b>Ctrl+left drag</b></td><td>light direction (Alt: from behind)</td></tr>"
           "<tr><td><b>Ctrl+1 ... Ctrl+6</b></td><td>anterior, posterior, left, right, superior, "
           "inferior</td></tr>"
           "<tr><td><b>Ctrl+0</b></td><td>reset the view</td></tr>"
           "<tr><td><b>Ctrl+H</b></td><td>crop and clip handles in the view</td></tr>"
           "<tr><td><b>Alt+1 ... Alt+8</b></td><td>unlit, phong, shadow, templates, "
           "templates-cached, pathtrace, MIP, MinIP</td></tr>"
           "<tr><td><b>Ctrl+Alt+1 ... 3</b></td><td>3D only, 3D and three slices, one slice "
           "large</td></tr>"
           "<tr><td><b>Slices</b></td><td>left: crosshairs (or the chosen tool), right drag: "
           "window, Shift+left or middle: pan, wheel or Up/Down: scroll, Ctrl+wheel or +/-: "
           "zoom, R: reset</td></tr>"
           "<tr><td><b>Ctrl+Z, Ctrl+Shift+Z</b></td><td>undo, redo</td></tr>"
           "</table><p>Transfer function: click the curve to add a point, drag to move it, "
           "right-click to remove it; drag material bands and their edges.</p>"));
}

void MainWindow::newMaterialFromCursor() {
    if (!document_->hasVolume()) return;
    const Volume& volume = *document_->scene().volume;
    const glm::ivec3 voxel(glm::round(volume.voxelFromWorld(sliceCursor(*document_))));
    const GrownInterval interval = growInterval(volume, voxel);
    std::vector<Material> materials = document_->scene().materials;
    // A colour of its own, turning round the hue circle with each new material.
    const QColor c =
        QColor::fromHsvF(std::fmod(0.13 + 0.29 * double(materials.size()), 1.0), 0.7, 0.95);
    const glm::vec3 srgb(c.redF(), c.greenF(), c.blueF());
    const glm::vec3 linear = glm::pow(srgb, glm::vec3(2.2f));
    const std::string name = tr("Material %1 (%2 to %3)")
                                 .arg(materials.size() + 1)
                                 .arg(interval.lower, 0, 'f', 0)
                                 .arg(interval.upper, 0, 'f', 0)
                                 .toStdString();
    materials.push_back(materialFromInterval(interval, name, linear));
    document_->setMaterials(materials, tr("New material from here"));
    statusBar()->showMessage(tr("New material from %1 to %2 around %3 (from %4 voxels)")
                                 .arg(interval.lower, 0, 'f', 0)
                                 .arg(interval.upper, 0, 'f', 0)
                                 .arg(interval.seedValue, 0, 'f', 0)
                                 .arg(interval.voxels),
                             6000);
}

void MainWindow::showPacsDialog() {
    if (!pacsDialog_) {
        pacsDialog_ = new PacsDialog(this);
        // A retrieved series opens like a DICOM folder (asking to save changes first).
        connect(pacsDialog_, &PacsDialog::seriesRetrieved, this,
                [this](const QString& folder, const ProjectDataSource::PacsOrigin& origin) {
                    if (confirmDiscard()) opener_->openRetrieved(folder, origin);
                });
    }
    pacsDialog_->show();
    pacsDialog_->raise();
    pacsDialog_->activateWindow();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    // Unsaved changes: Save, Discard or Cancel (which keeps the window open).
    if (exporter_->busy() || !confirmDiscard()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const auto urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const auto urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) return;
    event->acceptProposedAction();
    openAny(urls.front().toLocalFile());
}

}  // namespace diaphane::ui
