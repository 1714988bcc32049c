// libFuzzer target: one DICOM file (header parsing, every transfer syntax, pixel conversion,
// series geometry of a single file).

#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace diaphane;
    const std::string path = fuzz::writeInput("input.dcm", data, size);
    fuzz::loadQuietly(fuzz::request(path, io::VolumeFormat::Dicom));
    return 0;
}
