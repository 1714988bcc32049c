#include "ui/SeriesChooserDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace diaphane::ui {

SeriesChooserDialog::SeriesChooserDialog(const std::vector<io::SeriesInfo>& series,
                                         const QString& folder, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Choose a series"));
    tree_ = new QTreeWidget(this);
    tree_->setRootIsDecorated(false);
    tree_->setHeaderLabels({tr("Series"), tr("Modality"), tr("Images"), tr("Size"), tr("Spacing"),
                            tr("Patient"), tr("Note")});
    std::size_t largest = 0;
    int largestRow = 0;
    for (std::size_t i = 0; i < series.size(); ++i) {
        const io::SeriesInfo& s = series[i];
        auto* item = new QTreeWidgetItem(tree_);
        QString title = QString::fromStdString(s.description);
        if (s.seriesNumber) title = QStringLiteral("%1: %2").arg(s.seriesNumber).arg(title);
        item->setText(0, title);
        item->setText(1, QString::fromStdString(s.modality));
        item->setText(2, QString::number(s.frameCount ? s.frameCount : s.fileCount));
        item->setText(3, QStringLiteral("%1 x %2 x %3").arg(s.dims.x).arg(s.dims.y).arg(s.dims.z));
        item->setText(4, QStringLiteral("%1 x %2 x %3 mm")
                             .arg(s.spacing.x, 0, 'g', 3)
                             .arg(s.spacing.y, 0, 'g', 3)
                             .arg(s.spacing.z, 0, 'g', 3));
        item->setText(5, QString::fromStdString(s.patientName));
        item->setText(6, QString::fromStdString(s.problem));
        if (!s.problem.empty()) item->setForeground(6, QColor(200, 90, 40));
        const std::size_t voxels = std::size_t(s.dims.x) * s.dims.y * s.dims.z;
        if (voxels > largest) {
            largest = voxels;
            largestRow = int(i);
        }
    }
    tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    tree_->setCurrentItem(tree_->topLevelItem(largestRow));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(tree_, &QTreeWidget::itemDoubleClicked, this, &QDialog::accept);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(
        tr("%1 holds %2 series. Which one should be opened?").arg(folder).arg(series.size()),
        this));
    layout->addWidget(tree_);
    layout->addWidget(buttons);
    resize(760, 320);
}

int SeriesChooserDialog::chosenIndex() const {
    return tree_->indexOfTopLevelItem(tree_->currentItem());
}

}  // namespace diaphane::ui
