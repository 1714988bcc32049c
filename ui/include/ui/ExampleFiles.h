#pragma once
// Where the shipped examples are (resources/examples, installed as share/diaphane/examples):
// the real CT the application starts on and what Help > Examples offers.

#include <QString>
#include <QStringList>

namespace diaphane::ui {

/// The examples folder: $DIAPHANE_EXAMPLES_DIR, else share/diaphane/examples beside the
/// installed binary, else the source tree's resources/examples (a build tree); empty when none
/// exists.
QString examplesDir();

/// The example projects (*.diaphane) in examplesDir(), sorted by name.
QStringList exampleProjects();

/// Whether a project file is a shipped example (in examplesDir(), the source tree's
/// resources/examples or the installed share/diaphane/examples) or one that cannot be
/// written: it opens as an untitled project made from it, so that Save asks where to save
/// rather than overwriting it.
bool isShippedExample(const QString& projectFile);

/// The project the application starts on (the real chest CT); empty when it is not there.
QString demoProject();

}  // namespace diaphane::ui
