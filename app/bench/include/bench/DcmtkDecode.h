#pragma once
// DCMTK's own decode of a DICOM series, the peer of our loader's time on the same files: per file
// DcmFileFormat::loadFile and DcmPixelData::getUncompressedFrame of every frame into a buffer of
// the pixel data, the files spread over the same worker threads as our loader (parallelFor). No
// volume is assembled, sorted or rescaled: it is the floor a DCMTK-based reader pays.

#include <string>
#include <vector>

namespace diaphane::bench {

struct DcmtkDecodeResult {
    bool ran = false;
    double ms = 0.0;          ///< wall time, all files
    double pixelBytes = 0.0;  ///< decoded pixel data
    int files = 0;
    std::string error;  ///< why not (no DCMTK in the build, a file DCMTK cannot decode)
};

class DcmtkDecode {
public:
    static DcmtkDecodeResult run(const std::vector<std::string>& files, int threads);
};

}  // namespace diaphane::bench
