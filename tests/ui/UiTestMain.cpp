// ui_tests' main: one QApplication for every test. Settings go to Qt's test locations (never the
// user's), and the default surface format asks for OpenGL 4.5 core, as the application does.
// Without a display the model tests still run on the offscreen platform and the GUI tests skip.

#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <cstdlib>

#include "UiTestSupport.h"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    const char* display = std::getenv("DISPLAY");
    diaphane::ui::test::setHaveDisplay(display && *display);
    if (!diaphane::ui::test::haveDisplay()) qputenv("QT_QPA_PLATFORM", "offscreen");
    QSurfaceFormat format;
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QSurfaceFormat::setDefaultFormat(format);
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DiaphaneTest"));
    // One settings file per process: ctest runs test cases in parallel processes, and one
    // case clearing the settings must not wipe another's saved layout or recent files.
    QApplication::setApplicationName(
        QStringLiteral("ui_tests-%1").arg(QCoreApplication::applicationPid()));
    const int rc = RUN_ALL_TESTS();
    const QString file = QSettings().fileName();
    QSettings().clear();
    QFile::remove(file);
    return rc;
}
