#pragma once
// DCMTK's own decode of a DICOM series, the peer of our loader's time on the same files: per file
// DcmFileFormat::loadFile and DcmPixelData::getUncompressedFrame of every frame, the files spread
// over the same worker threads as our loader (parallelFor). Nothing is sorted, placed or
// rescaled. Into one buffer for the whole series (SeriesBuffer, the default: the least a
// DCMTK-based reader that builds a volume pays, in the same voxel memory as our volumes), or
// into one frame buffer reused for every frame of a file (FrameBuffer: the decode alone, its
// output always in cache; no reader can stop there).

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

enum class DcmtkTarget { SeriesBuffer, FrameBuffer };

class DcmtkDecode {
public:
    static DcmtkDecodeResult run(const std::vector<std::string>& files, int threads,
                                 DcmtkTarget target = DcmtkTarget::SeriesBuffer);
};

}  // namespace diaphane::bench
