#pragma once
// The materials: a list (name, colour, visibility) and the selected material's interval, optics
// (colour or tint, opacity, albedo, refractive index) and template parameters. Each change is
// one undoable edit through TransferFunctionEditorModel; only that material's templates are
// regenerated (on the render thread).

#include <QWidget>
#include <functional>

#include "core/Material.h"

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QSlider;
class QSpinBox;

namespace diaphane::ui {

class ColorButton;
class TransferFunctionEditorModel;

class MaterialPanel : public QWidget {
    Q_OBJECT
public:
    explicit MaterialPanel(TransferFunctionEditorModel* model, QWidget* parent = nullptr);

    QListWidget* list() const { return list_; }
    QDoubleSpinBox* opacityBox() const { return opacity_; }
    QDoubleSpinBox* albedoBox() const { return albedo_; }

private:
    void refreshList();
    void refreshEditor();
    void edit(const QString& what, int field, const std::function<void(Material&)>& change);

    TransferFunctionEditorModel* model_;
    QListWidget* list_;
    QWidget* editor_;
    QLineEdit* name_;
    QDoubleSpinBox* lower_;
    QDoubleSpinBox* upper_;
    QDoubleSpinBox* edge_;
    ColorButton* color_;
    QSlider* opacitySlider_;
    QDoubleSpinBox* opacity_;
    QDoubleSpinBox* albedo_;
    QDoubleSpinBox* refractive_;
    QCheckBox* visible_;
    QSpinBox* count_;
    QSpinBox* initialLights_;
    QDoubleSpinBox* threshold_;
    QSpinBox* seed_;
    QDoubleSpinBox* mergeGrid_;
    bool refreshing_ = false;
    quint64 sliderSerial_ = 0;
};

}  // namespace diaphane::ui
