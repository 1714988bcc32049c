// libFuzzer target: an NRRD file. The same bytes are also present as data.raw and data.raw.gz
// next to it, so detached headers ("data file: data.raw") reach the data-file paths too.

#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace diaphane;
    fuzz::writeInput("data.raw", data, size);
    fuzz::writeInput("data.raw.gz", data, size);
    const std::string path = fuzz::writeInput("input.nrrd", data, size);
    fuzz::loadQuietly(fuzz::request(path, io::VolumeFormat::Nrrd));
    return 0;
}
