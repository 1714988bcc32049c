#include "ui/MethodText.h"

#include <QCoreApplication>

namespace diaphane::ui {

// The table's strings are literals, so data() is null-terminated.
QString methodLabel(Method m) {
    return QCoreApplication::translate("Methods", methodInfo(m).label.data());
}

QString methodDescription(Method m) {
    return QCoreApplication::translate("Methods", methodInfo(m).description.data());
}

QString frameQuality(const RenderedFrame& f) {
    auto tr = [](const char* text) { return QCoreApplication::translate("FrameQuality", text); };
    // A cancelled coarse frame stays coarse: say so, and that no refinement comes.
    const QString more = f.cancelled ? tr(", cancelled") : f.refining ? tr(", refining") : "";
    const QString image = [&] {
        if (f.preview) return tr("preview");
        if (f.samplesPerPixel > 0) return tr("%1 samples/pixel").arg(f.samplesPerPixel) + more;
        if (f.refining || f.cancelled) {
            // A cancelled frame of the state before the edit has no coarse level of its own.
            const bool coarse =
                f.refining || !f.fluencePlan.isEmpty() || f.lightVolumeDownsample > 0;
            if (!coarse) return tr("earlier image") + more;
            if (f.method == Method::Fluence) return tr("coarse fluence") + more;
            return tr("coarse light volume (1/%1)").arg(f.lightVolumeDownsample) + more;
        }
        return tr("full quality");
    }();
    // A light volume the GPU built for the frame: what its stages took.
    return f.gpuLighting.isEmpty() ? image : image + QStringLiteral(", ") + f.gpuLighting;
}

}  // namespace diaphane::ui
