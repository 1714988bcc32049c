// libFuzzer target: the binary and text header formats beside NRRD, each read from the same
// bytes: NIfTI (.nii and .nii.gz), MetaImage (.mha, data LOCAL or in data.raw next to it) and
// FreeSurfer MGH (.mgh and .mgz).

#include "FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace diaphane;
    fuzz::writeInput("data.raw", data, size);
    for (const auto& [name, format] : {std::pair{"input.nii", io::VolumeFormat::Nifti},
                                       std::pair{"input.nii.gz", io::VolumeFormat::Nifti},
                                       std::pair{"input.mha", io::VolumeFormat::MetaImage},
                                       std::pair{"input.mgh", io::VolumeFormat::Mgh},
                                       std::pair{"input.mgz", io::VolumeFormat::Mgh}}) {
        const std::string path = fuzz::writeInput(name, data, size);
        fuzz::loadQuietly(fuzz::request(path, format));
    }
    return 0;
}
