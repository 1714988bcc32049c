#pragma once
// What the loaded data is: source, patient/study/series, grid, spacing, physical size, value
// range and anything the loader warned about; for data whose file gives no modality, the one
// inferred ("Modality: MR (inferred from the value range)") with a choice of another, which
// applies the preset that suits it (undoable, saved in the project); below it the orientation
// controls (VolumeAxesWidget) for data that does not say how it lies. A label map opened as the
// volume says so, with a choice to show it as labels or as scalar values (showVolumeAs).

#include <QWidget>

class QComboBox;
class QLabel;

namespace diaphane::ui {

class SceneDocument;
class VolumeAxesWidget;

class DataInfoPanel : public QWidget {
    Q_OBJECT
public:
    explicit DataInfoPanel(SceneDocument* document, QWidget* parent = nullptr);

    /// The panel's text (for tests and copying).
    QString text() const;
    VolumeAxesWidget* axesWidget() const { return axes_; }
    /// The modality choice (hidden when the file gives the modality).
    QComboBox* modalityBox() const { return modality_; }
    /// Labels or scalar values, for a label map opened as the volume (hidden otherwise).
    QComboBox* showAsBox() const { return showAs_; }

private:
    void refresh();
    void chooseModality(int index);

    SceneDocument* document_;
    QLabel* label_;
    QWidget* modalityRow_;
    QComboBox* modality_;
    QWidget* showAsRow_;
    QComboBox* showAs_;
    VolumeAxesWidget* axes_;
};

}  // namespace diaphane::ui
