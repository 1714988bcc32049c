#pragma once
// What the loaded data is: source, patient/study/series, grid, spacing, physical size, value
// range and anything the loader warned about.

#include <QWidget>

class QLabel;

namespace diaphane::ui {

class SceneDocument;

class DataInfoPanel : public QWidget {
    Q_OBJECT
public:
    explicit DataInfoPanel(SceneDocument* document, QWidget* parent = nullptr);

    /// The panel's text (for tests and copying).
    QString text() const;

private:
    void refresh();

    SceneDocument* document_;
    QLabel* label_;
};

}  // namespace diaphane::ui
