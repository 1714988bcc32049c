#include "ui/RecentFiles.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

namespace diaphane::ui {
namespace {

const char* kRecentKey = "files/recent";
const char* kLastFolderKey = "files/lastFolder";

}  // namespace

QStringList RecentFiles::entries() {
    QStringList out;
    for (const QString& p : QSettings().value(kRecentKey).toStringList()) {
        if (QFileInfo::exists(p)) out << p;
    }
    return out;
}

void RecentFiles::add(const QString& path) {
    const QString clean = QFileInfo(path).absoluteFilePath();
    QStringList list = QSettings().value(kRecentKey).toStringList();
    list.removeAll(clean);
    list.prepend(clean);
    while (list.size() > kMaxEntries) list.removeLast();
    QSettings().setValue(kRecentKey, list);
    const QFileInfo info(clean);
    setLastFolder(info.isDir() ? info.absolutePath() : info.absoluteDir().absolutePath());
}

void RecentFiles::clear() { QSettings().remove(kRecentKey); }

QString RecentFiles::lastFolder() {
    const QString folder = QSettings().value(kLastFolderKey).toString();
    return !folder.isEmpty() && QFileInfo(folder).isDir() ? folder : QDir::homePath();
}

void RecentFiles::setLastFolder(const QString& folder) {
    QSettings().setValue(kLastFolderKey, folder);
}

}  // namespace diaphane::ui
