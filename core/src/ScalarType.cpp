#include "core/ScalarType.h"

#include <string>

#include "core/Error.h"

namespace diaphane {

std::size_t bytesPerVoxel(ScalarType type) {
    switch (type) {
        case ScalarType::UInt8:
            return 1;
        case ScalarType::Int16:
            return 2;
        case ScalarType::UInt16:
            return 2;
        case ScalarType::Float32:
            return 4;
        case ScalarType::RGB8:
            return 3;
    }
    return 1;
}

std::string_view scalarTypeName(ScalarType type) {
    switch (type) {
        case ScalarType::UInt8:
            return "uint8";
        case ScalarType::Int16:
            return "int16";
        case ScalarType::UInt16:
            return "uint16";
        case ScalarType::Float32:
            return "float32";
        case ScalarType::RGB8:
            return "rgb8";
    }
    return "uint8";
}

ScalarType scalarTypeFromName(std::string_view name) {
    for (ScalarType t : {ScalarType::UInt8, ScalarType::Int16, ScalarType::UInt16,
                         ScalarType::Float32, ScalarType::RGB8}) {
        if (scalarTypeName(t) == name) return t;
    }
    throw Error("unknown scalar type '" + std::string(name) + "'");
}

}  // namespace diaphane
