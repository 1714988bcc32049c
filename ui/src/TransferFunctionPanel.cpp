#include "ui/TransferFunctionPanel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QVBoxLayout>
#include <exception>

#include "core/Presets.h"
#include "ui/NumberField.h"
#include "ui/SceneDocument.h"
#include "ui/TransferFunctionEditorModel.h"
#include "ui/TransferFunctionWidget.h"

namespace diaphane::ui {
namespace {

QString presetTitle(const std::string& name) {
    if (name == "ct-bone") return QObject::tr("CT: bone, soft tissue, fat");
    if (name == "ct-skin") return QObject::tr("CT: skin and bone");
    if (name == "ct-lung") return QObject::tr("CT: lungs and airways");
    if (name == "mr-brain") return QObject::tr("MR: brain");
    if (name == "mr-body") return QObject::tr("MR: body");
    if (name == "pet") return QObject::tr("PET: hot spots");
    if (name == "color") return QObject::tr("Colour: all tissue");
    if (name == "scalar") return QObject::tr("Other scalar: foreground");
    return QString::fromStdString(name);
}

}  // namespace

TransferFunctionPanel::TransferFunctionPanel(TransferFunctionEditorModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
    canvas_ = new TransferFunctionWidget(model_, this);
    presets_ = new QComboBox(this);
    for (const std::string& name : presetNames()) {
        presets_->addItem(presetTitle(name), QString::fromStdString(name));
    }
    auto* apply = new QPushButton(tr("Apply preset"), this);
    auto* fullRange = new QPushButton(tr("Full range"), this);
    fullRange->setToolTip(tr("Show the whole scalar range (the wheel zooms)"));
    auto* resetCurve = new QPushButton(tr("Flat curve"), this);
    resetCurve->setToolTip(tr("Remove all opacity points and colour stops"));
    readout_ = new QLabel(this);
    readout_->setMinimumWidth(160);
    luminanceCount_ = makeIntField(this, 1, 8);
    luminanceCount_->setValue(3);
    luminanceCount_->setPrefix(tr("into "));
    luminance_ = new QPushButton(tr("Materials from luminance"), this);
    luminance_->setToolTip(
        tr("Colour data: split the tissue luminance into ranges of equal "
           "voxel counts, one material each"));
    labels_ = new QPushButton(tr("Materials from label volume..."), this);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Preset"), this));
    top->addWidget(presets_);
    top->addWidget(apply);
    top->addSpacing(12);
    top->addWidget(fullRange);
    top->addWidget(resetCurve);
    top->addStretch(1);
    top->addWidget(readout_);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(luminance_);
    bottom->addWidget(luminanceCount_);
    bottom->addWidget(labels_);
    bottom->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addWidget(canvas_, 1);
    layout->addLayout(bottom);

    connect(apply, &QPushButton::clicked, this,
            [this] { applyPreset(presets_->currentData().toString()); });
    connect(fullRange, &QPushButton::clicked, this, [this] {
        model_->setScalarWindow(model_->document()->scalarRange());
        canvas_->update();
    });
    connect(resetCurve, &QPushButton::clicked, this, [this] {
        model_->document()->setTransferFunction(TransferFunction{}, tr("Flat curve"));
    });
    connect(luminance_, &QPushButton::clicked, this,
            [this] { model_->materialsFromLuminanceRanges(luminanceCount_->value()); });
    connect(labels_, &QPushButton::clicked, this, &TransferFunctionPanel::labelVolumeRequested);
    connect(canvas_, &TransferFunctionWidget::hoverText, readout_, &QLabel::setText);
    connect(canvas_, &TransferFunctionWidget::materialActivated, this,
            &TransferFunctionPanel::materialActivated);
    connect(model_->document(), &SceneDocument::sceneReplaced, this,
            &TransferFunctionPanel::refresh);
    connect(model_->document(), &SceneDocument::modalityChanged, this,
            &TransferFunctionPanel::refresh);
    refresh();
}

void TransferFunctionPanel::applyPreset(const QString& name) {
    const SceneDocument* doc = model_->document();
    if (!doc->hasVolume()) return;
    const std::string why = presetMismatch(name.toStdString(), *doc->scene().volume,
                                           doc->info().modality.toStdString());
    if (!why.empty()) {
        QMessageBox::warning(
            this, tr("Preset"),
            tr("%1 does not fit this data: %2")
                .arg(presetTitle(name.toStdString()), QString::fromStdString(why)));
        return;
    }
    try {
        model_->applyPreset(presetMaterials(name.toStdString(), *doc->scene().volume),
                            presetTitle(name.toStdString()));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Preset"), QString::fromUtf8(e.what()));
    }
}

void TransferFunctionPanel::refresh() {
    const SceneDocument* doc = model_->document();
    const bool color = doc->hasVolume() && doc->scene().volume->isColor();
    luminance_->setEnabled(color);
    luminanceCount_->setEnabled(color);
    // Presets that do not fit the data are shown greyed, with the reason as their tooltip.
    auto* items = qobject_cast<QStandardItemModel*>(presets_->model());
    for (int i = 0; items && i < presets_->count(); ++i) {
        const std::string why =
            doc->hasVolume()
                ? presetMismatch(presets_->itemData(i).toString().toStdString(),
                                 *doc->scene().volume, doc->info().modality.toStdString())
                : std::string();
        if (QStandardItem* item = items->item(i)) {
            item->setEnabled(why.empty());
            item->setToolTip(QString::fromStdString(why));
        }
    }
    if (doc->hasVolume()) {
        const std::string chosen = choosePreset(
            *doc->scene().volume, doc->info().modality.toStdString(), doc->info().headScan);
        presets_->setCurrentIndex(presets_->findData(QString::fromStdString(chosen)));
    }
}

}  // namespace diaphane::ui
