#include "ui/WorkProgressWidget.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <algorithm>
#include <cmath>

#include "ui/ViewportWidget.h"

namespace diaphane::ui {
namespace {

constexpr int kCancelledMessageMs = 10000;

QString capitalised(QString s) {
    if (!s.isEmpty()) s[0] = s[0].toUpper();
    return s;
}

}  // namespace

WorkProgressWidget::WorkProgressWidget(ViewportWidget* viewport, QStatusBar* statusBar)
    : QWidget(statusBar), viewport_(viewport), statusBar_(statusBar) {
    setObjectName(QStringLiteral("workProgress"));
    label_ = new QLabel(this);
    bar_ = new QProgressBar(this);
    bar_->setRange(0, 100);
    bar_->setMaximumWidth(160);
    bar_->setMaximumHeight(16);
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName(QStringLiteral("button.cancelWork"));
    cancel_->setToolTip(
        tr("Stop this work: the view keeps the image it shows; the next edit starts again."));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(label_);
    layout->addWidget(bar_);
    layout->addWidget(cancel_);
    hide();
    statusBar->addPermanentWidget(this);
    connect(viewport, &ViewportWidget::workProgress, this, &WorkProgressWidget::progress);
    connect(viewport, &ViewportWidget::workEnded, this, &WorkProgressWidget::ended);
    connect(cancel_, &QPushButton::clicked, viewport, &ViewportWidget::cancelWork);
}

void WorkProgressWidget::progress(double fraction) {
    if (!clock_.isValid()) clock_.start();
    if (clock_.elapsed() < kQuietMs) return;
    label_->setText(capitalised(viewport_->workStage()));
    bar_->setValue(int(std::lround(std::clamp(fraction, 0.0, 1.0) * 100.0)));
    setVisible(true);
}

void WorkProgressWidget::ended(bool cancelled) {
    const bool shown = isVisible();
    clock_.invalidate();
    hide();
    if (!cancelled) return;
    statusBar_->showMessage(
        tr("%1: cancelled; the view keeps the image it shows until the next edit.")
            .arg(capitalised(viewport_->workStage())),
        shown ? kCancelledMessageMs : kCancelledMessageMs / 2);
}

}  // namespace diaphane::ui
