// diaphane: the desktop application. Parses the command line, asks Qt for an OpenGL 4.5 core
// context (the GPU renderer's; without one the viewport falls back to the CPU renderer), builds
// the main window on the demo and runs the event loop.

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include "ui/MainWindow.h"
#include "ui/OpenController.h"

int main(int argc, char** argv) {
    QSurfaceFormat format;
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Diaphane"));
    QApplication::setApplicationName(QStringLiteral("Diaphane"));
    QApplication::setApplicationVersion(QStringLiteral(DIAPHANE_VERSION));
    // Matches the installed desktop entry (packaging/), so the window gets its icon and name.
    QGuiApplication::setDesktopFileName(QStringLiteral("org.diaphane.Diaphane"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Volume rendering with scatterer templates."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption cpu(QStringLiteral("cpu"),
                                 QStringLiteral("Render on the CPU only (no GPU renderer)."));
    const QCommandLineOption gpu(
        QStringLiteral("gpu"),
        QStringLiteral("Use the GPU renderer even on a software rasteriser (llvmpipe)."));
    const QCommandLineOption gpuLighting(
        QStringLiteral("gpu-lighting"),
        QStringLiteral("Build the light volume on the GPU as well (the default on a hardware GPU; "
                       "on a software rasteriser the CPU builds it faster)."));
    const QCommandLineOption freshLayout(QStringLiteral("default-layout"),
                                         QStringLiteral("Ignore the saved window layout."));
    parser.addOption(cpu);
    parser.addOption(gpu);
    parser.addOption(gpuLighting);
    parser.addOption(freshLayout);
    parser.addPositionalArgument(
        QStringLiteral("path"),
        QStringLiteral("A project (.diaphane), volume file or folder to open (else the demo)."),
        QStringLiteral("[path]"));
    parser.process(app);

    diaphane::ui::MainWindow::Options options;
    using Policy = diaphane::ui::ViewportWidget::GpuPolicy;
    options.gpuPolicy = parser.isSet(cpu)   ? Policy::Never
                        : parser.isSet(gpu) ? Policy::Always
                                            : Policy::Auto;
    if (parser.isSet(gpuLighting)) options.gpuLightingPolicy = Policy::Always;
    options.restoreLayout = !parser.isSet(freshLayout);
    options.openDemoProject = parser.positionalArguments().isEmpty();
    diaphane::ui::MainWindow window(options);
    window.show();
    if (!parser.positionalArguments().isEmpty()) {
        const QString path = parser.positionalArguments().front();
        QTimer::singleShot(0, &window, [&window, path] { window.openAny(path); });
    }
    return app.exec();
}
