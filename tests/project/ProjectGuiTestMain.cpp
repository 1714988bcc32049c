// project_gui_tests' main: one QApplication on the offscreen platform (the controllers and
// dialogs under test need no display and no OpenGL), settings in Qt's test locations.

#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QSettings>
#include <QStandardPaths>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DiaphaneTest"));
    // One settings file per process: ctest runs test cases in parallel processes, and one
    // case clearing the settings must not wipe another's saved layout or recent files.
    QApplication::setApplicationName(
        QStringLiteral("project_gui_tests-%1").arg(QCoreApplication::applicationPid()));
    const int rc = RUN_ALL_TESTS();
    const QString file = QSettings().fileName();
    QSettings().clear();
    QFile::remove(file);
    return rc;
}
