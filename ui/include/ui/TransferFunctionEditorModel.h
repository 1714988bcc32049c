#pragma once
// The logic of the transfer-function and material editor, in model coordinates (scalar units
// along x, opacity 0..1 along y), so tests drive it without a window (ITK-SNAP's intensity-curve
// model). The widget only converts pixels to model coordinates and paints what this model says.
//
// Three lanes share the scalar axis:
//   Curve       the opacity points of the piecewise-linear curve over the histogram
//   ColorStops  the colour stops of the transfer function's colour ramp
//   Materials   the material bands: named intervals with soft edges
// Every change is one undoable command on the SceneDocument; a drag is one undo step.

#include <QObject>
#include <QString>
#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "core/Material.h"
#include "core/TransferFunction.h"

namespace diaphane::ui {

class SceneDocument;

class TransferFunctionEditorModel : public QObject {
    Q_OBJECT
public:
    enum class Lane { Curve, ColorStops, Materials };
    enum class Part { None, OpacityPoint, ColorStop, MaterialBody, MaterialLower, MaterialUpper };
    struct Hit {
        Part part = Part::None;
        int index = -1;
        bool operator==(const Hit&) const = default;
    };
    enum class Button { Left, Right };

    explicit TransferFunctionEditorModel(SceneDocument* document, QObject* parent = nullptr);

    SceneDocument* document() const { return document_; }
    const TransferFunction& transferFunction() const;
    const std::vector<Material>& materials() const;

    /// The scalar interval the editor shows (the data range unless zoomed).
    glm::dvec2 scalarWindow() const { return window_; }
    void setScalarWindow(glm::dvec2 window);
    /// Pick radii in model units: the widget converts its pixel radius with its size.
    void setPickTolerance(double scalarUnits, double opacityUnits);
    double scalarTolerance() const { return scalarTolerance_; }

    /// What a press at (scalar, opacity) in a lane would grab.
    Hit hitTest(Lane lane, double scalar, double opacity = 0.0) const;

    // Mouse, in model coordinates. Left on a handle grabs it; left on empty curve adds a point
    // there, left on the empty colour lane adds a stop; both are then dragged. Right on a point
    // or stop removes it. Opacity points cannot pass their neighbours (indices stay stable).
    void press(Lane lane, double scalar, double opacity, Button button = Button::Left);
    void move(double scalar, double opacity);
    void release();
    bool dragging() const { return drag_.part != Part::None; }
    Hit selection() const { return selection_; }
    int selectedMaterial() const { return selectedMaterial_; }
    void selectMaterial(int index);

    // Direct edits (keyboard, buttons, tests); each is one undo step.
    /// Adds a point; with no points yet, the implicit curve (opacity 1) is first made explicit
    /// at the window's ends so that the new point changes the curve only near it.
    int addOpacityPoint(double scalar, double opacity);
    void removeOpacityPoint(int index);
    void moveOpacityPoint(int index, double scalar, double opacity);
    /// Adds a stop with the colour the ramp has there; returns its index.
    int addColorStop(double scalar);
    void removeColorStop(int index);
    void setColorStopColor(int index, glm::vec3 linearRgb);
    /// Removes the selected point or stop (Delete key).
    void removeSelected();

    /// Changes one material (its optics, interval or template parameters): one undo step, or
    /// one per run of edits with the same non-zero mergeKey (a spin box being stepped).
    void editMaterial(int index, const QString& text, quint64 mergeKey,
                      const std::function<void(Material&)>& change);
    /// Adds a material over [lower, upper] with soft edges; returns its index.
    int addMaterial(double lower, double upper);
    void removeMaterial(int index);
    /// A preset: its materials, and the transfer function reset to opacity 1 (materials decide).
    void applyPreset(const std::vector<Material>& materials, const QString& name);
    /// Colour data: `count` materials over luminance ranges holding equal shares of the
    /// non-background voxels (each a white tint, so the data's own colours show).
    void materialsFromLuminanceRanges(int count);

    /// Histogram height of a bin on a log scale, 0..1 (the editor's background).
    double histogramHeight(int bin) const;
    int histogramBins() const;

signals:
    void selectionChanged();
    void materialSelected(int index);

private:
    int opacityPointNear(double scalar, double opacity) const;
    int colorStopNear(double scalar) const;
    Hit materialNear(double scalar) const;
    void beginDrag(Hit hit, double scalar);
    void setSelection(Hit hit);

public:
    /// The material's name, or "material N" when it has none.
    QString materialLabel(int index) const;

private:
    SceneDocument* document_;
    glm::dvec2 window_{0.0, 1.0};
    double scalarTolerance_ = 0.0;
    double opacityTolerance_ = 0.03;
    Hit selection_;
    int selectedMaterial_ = -1;
    // The running drag: what is grabbed, its undo-merge serial and, for a band, where in it the
    // press was.
    Hit drag_;
    quint64 dragSerial_ = 0;
    double dragAnchor_ = 0.0;
};

}  // namespace diaphane::ui
