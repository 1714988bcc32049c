#include "ui/StandardView.h"

#include <QCoreApplication>

namespace diaphane::ui {

QString standardViewName(StandardView view) {
    switch (view) {
        case StandardView::Anterior:
            return QCoreApplication::translate("StandardView", "Anterior");
        case StandardView::Posterior:
            return QCoreApplication::translate("StandardView", "Posterior");
        case StandardView::Left:
            return QCoreApplication::translate("StandardView", "Left");
        case StandardView::Right:
            return QCoreApplication::translate("StandardView", "Right");
        case StandardView::Superior:
            return QCoreApplication::translate("StandardView", "Superior");
        case StandardView::Inferior:
            return QCoreApplication::translate("StandardView", "Inferior");
    }
    return {};
}

}  // namespace diaphane::ui
