#include "core/RenderSettings.h"

namespace diaphane {

std::string_view methodName(Method m) {
    switch (m) {
        case Method::Unlit:
            return "unlit";
        case Method::Phong:
            return "phong";
        case Method::Shadow:
            return "shadow";
        case Method::Templates:
            return "templates";
        case Method::PathTrace:
            return "pathtrace";
        case Method::TemplatesCached:
            return "templates-cached";
    }
    return "unlit";
}

std::optional<Method> methodFromName(std::string_view name) {
    for (Method m : {Method::Unlit, Method::Phong, Method::Shadow, Method::Templates,
                     Method::PathTrace, Method::TemplatesCached}) {
        if (methodName(m) == name) return m;
    }
    return std::nullopt;
}

}  // namespace diaphane
