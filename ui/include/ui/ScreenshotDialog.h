#pragma once
// File > Export Screenshot: the PNG's size (the view's, or any other, larger sizes rendered
// offscreen at full quality), a transparent background, and where to write it. The file
// dialog starts in the folder of the last screenshot.

#include <QDialog>
#include <QSize>

#include "ui/ExportOptions.h"

class QCheckBox;
class QLineEdit;
class QSpinBox;

namespace diaphane::ui {

class ScreenshotDialog : public QDialog {
    Q_OBJECT
public:
    ScreenshotDialog(QSize viewSize, QWidget* parent = nullptr);

    ScreenshotOptions options() const;
    void setOptions(const ScreenshotOptions& options);

    /// The folder screenshots were last written to (QSettings), home at first.
    static QString lastFolder();
    static void rememberFolder(const QString& file);

private:
    void browse();

    QSize viewSize_;
    QSpinBox* width_;
    QSpinBox* height_;
    QCheckBox* transparent_;
    QLineEdit* file_;
};

}  // namespace diaphane::ui
