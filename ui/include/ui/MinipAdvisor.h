#pragma once
// A minimum intensity projection shows the darkest value on each ray. On a CT that is the air
// around the body, which every CT preset but the lung one makes transparent, and even the lung
// preset shows nothing while the rays also cross outside air. When the user picks MinIP on CT
// data, the status bar offers one click that applies the lung preset and crops the volume to
// the body (the box of voxels denser than -400 HU), so that the rays start inside the chest and
// their minimum is the lungs and airways. One undo step.

#include <QObject>

class QPushButton;
class QStatusBar;

namespace diaphane::ui {

class SceneDocument;

class MinipAdvisor : public QObject {
    Q_OBJECT
public:
    MinipAdvisor(SceneDocument* document, QStatusBar* statusBar);

    /// The status bar's button ("Lung window inside the body"); shown while it applies.
    QPushButton* button() const { return button_; }
    /// Whether the advice applies to the document now (MinIP on CT data whose preset leaves
    /// air transparent, not yet cropped to the body).
    bool applies() const;
    /// Applies the lung preset and the crop to the body (one undo step).
    void apply();

private:
    void update();

    SceneDocument* document_;
    QStatusBar* statusBar_;
    QPushButton* button_;
};

}  // namespace diaphane::ui
