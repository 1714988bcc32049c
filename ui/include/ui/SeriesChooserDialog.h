#pragma once
// Which series to load when a DICOM folder holds several: one row per series with its
// description, modality, size, spacing and any problem the loader found in its headers.

#include <QDialog>
#include <vector>

#include "io/SeriesInfo.h"

class QTreeWidget;

namespace diaphane::ui {

class SeriesChooserDialog : public QDialog {
    Q_OBJECT
public:
    SeriesChooserDialog(const std::vector<io::SeriesInfo>& series, const QString& folder,
                        QWidget* parent = nullptr);

    /// The chosen row (the largest series is preselected).
    int chosenIndex() const;
    QTreeWidget* tree() const { return tree_; }

private:
    QTreeWidget* tree_;
};

}  // namespace diaphane::ui
