#include "ui/MinipAdvisor.h"

#include <QPushButton>
#include <QStatusBar>

#include "core/Presets.h"
#include "ui/SceneDocument.h"

namespace diaphane::ui {
namespace {

constexpr double kAirHu = -1000.0;
// Denser than lung and air: the body's soft tissue and bone, whose box the crop keeps.
constexpr double kBodyHu = -400.0;

bool isCt(const SceneDocument& doc) {
    return doc.info().modality == QStringLiteral("CT") || doc.info().units == QStringLiteral("HU");
}

}  // namespace

MinipAdvisor::MinipAdvisor(SceneDocument* document, QStatusBar* statusBar)
    : QObject(statusBar), document_(document), statusBar_(statusBar) {
    button_ = new QPushButton(tr("MinIP: lung window inside the body"), statusBar);
    button_->setObjectName(QStringLiteral("button.minipLung"));
    button_->setToolTip(
        tr("MinIP shows the darkest value on each ray: the air around the body, which this "
           "preset makes transparent. Apply the lung preset and crop to the body, so that the "
           "rays show the lungs and airways."));
    button_->setFlat(true);
    button_->hide();
    statusBar->addPermanentWidget(button_);
    connect(button_, &QPushButton::clicked, this, &MinipAdvisor::apply);
    for (auto signal : {&SceneDocument::renderSettingsChanged, &SceneDocument::sceneReplaced,
                        &SceneDocument::classificationChanged, &SceneDocument::modalityChanged}) {
        connect(document_, signal, this, &MinipAdvisor::update);
    }
    update();
}

bool MinipAdvisor::applies() const {
    if (!document_->hasVolume() || document_->scene().volume->isColor()) return false;
    if (document_->renderSettings().method != Method::MinIntensity || !isCt(*document_)) {
        return false;
    }
    if (document_->renderSettings().clipping.cropEnabled) return false;
    for (const Material& m : document_->scene().materials) {
        if (m.visible && m.opacity > 0.0f && m.membership(-850.0) > 0.1f) return false;
    }
    return true;
}

void MinipAdvisor::apply() {
    if (!document_->hasVolume()) return;
    const Volume& v = *document_->scene().volume;
    glm::dvec3 lo, hi;
    const QString text = tr("MinIP lung window");
    document_->undoStack()->beginMacro(text);
    document_->setClassification(TransferFunction{}, presetMaterials("ct-lung", v), text);
    if (!document_->renderSettings().clipping.cropEnabled && boundsAbove(v, kBodyHu, lo, hi)) {
        Clipping c = document_->renderSettings().clipping;
        c.cropEnabled = true;
        c.cropMin = lo;
        c.cropMax = hi;
        document_->setClipping(c, text);
    }
    document_->undoStack()->endMacro();
}

void MinipAdvisor::update() {
    const bool show = applies();
    if (show && button_->isHidden()) {
        statusBar_->showMessage(tr("MinIP shows the darkest value on each ray (air, %1 HU): "
                                   "nothing shows with this preset.")
                                    .arg(kAirHu),
                                10000);
    }
    button_->setVisible(show);
}

}  // namespace diaphane::ui
