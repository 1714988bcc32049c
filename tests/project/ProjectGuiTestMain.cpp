// project_gui_tests' main: one QApplication on the offscreen platform (the controllers and
// dialogs under test need no display and no OpenGL), settings in Qt's test locations.

#include <gtest/gtest.h>

#include <QApplication>
#include <QStandardPaths>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DiaphaneTest"));
    QApplication::setApplicationName(QStringLiteral("project_gui_tests"));
    return RUN_ALL_TESTS();
}
