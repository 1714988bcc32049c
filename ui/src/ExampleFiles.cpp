#include "ui/ExampleFiles.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace diaphane::ui {

QString examplesDir() {
    QStringList candidates;
    const QString env = qEnvironmentVariable("DIAPHANE_EXAMPLES_DIR");
    if (!env.isEmpty()) candidates << env;
    candidates << QDir(QCoreApplication::applicationDirPath())
                      .absoluteFilePath(QStringLiteral("../share/diaphane/examples"));
    candidates << QStringLiteral(DIAPHANE_EXAMPLES_SOURCE_DIR);
    for (const QString& dir : candidates) {
        if (QFileInfo(dir).isDir()) return QDir(dir).canonicalPath();
    }
    return {};
}

QStringList exampleProjects() {
    const QString dir = examplesDir();
    if (dir.isEmpty()) return {};
    QStringList out;
    const QDir d(dir);
    for (const QString& name :
         d.entryList({QStringLiteral("*.diaphane")}, QDir::Files, QDir::Name)) {
        out << d.absoluteFilePath(name);
    }
    return out;
}

bool isShippedExample(const QString& projectFile) {
    const QFileInfo file(projectFile);
    if (!file.exists()) return false;
    const QString folder = file.absoluteDir().canonicalPath();
    const QStringList shipped = {
        examplesDir(), QDir(QStringLiteral(DIAPHANE_EXAMPLES_SOURCE_DIR)).canonicalPath(),
        QDir(QCoreApplication::applicationDirPath())
            .absoluteFilePath(QStringLiteral("../share/diaphane/examples"))};
    for (const QString& dir : shipped) {
        const QString canonical = QDir(dir).canonicalPath();
        if (!canonical.isEmpty() && folder == canonical) return true;
    }
    return !file.isWritable();
}

QString demoProject() {
    const QString dir = examplesDir();
    if (dir.isEmpty()) return {};
    const QString file = QDir(dir).absoluteFilePath(QStringLiteral("chest-ct.diaphane"));
    return QFileInfo::exists(file) ? file : QString();
}

}  // namespace diaphane::ui
