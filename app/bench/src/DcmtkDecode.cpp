#include "bench/DcmtkDecode.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>

#include "bench/FrameTiming.h"
#include "core/Parallel.h"

#ifdef DIAPHANE_BENCH_HAVE_DCMTK
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#endif

namespace diaphane::bench {

DcmtkDecodeResult DcmtkDecode::run(const std::vector<std::string>& files, int threads) {
    DcmtkDecodeResult r;
#ifdef DIAPHANE_BENCH_HAVE_DCMTK
    if (files.empty()) {
        r.error = "no DICOM files";
        return r;
    }
    std::atomic<std::uint64_t> bytes{0};
    std::mutex errorMutex;
    const auto start = std::chrono::steady_clock::now();
    parallelFor(int(files.size()), threads, [&](int i) {
        auto fail = [&](const std::string& why) {
            const std::lock_guard<std::mutex> lock(errorMutex);
            if (r.error.empty()) r.error = files[std::size_t(i)] + ": " + why;
        };
        DcmFileFormat file;
        const OFCondition loaded = file.loadFile(files[std::size_t(i)].c_str());
        if (loaded.bad()) return fail(loaded.text());
        DcmDataset* ds = file.getDataset();
        DcmElement* element = nullptr;
        if (ds->findAndGetElement(DCM_PixelData, element).bad() || !element) {
            return fail("no pixel data");
        }
        auto* pixels = dynamic_cast<DcmPixelData*>(element);
        if (!pixels) return fail("pixel data of an unexpected class");
        Sint32 frames = 1;
        ds->findAndGetSint32(DCM_NumberOfFrames, frames);
        Uint32 frameSize = 0;
        if (pixels->getUncompressedFrameSize(ds, frameSize).bad() || frameSize == 0) {
            return fail("no frame size");
        }
        std::vector<char> buffer(frameSize + (frameSize & 1));
        Uint32 fragment = 0;
        for (Sint32 f = 0; f < std::max<Sint32>(frames, 1); ++f) {
            OFString colourModel;
            const OFCondition c = pixels->getUncompressedFrame(
                ds, Uint32(f), fragment, buffer.data(), Uint32(buffer.size()), colourModel);
            if (c.bad()) return fail(c.text());
            bytes += frameSize;
        }
    });
    r.ms = msSince(start);
    r.pixelBytes = double(bytes.load());
    r.files = int(files.size());
    r.ran = r.error.empty();
#else
    (void)files;
    (void)threads;
    r.error = "this build has no DCMTK";
#endif
    return r;
}

}  // namespace diaphane::bench
