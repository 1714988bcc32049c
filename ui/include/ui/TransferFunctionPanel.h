#pragma once
// The transfer-function dock: the canvas, presets (CT bone, CT skin, CT lung, MR, colour,
// generic scalar, from core/Presets.h), and for colour data materials from luminance ranges or
// from a label volume.

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace diaphane::ui {

class TransferFunctionEditorModel;
class TransferFunctionWidget;

class TransferFunctionPanel : public QWidget {
    Q_OBJECT
public:
    explicit TransferFunctionPanel(TransferFunctionEditorModel* model, QWidget* parent = nullptr);

    TransferFunctionWidget* canvas() const { return canvas_; }
    QComboBox* presetBox() const { return presets_; }
    /// Applies the preset named as in core's presetNames() ("ct-bone", ...).
    void applyPreset(const QString& name);

signals:
    void labelVolumeRequested();
    void materialActivated(int index);

private:
    void refresh();

    TransferFunctionEditorModel* model_;
    TransferFunctionWidget* canvas_;
    QComboBox* presets_;
    QLabel* readout_;
    QSpinBox* luminanceCount_;
    QPushButton* luminance_;
    QPushButton* labels_;
};

}  // namespace diaphane::ui
