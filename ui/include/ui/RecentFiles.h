#pragma once
// The recently opened files and folders and the last folder a file dialog was in, kept in
// QSettings so they survive restarts.

#include <QString>
#include <QStringList>

namespace diaphane::ui {

class RecentFiles {
public:
    static constexpr int kMaxEntries = 8;

    /// Most recent first; entries that no longer exist are dropped.
    static QStringList entries();
    /// Puts path first (once) and remembers its folder as the last folder.
    static void add(const QString& path);
    static void clear();
    /// The folder to start a file dialog in (home when none is remembered).
    static QString lastFolder();
    static void setLastFolder(const QString& folder);
};

}  // namespace diaphane::ui
