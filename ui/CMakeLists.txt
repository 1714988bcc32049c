# diaphane_ui: the Qt 6 widgets of the desktop application and the Qt-side models they edit
# (SceneDocument, TransferFunctionEditorModel, ...), which tests drive without a window.
# core/ stays Qt-free; render/ draws into the viewport's QOpenGLWidget context.
add_library(diaphane_ui STATIC
    include/ui/CameraController.h
    include/ui/ChangeValue.h
    include/ui/ColorButton.h
    include/ui/ConvertDialog.h
    include/ui/RenderWorker.h
    include/ui/CropClipInteractor.h
    include/ui/CropClipPanel.h
    include/ui/DataInfoPanel.h
    include/ui/DemoScene.h
    include/ui/ElidedLabel.h
    include/ui/ExampleFiles.h
    include/ui/EventLoopLatencyProbe.h
    include/ui/ExportController.h
    include/ui/ExportOptions.h
    include/ui/GpuViewportRenderer.h
    include/ui/LightSphereMapping.h
    include/ui/LightSphereWidget.h
    include/ui/LightingPanel.h
    include/ui/MainWindow.h
    include/ui/MinipAdvisor.h
    include/ui/MaterialPanel.h
    include/ui/MeasurementsPanel.h
    include/ui/MethodText.h
    include/ui/MovieDialog.h
    include/ui/NumberField.h
    include/ui/OpenController.h
    include/ui/OrientationMarker.h
    include/ui/PacsController.h
    include/ui/PacsDialog.h
    include/ui/PacsJob.h
    include/ui/PacsServerDialog.h
    include/ui/PacsSettings.h
    include/ui/ProjectController.h
    include/ui/RecentFiles.h
    include/ui/RenderRequest.h
    include/ui/RenderedFrame.h
    include/ui/ScatteringPanel.h
    include/ui/ScissorsController.h
    include/ui/SceneDocument.h
    include/ui/SceneFromVolume.h
    include/ui/ScreenshotDialog.h
    include/ui/SeriesChooserDialog.h
    include/ui/SliceControls.h
    include/ui/SliceView.h
    include/ui/SliceWindow.h
    include/ui/SpacingDialog.h
    include/ui/StandardView.h
    include/ui/SurfacePicker.h
    include/ui/TransferFunctionEditorModel.h
    include/ui/TransferFunctionPanel.h
    include/ui/TransferFunctionWidget.h
    include/ui/UndoShortcutFilter.h
    include/ui/ViewLayoutWidget.h
    include/ui/ViewProjection.h
    include/ui/ViewportPolicy.h
    include/ui/ViewportWidget.h
    include/ui/ViewportWindow.h
    include/ui/WorkProgressWidget.h
    include/ui/VolumeAxesWidget.h
    include/ui/VolumeInfo.h
    include/ui/VolumeLoadJob.h
    src/CameraController.cpp
    src/ColorButton.cpp
    src/ConvertDialog.cpp
    src/RenderWorker.cpp
    src/CropClipInteractor.cpp
    src/CropClipPanel.cpp
    src/DataInfoPanel.cpp
    src/DemoScene.cpp
    src/ElidedLabel.cpp
    src/ExampleFiles.cpp
    src/EventLoopLatencyProbe.cpp
    src/ExportController.cpp
    src/GpuViewportRenderer.cpp
    src/LightSphereMapping.cpp
    src/LightSphereWidget.cpp
    src/LightingPanel.cpp
    src/MainWindow.cpp
    src/MinipAdvisor.cpp
    src/MaterialPanel.cpp
    src/MeasurementsPanel.cpp
    src/MethodText.cpp
    src/MovieDialog.cpp
    src/NumberField.cpp
    src/OpenController.cpp
    src/OrientationMarker.cpp
    src/PacsController.cpp
    src/PacsDialog.cpp
    src/PacsJob.cpp
    src/PacsServerDialog.cpp
    src/PacsSettings.cpp
    src/ProjectController.cpp
    src/RecentFiles.cpp
    src/ScatteringPanel.cpp
    src/ScissorsController.cpp
    src/SceneDocument.cpp
    src/SceneFromVolume.cpp
    src/ScreenshotDialog.cpp
    src/SeriesChooserDialog.cpp
    src/SliceControls.cpp
    src/SliceView.cpp
    src/SliceWindow.cpp
    src/SpacingDialog.cpp
    src/StandardView.cpp
    src/SurfacePicker.cpp
    src/TransferFunctionEditorModel.cpp
    src/TransferFunctionPanel.cpp
    src/TransferFunctionWidget.cpp
    src/UndoShortcutFilter.cpp
    src/ViewLayoutWidget.cpp
    src/ViewProjection.cpp
    src/ViewportPolicy.cpp
    src/ViewportWidget.cpp
    src/ViewportWindow.cpp
    src/WorkProgressWidget.cpp
    src/VolumeAxesWidget.cpp
    src/VolumeLoadJob.cpp
)
set_target_properties(diaphane_ui PROPERTIES AUTOMOC ON)
target_include_directories(diaphane_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The build tree's examples (ExampleFiles.cpp looks beside the installed binary first).
target_compile_definitions(diaphane_ui PRIVATE
    DIAPHANE_EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
target_link_libraries(diaphane_ui
    PUBLIC diaphane_core diaphane_io diaphane_render Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
    PRIVATE Qt6::Concurrent diaphane_warnings)
# Projects, screenshots and movies (File menu): core/Project.h, export/ and io/ through
# diaphane_project_io.
target_link_libraries(diaphane_ui PUBLIC diaphane_export diaphane_project_io)
# File > Open from PACS (PacsDialog, PacsController): DICOM networking through core/pacs.
target_link_libraries(diaphane_ui PUBLIC diaphane_pacs)
