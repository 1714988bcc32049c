#pragma once
// What a colour (or greyscale) slice stack does not say by itself: the voxel spacing, the
// anatomical directions of the image axes, whether to blank the embedding background, and an
// optional segmentation stack.

#include <QDialog>
#include <glm/glm.hpp>

#include "io/SliceStackOptions.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace diaphane::ui {

class SpacingDialog : public QDialog {
    Q_OBJECT
public:
    explicit SpacingDialog(const QString& folder, QWidget* parent = nullptr);

    /// Millimetres between voxel centres along i (columns), j (rows), k (slices).
    glm::dvec3 spacing() const;
    io::SliceStackOptions options() const;

private:
    QDoubleSpinBox* spacing_[3];
    QComboBox* orientation_;
    QCheckBox* mask_;
    QLineEdit* segmentation_;
};

}  // namespace diaphane::ui
