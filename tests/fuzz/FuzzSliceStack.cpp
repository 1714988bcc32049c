// libFuzzer target: a slice stack. The first byte chooses options (background masking, a
// segmentation stack, one or two slices); the rest is one image file (PNG, JPEG, TIFF or BMP,
// told apart by their magic bytes), used for every slice.

#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace diaphane;
    if (size < 1) return 0;
    const std::uint8_t options = data[0];
    ++data;
    --size;
    const std::string dir = fuzz::scratchDir() + "/stack";
    const std::string seg = fuzz::scratchDir() + "/seg";
    std::filesystem::create_directories(dir);
    std::filesystem::create_directories(seg);
    const int slices = (options & 4) ? 2 : 1;
    for (int k = 1; k <= 2; ++k) {
        const std::string name = "stack/s" + std::to_string(k) + ".png";
        const std::string segName = "seg/s" + std::to_string(k) + ".png";
        if (k <= slices) {
            fuzz::writeInput(name, data, size);
            fuzz::writeInput(segName, data, size);
        } else {
            std::filesystem::remove(fuzz::scratchDir() + "/" + name);
            std::filesystem::remove(fuzz::scratchDir() + "/" + segName);
        }
    }
    io::LoadRequest r = fuzz::request(dir, io::VolumeFormat::SliceStack);
    r.spacing = glm::dvec3(1.0, 1.0, 2.0);
    r.stack.maskBackground = (options & 1) != 0;
    if (options & 2) r.stack.segmentationPath = seg;
    fuzz::loadQuietly(r);
    return 0;
}
