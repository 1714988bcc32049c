#pragma once
// File > Export Movie: a turntable (azimuth sweep, elevation swing) or camera keyframes (add the
// current view as a key; keys are spread evenly over the movie and interpolated smoothly), the
// size, frame rate and duration, and MP4 (H.264) or a folder of PNGs.

#include <QDialog>
#include <QSize>
#include <functional>

#include "ui/ExportOptions.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace diaphane::ui {

class MovieDialog : public QDialog {
    Q_OBJECT
public:
    /// currentCamera: the view "Add current view" takes.
    MovieDialog(QSize viewSize, std::function<Camera()> currentCamera, QWidget* parent = nullptr);

    MovieOptions options() const;
    void setOptions(const MovieOptions& options);

    /// Appends the current view as a keyframe (what the button does).
    void addCurrentView();

    static QString lastFolder();
    static void rememberFolder(const QString& path);

private:
    void browse();
    void refresh();

    std::function<Camera()> currentCamera_;
    std::vector<Camera> keys_;
    QRadioButton* turntable_;
    QRadioButton* keyframes_;
    QDoubleSpinBox* sweep_;
    QDoubleSpinBox* swing_;
    QListWidget* keyList_;
    QPushButton* removeKey_;
    QSpinBox* width_;
    QSpinBox* height_;
    QDoubleSpinBox* fps_;
    QDoubleSpinBox* duration_;
    QLabel* frames_;
    QComboBox* format_;
    QLineEdit* out_;
    QPushButton* ok_;
};

}  // namespace diaphane::ui
