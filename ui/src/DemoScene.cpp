#include "ui/DemoScene.h"

#include <QCoreApplication>

#include "core/Phantoms.h"

namespace diaphane::ui {

DemoScene makeDemoScene(int size) {
    DemoScene demo;
    PhantomOptions options;
    options.color = true;
    options.size = size;
    demo.scene = makePhantom("head", options);
    demo.settings.method = Method::Templates;
    demo.info.title = QCoreApplication::translate("DemoScene", "Demo: colour head phantom");
    demo.info.format = QCoreApplication::translate("DemoScene", "built-in phantom");
    demo.info.kind = DataKind::Color;
    demo.info.units = QCoreApplication::translate("DemoScene", "luminance");
    return demo;
}

}  // namespace diaphane::ui
