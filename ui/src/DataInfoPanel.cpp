#include "ui/DataInfoPanel.h"

#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include "core/ModalityInference.h"
#include "core/Presets.h"
#include "ui/SceneDocument.h"
#include "ui/SceneFromVolume.h"
#include "ui/VolumeAxesWidget.h"

namespace diaphane::ui {
namespace {

// "Label: [combo]" on a row of its own; the row is returned, the combo set.
QWidget* comboRow(QWidget* parent, const QString& label, QComboBox** combo) {
    auto* row = new QWidget(parent);
    *combo = new QComboBox(row);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(new QLabel(label, row));
    layout->addWidget(*combo, 1);
    return row;
}

}  // namespace

DataInfoPanel::DataInfoPanel(SceneDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
    label_ = new QLabel(this);
    label_->setTextFormat(Qt::RichText);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label_->setWordWrap(true);
    label_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(label_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    modalityRow_ = comboRow(this, tr("Modality:"), &modality_);
    for (const std::string& code : modalityCodes()) {
        if (code == "XC") continue;  // colour data is colour, whatever is chosen
        modality_->addItem(QString::fromStdString(modalityTitle(code)),
                           QString::fromStdString(code));
    }
    modality_->setToolTip(
        tr("The file does not say what kind of scan this is; the modality was inferred. "
           "Choosing another applies the preset that suits it."));
    connect(modality_, &QComboBox::activated, this, &DataInfoPanel::chooseModality);
    showAsRow_ = comboRow(this, tr("Show as:"), &showAs_);
    showAs_->setObjectName(QStringLiteral("combo.showAs"));
    showAs_->addItem(tr("Labels"), int(DataKind::Labels));
    showAs_->addItem(tr("Scalar values"), int(DataKind::Scalar));
    showAs_->setToolTip(
        tr("The file holds a few integer values, as a segmentation does: shown as labels, one "
           "colour per label, or as scalar values under a preset."));
    connect(showAs_, &QComboBox::activated, this, [this](int index) {
        showVolumeAs(*document_, DataKind(showAs_->itemData(index).toInt()));
    });
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(showAsRow_);
    layout->addWidget(modalityRow_);
    layout->addWidget(scroll, 1);
    auto* orientation = new QGroupBox(tr("Orientation"), this);
    axes_ = new VolumeAxesWidget(document_, orientation);
    (new QVBoxLayout(orientation))->addWidget(axes_);
    layout->addWidget(orientation);
    connect(document_, &SceneDocument::sceneReplaced, this, &DataInfoPanel::refresh);
    connect(document_, &SceneDocument::modalityChanged, this, &DataInfoPanel::refresh);
    refresh();
}

void DataInfoPanel::chooseModality(int index) {
    if (!document_->hasVolume() || index < 0) return;
    const QString code = modality_->itemData(index).toString();
    const Volume& v = *document_->scene().volume;
    const std::string preset = choosePreset(v, code.toStdString(), document_->info().headScan);
    document_->setModality(code, presetMaterials(preset, v),
                           tr("Modality %1").arg(modality_->itemText(index)));
}

QString DataInfoPanel::text() const { return label_->text(); }

void DataInfoPanel::refresh() {
    const VolumeInfo& info = document_->info();
    const bool inferred =
        document_->hasVolume() && !info.inferredModality.isEmpty() && info.kind == DataKind::Scalar;
    modalityRow_->setVisible(inferred);
    if (inferred) modality_->setCurrentIndex(modality_->findData(info.modality));
    const bool labelMap = document_->hasVolume() && !info.labelMapReason.isEmpty();
    showAsRow_->setVisible(labelMap);
    if (labelMap) showAs_->setCurrentIndex(showAs_->findData(int(info.kind)));
    if (!document_->hasVolume()) {
        label_->setText(tr("No volume loaded."));
        return;
    }
    const Volume& v = *document_->scene().volume;
    const glm::ivec3 d = v.dims();
    const glm::dvec3 s = v.spacing();
    const glm::dvec3 size = glm::dvec3(d) * s;
    const glm::dvec2 range = v.valueRange();
    QString rows;
    auto row = [&rows](const QString& key, const QString& value) {
        if (value.isEmpty()) return;
        rows += QStringLiteral("<tr><td><b>%1</b>&nbsp;</td><td>%2</td></tr>")
                    .arg(key.toHtmlEscaped(), value.toHtmlEscaped());
    };
    row(tr("Data"), info.title);
    row(tr("Source"), info.sourcePath);
    row(tr("Format"), info.format);
    if (!info.labelMapReason.isEmpty()) {
        row(tr("Label map"), info.kind == DataKind::Labels
                                 ? tr("shown as labels (%1)").arg(info.labelMapReason)
                                 : tr("shown as scalar values (%1)").arg(info.labelMapReason));
    }
    const QString modality = QString::fromStdString(modalityTitle(info.modality.toStdString()));
    if (info.kind == DataKind::Labels && !info.labelMapReason.isEmpty()) {
        // A segmentation has no modality of its own (Show as scalar values brings it back).
    } else if (info.inferredModality.isEmpty()) {
        row(tr("Modality"), info.modality.isEmpty() ? QString() : modality);
    } else if (info.modality == info.inferredModality) {
        row(tr("Modality"), tr("%1 (inferred from %2)").arg(modality, info.modalityInferredFrom));
    } else {
        row(tr("Modality"),
            tr("%1 (chosen; inferred %2 from %3)")
                .arg(modality,
                     QString::fromStdString(modalityTitle(info.inferredModality.toStdString())),
                     info.modalityInferredFrom));
    }
    row(tr("Patient"), info.patient);
    row(tr("Study"), info.study);
    row(tr("Series"), info.series);
    row(tr("Voxels"), QStringLiteral("%1 x %2 x %3").arg(d.x).arg(d.y).arg(d.z));
    row(tr("Spacing"), QStringLiteral("%1 x %2 x %3 mm")
                           .arg(s.x, 0, 'g', 4)
                           .arg(s.y, 0, 'g', 4)
                           .arg(s.z, 0, 'g', 4));
    row(tr("Size"), QStringLiteral("%1 x %2 x %3 mm")
                        .arg(size.x, 0, 'f', 1)
                        .arg(size.y, 0, 'f', 1)
                        .arg(size.z, 0, 'f', 1));
    const std::string_view type = scalarTypeName(v.type());
    row(tr("Type"), QString::fromUtf8(type.data(), int(type.size())));
    row(tr("Values"), QStringLiteral("%1 to %2 %3")
                          .arg(range.x, 0, 'g', 6)
                          .arg(range.y, 0, 'g', 6)
                          .arg(info.units));
    row(tr("Memory"), QStringLiteral("%1 MiB").arg(double(v.byteCount()) / (1 << 20), 0, 'f', 1));
    QString html = QStringLiteral("<table>%1</table>").arg(rows);
    if (info.orientationAssumed) {
        // Left-right and head-feet may be wrong: said before anything else the loader noted.
        html += QStringLiteral("<p style=\"color:#b35c00\"><b>%1</b> %2</p>")
                    .arg(tr("Orientation unknown:").toHtmlEscaped(),
                         tr("the file does not say how the patient lies, so the axes are "
                            "assumed; the anatomy may be shown flipped or turned.")
                             .toHtmlEscaped());
    }
    if (!info.warnings.isEmpty()) {
        html += QStringLiteral("<p><b>%1</b></p><ul>").arg(tr("Loader notes"));
        for (const QString& w : info.warnings) {
            html += QStringLiteral("<li>%1</li>").arg(w.toHtmlEscaped());
        }
        html += QStringLiteral("</ul>");
    }
    label_->setText(html);
}

}  // namespace diaphane::ui
