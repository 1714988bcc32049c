#include "ui/TransferFunctionEditorModel.h"

#include <algorithm>
#include <cmath>

#include "ui/SceneDocument.h"

namespace diaphane::ui {
namespace {

// Luminance below this is the black (masked) background of colour data, as in the colour preset.
constexpr double kColorBackgroundLuminance = 14.0;

}  // namespace

TransferFunctionEditorModel::TransferFunctionEditorModel(SceneDocument* document, QObject* parent)
    : QObject(parent), document_(document) {
    auto reset = [this] {
        window_ = document_->scalarRange();
        scalarTolerance_ = 0.01 * (window_.y - window_.x);
        drag_ = {};
        selectedMaterial_ = document_->scene().materials.empty() ? -1 : 0;
        setSelection({});
        emit materialSelected(selectedMaterial_);
    };
    connect(document_, &SceneDocument::sceneReplaced, this, reset);
    // Undo may remove the selected point or material.
    connect(document_, &SceneDocument::classificationChanged, this, [this] {
        const int points = int(transferFunction().opacityPoints().size());
        const int stops = int(transferFunction().colorStops().size());
        const int mats = int(materials().size());
        const bool stale = (selection_.part == Part::OpacityPoint && selection_.index >= points) ||
                           (selection_.part == Part::ColorStop && selection_.index >= stops);
        if (stale) setSelection({});
        if (selectedMaterial_ >= mats) selectMaterial(mats - 1);
    });
    reset();
}

const TransferFunction& TransferFunctionEditorModel::transferFunction() const {
    return document_->scene().transferFunction;
}

const std::vector<Material>& TransferFunctionEditorModel::materials() const {
    return document_->scene().materials;
}

void TransferFunctionEditorModel::setScalarWindow(glm::dvec2 window) {
    if (!(window.y > window.x)) return;
    window_ = window;
}

void TransferFunctionEditorModel::setPickTolerance(double scalarUnits, double opacityUnits) {
    scalarTolerance_ = std::max(scalarUnits, 0.0);
    opacityTolerance_ = std::max(opacityUnits, 0.0);
}

int TransferFunctionEditorModel::opacityPointNear(double scalar, double opacity) const {
    const auto& points = transferFunction().opacityPoints();
    int best = -1;
    double bestDistance = 1.0;  // inside the tolerance ellipse
    for (int i = 0; i < int(points.size()); ++i) {
        const double ds = (points[i].scalar - scalar) / std::max(scalarTolerance_, 1e-12);
        const double dy =
            (double(points[i].opacity) - opacity) / std::max(opacityTolerance_, 1e-12);
        const double d = ds * ds + dy * dy;
        if (d <= bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return best;
}

int TransferFunctionEditorModel::colorStopNear(double scalar) const {
    const auto& stops = transferFunction().colorStops();
    int best = -1;
    double bestDistance = scalarTolerance_;
    for (int i = 0; i < int(stops.size()); ++i) {
        const double d = std::abs(stops[i].scalar - scalar);
        if (d <= bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return best;
}

TransferFunctionEditorModel::Hit TransferFunctionEditorModel::materialNear(double scalar) const {
    const auto& mats = materials();
    // Edges first (they are thin targets), then the narrowest band containing the scalar.
    Hit best;
    double bestDistance = scalarTolerance_;
    for (int i = 0; i < int(mats.size()); ++i) {
        const double dl = std::abs(mats[i].lower - scalar), du = std::abs(mats[i].upper - scalar);
        if (dl <= bestDistance) {
            bestDistance = dl;
            best = {Part::MaterialLower, i};
        }
        if (du <= bestDistance) {
            bestDistance = du;
            best = {Part::MaterialUpper, i};
        }
    }
    if (best.part != Part::None) return best;
    double narrowest = INFINITY;
    for (int i = 0; i < int(mats.size()); ++i) {
        if (scalar >= mats[i].lower && scalar <= mats[i].upper &&
            mats[i].upper - mats[i].lower < narrowest) {
            narrowest = mats[i].upper - mats[i].lower;
            best = {Part::MaterialBody, i};
        }
    }
    return best;
}

TransferFunctionEditorModel::Hit TransferFunctionEditorModel::hitTest(Lane lane, double scalar,
                                                                      double opacity) const {
    switch (lane) {
        case Lane::Curve: {
            const int i = opacityPointNear(scalar, opacity);
            return i >= 0 ? Hit{Part::OpacityPoint, i} : Hit{};
        }
        case Lane::ColorStops: {
            const int i = colorStopNear(scalar);
            return i >= 0 ? Hit{Part::ColorStop, i} : Hit{};
        }
        case Lane::Materials:
            return materialNear(scalar);
    }
    return {};
}

void TransferFunctionEditorModel::setSelection(Hit hit) {
    if (hit == selection_) return;
    selection_ = hit;
    emit selectionChanged();
}

void TransferFunctionEditorModel::selectMaterial(int index) {
    if (index < -1 || index >= int(materials().size())) index = -1;
    if (index == selectedMaterial_) return;
    selectedMaterial_ = index;
    emit materialSelected(index);
}

void TransferFunctionEditorModel::beginDrag(Hit hit, double scalar) {
    drag_ = hit;
    dragAnchor_ = scalar;
}

void TransferFunctionEditorModel::press(Lane lane, double scalar, double opacity, Button button) {
    if (dragging()) release();
    const Hit hit = hitTest(lane, scalar, opacity);
    if (button == Button::Right) {
        if (hit.part == Part::OpacityPoint) removeOpacityPoint(hit.index);
        if (hit.part == Part::ColorStop) removeColorStop(hit.index);
        return;
    }
    dragSerial_ = document_->beginGesture();
    if (hit.part != Part::None) {
        if (hit.part == Part::OpacityPoint || hit.part == Part::ColorStop) setSelection(hit);
        if (hit.part == Part::MaterialBody || hit.part == Part::MaterialLower ||
            hit.part == Part::MaterialUpper) {
            selectMaterial(hit.index);
        }
        beginDrag(hit, scalar);
        return;
    }
    opacity = std::clamp(opacity, 0.0, 1.0);
    if (lane == Lane::Curve) {
        TransferFunction tf = transferFunction();
        if (tf.opacityPoints().empty()) {
            tf.setOpacityPoints({{window_.x, 1.0f}, {window_.y, 1.0f}});
        }
        const int index = tf.addOpacityPoint({scalar, float(opacity)});
        document_->setTransferFunction(tf, tr("Add opacity point"), dragSerial_);
        setSelection({Part::OpacityPoint, index});
        beginDrag({Part::OpacityPoint, index}, scalar);
    } else if (lane == Lane::ColorStops) {
        TransferFunction tf = transferFunction();
        const int index = tf.addColorStop({scalar, tf.colorAt(scalar)});
        document_->setTransferFunction(tf, tr("Add colour stop"), dragSerial_);
        setSelection({Part::ColorStop, index});
        beginDrag({Part::ColorStop, index}, scalar);
    } else {
        // An empty place in the material lane: nothing to grab.
        document_->endGesture();
        dragSerial_ = 0;
    }
}

void TransferFunctionEditorModel::move(double scalar, double opacity) {
    if (!dragging()) return;
    const double span = window_.y - window_.x;
    const double eps = 1e-4 * span;
    switch (drag_.part) {
        case Part::OpacityPoint: {
            TransferFunction tf = transferFunction();
            std::vector<OpacityPoint> points = tf.opacityPoints();
            const int i = drag_.index;
            if (i < 0 || i >= int(points.size())) return;
            const double lo = i > 0 ? points[i - 1].scalar + eps : -INFINITY;
            const double hi = i + 1 < int(points.size()) ? points[i + 1].scalar - eps : INFINITY;
            points[i].scalar = std::clamp(scalar, std::min(lo, hi), std::max(lo, hi));
            points[i].opacity = float(std::clamp(opacity, 0.0, 1.0));
            tf.setOpacityPoints(points);
            document_->setTransferFunction(tf, tr("Move opacity point"), dragSerial_);
            break;
        }
        case Part::ColorStop: {
            TransferFunction tf = transferFunction();
            std::vector<ColorStop> stops = tf.colorStops();
            const int i = drag_.index;
            if (i < 0 || i >= int(stops.size())) return;
            const double lo = i > 0 ? stops[i - 1].scalar + eps : -INFINITY;
            const double hi = i + 1 < int(stops.size()) ? stops[i + 1].scalar - eps : INFINITY;
            stops[i].scalar = std::clamp(scalar, std::min(lo, hi), std::max(lo, hi));
            tf.setColorStops(stops);
            document_->setTransferFunction(tf, tr("Move colour stop"), dragSerial_);
            break;
        }
        case Part::MaterialLower:
        case Part::MaterialUpper:
        case Part::MaterialBody: {
            const int i = drag_.index;
            if (i < 0 || i >= int(materials().size())) return;
            Material m = materials()[std::size_t(i)];
            const double minWidth = 1e-3 * span;
            QString text;
            if (drag_.part == Part::MaterialLower) {
                m.lower = std::min(scalar, m.upper - minWidth);
                text = tr("Move lower edge of %1").arg(materialLabel(i));
            } else if (drag_.part == Part::MaterialUpper) {
                m.upper = std::max(scalar, m.lower + minWidth);
                text = tr("Move upper edge of %1").arg(materialLabel(i));
            } else {
                const double shift = scalar - dragAnchor_;
                m.lower += shift;
                m.upper += shift;
                dragAnchor_ = scalar;
                text = tr("Move %1").arg(materialLabel(i));
            }
            document_->setMaterial(i, m, text, dragSerial_);
            break;
        }
        case Part::None:
            break;
    }
}

void TransferFunctionEditorModel::release() {
    if (!dragging()) return;
    drag_ = {};
    dragSerial_ = 0;
    document_->endGesture();
}

int TransferFunctionEditorModel::addOpacityPoint(double scalar, double opacity) {
    TransferFunction tf = transferFunction();
    if (tf.opacityPoints().empty()) tf.setOpacityPoints({{window_.x, 1.0f}, {window_.y, 1.0f}});
    const int index = tf.addOpacityPoint({scalar, float(std::clamp(opacity, 0.0, 1.0))});
    document_->setTransferFunction(tf, tr("Add opacity point"));
    setSelection({Part::OpacityPoint, index});
    return index;
}

void TransferFunctionEditorModel::removeOpacityPoint(int index) {
    TransferFunction tf = transferFunction();
    if (index < 0 || index >= int(tf.opacityPoints().size())) return;
    tf.removeOpacityPoint(index);
    setSelection({});
    document_->setTransferFunction(tf, tr("Remove opacity point"));
}

void TransferFunctionEditorModel::moveOpacityPoint(int index, double scalar, double opacity) {
    if (index < 0 || index >= int(transferFunction().opacityPoints().size())) return;
    // A one-step drag, so the neighbour clamping is the same as with the mouse.
    dragSerial_ = document_->beginGesture();
    beginDrag({Part::OpacityPoint, index}, scalar);
    move(scalar, opacity);
    release();
}

int TransferFunctionEditorModel::addColorStop(double scalar) {
    TransferFunction tf = transferFunction();
    const int index = tf.addColorStop({scalar, tf.colorAt(scalar)});
    document_->setTransferFunction(tf, tr("Add colour stop"));
    setSelection({Part::ColorStop, index});
    return index;
}

void TransferFunctionEditorModel::removeColorStop(int index) {
    TransferFunction tf = transferFunction();
    if (index < 0 || index >= int(tf.colorStops().size())) return;
    tf.removeColorStop(index);
    setSelection({});
    document_->setTransferFunction(tf, tr("Remove colour stop"));
}

void TransferFunctionEditorModel::setColorStopColor(int index, glm::vec3 linearRgb) {
    TransferFunction tf = transferFunction();
    std::vector<ColorStop> stops = tf.colorStops();
    if (index < 0 || index >= int(stops.size())) return;
    stops[std::size_t(index)].color = glm::clamp(linearRgb, glm::vec3(0.0f), glm::vec3(1.0f));
    tf.setColorStops(stops);
    document_->setTransferFunction(tf, tr("Change colour stop"));
}

void TransferFunctionEditorModel::removeSelected() {
    if (selection_.part == Part::OpacityPoint)
        removeOpacityPoint(selection_.index);
    else if (selection_.part == Part::ColorStop)
        removeColorStop(selection_.index);
}

QString TransferFunctionEditorModel::materialLabel(int index) const {
    const auto& mats = materials();
    if (index >= 0 && index < int(mats.size()) && !mats[std::size_t(index)].name.empty()) {
        return QString::fromStdString(mats[std::size_t(index)].name);
    }
    return tr("material %1").arg(index + 1);
}

void TransferFunctionEditorModel::editMaterial(int index, const QString& text, quint64 mergeKey,
                                               const std::function<void(Material&)>& change) {
    if (index < 0 || index >= int(materials().size())) return;
    Material m = materials()[std::size_t(index)];
    change(m);
    document_->setMaterial(index, m, text, mergeKey);
}

int TransferFunctionEditorModel::addMaterial(double lower, double upper) {
    if (upper < lower) std::swap(lower, upper);
    std::vector<Material> mats = materials();
    Material m;
    m.name = tr("material %1").arg(mats.size() + 1).toStdString();
    m.lower = lower;
    m.upper = upper;
    m.edge = 0.1 * (upper - lower);
    m.opacity = 0.3f;
    // Distinct hues for successive materials (golden-ratio steps), as the label tables do.
    const float h = std::fmod(0.13f + 0.618034f * float(mats.size()), 1.0f);
    const glm::vec3 k = glm::abs(
        glm::fract(glm::vec3(h) + glm::vec3(1.0f, 2.0f / 3.0f, 1.0f / 3.0f)) * 6.0f - 3.0f);
    m.color = glm::mix(glm::vec3(1.0f), glm::clamp(k - 1.0f, 0.0f, 1.0f), 0.6f);
    mats.push_back(m);
    document_->setMaterials(mats, tr("Add material"));
    selectMaterial(int(mats.size()) - 1);
    return int(mats.size()) - 1;
}

void TransferFunctionEditorModel::removeMaterial(int index) {
    std::vector<Material> mats = materials();
    if (index < 0 || index >= int(mats.size())) return;
    const QString label = materialLabel(index);
    mats.erase(mats.begin() + index);
    document_->setMaterials(mats, tr("Remove %1").arg(label));
    selectMaterial(std::min(index, int(mats.size()) - 1));
}

void TransferFunctionEditorModel::applyPreset(const std::vector<Material>& materials,
                                              const QString& name) {
    document_->setClassification(TransferFunction{}, materials, tr("Apply preset %1").arg(name));
    selectMaterial(materials.empty() ? -1 : 0);
}

void TransferFunctionEditorModel::materialsFromLuminanceRanges(int count) {
    const Histogram& h = document_->histogram();
    if (count < 1 || h.counts.empty()) return;
    const double width = h.binWidth();
    std::uint64_t total = 0;
    for (std::size_t b = 0; b < h.counts.size(); ++b) {
        if (h.lower + (double(b) + 1.0) * width > kColorBackgroundLuminance) total += h.counts[b];
    }
    if (total == 0) return;
    std::vector<double> bounds = {std::max(h.lower, kColorBackgroundLuminance)};
    std::uint64_t sum = 0;
    std::size_t next = 1;
    for (std::size_t b = 0; b < h.counts.size() && next < std::size_t(count); ++b) {
        if (h.lower + (double(b) + 1.0) * width <= kColorBackgroundLuminance) continue;
        sum += h.counts[b];
        if (double(sum) >= double(total) * double(next) / count) {
            const double edge = h.lower + (double(b) + 1.0) * width;
            if (edge > bounds.back()) bounds.push_back(edge);
            ++next;
        }
    }
    bounds.push_back(h.upper);
    std::vector<Material> mats;
    for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
        Material m;
        m.lower = bounds[i];
        m.upper = bounds[i + 1];
        m.name =
            tr("luminance %1-%2").arg(std::lround(m.lower)).arg(std::lround(m.upper)).toStdString();
        m.edge = std::min(6.0, 0.25 * (m.upper - m.lower));
        m.opacity = 0.3f;
        m.color = glm::vec3(1.0f);
        mats.push_back(m);
    }
    document_->setClassification(TransferFunction{}, mats,
                                 tr("Materials from %1 luminance ranges").arg(mats.size()));
    selectMaterial(0);
}

int TransferFunctionEditorModel::histogramBins() const {
    return int(document_->histogram().counts.size());
}

double TransferFunctionEditorModel::histogramHeight(int bin) const {
    const auto& counts = document_->histogram().counts;
    if (bin < 0 || bin >= int(counts.size())) return 0.0;
    const std::uint64_t top = *std::max_element(counts.begin(), counts.end());
    if (top == 0) return 0.0;
    return std::log1p(double(counts[std::size_t(bin)])) / std::log1p(double(top));
}

}  // namespace diaphane::ui
