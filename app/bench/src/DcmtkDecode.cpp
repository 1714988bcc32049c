#include "bench/DcmtkDecode.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>

#include "bench/FrameTiming.h"
#include "core/Parallel.h"
#include "core/VoxelAllocator.h"

#ifdef DIAPHANE_BENCH_HAVE_DCMTK
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#endif

namespace diaphane::bench {

DcmtkDecodeResult DcmtkDecode::run(const std::vector<std::string>& files, int threads,
                                   DcmtkTarget target) {
    DcmtkDecodeResult r;
#ifdef DIAPHANE_BENCH_HAVE_DCMTK
    if (files.empty()) {
        r.error = "no DICOM files";
        return r;
    }
    std::atomic<std::uint64_t> bytes{0};
    std::mutex errorMutex;
    const auto start = std::chrono::steady_clock::now();
    // The series buffer: one slot per file of the first file's pixel data, in voxel memory as
    // our volumes get it (allocated in the timed part, as our loader allocates its volume).
    std::uint64_t slot = 0;
    std::unique_ptr<void, void (*)(void*)> series(nullptr, [](void* p) { freeVoxelBytes(p); });
    auto pixelBytesOf = [](DcmDataset* ds, DcmPixelData* pixels, Uint32& frameSize) {
        Sint32 frames = 1;
        ds->findAndGetSint32(DCM_NumberOfFrames, frames);
        if (pixels->getUncompressedFrameSize(ds, frameSize).bad()) frameSize = 0;
        return std::uint64_t(frameSize) * std::uint64_t(std::max<Sint32>(frames, 1));
    };
    if (target == DcmtkTarget::SeriesBuffer) {
        DcmFileFormat file;
        DcmElement* element = nullptr;
        // The first file's header only (values over 256 bytes stay in the file).
        if (file.loadFile(files.front().c_str(), EXS_Unknown, EGL_noChange, 256).good() &&
            file.getDataset()->findAndGetElement(DCM_PixelData, element).good()) {
            if (auto* pixels = dynamic_cast<DcmPixelData*>(element)) {
                Uint32 frameSize = 0;
                slot = pixelBytesOf(file.getDataset(), pixels, frameSize);
                if (slot > 0) series.reset(allocateVoxelBytes(slot * files.size()));
            }
        }
    }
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
        Uint32 frameSize = 0;
        const std::uint64_t fileBytes = pixelBytesOf(ds, pixels, frameSize);
        if (frameSize == 0) return fail("no frame size");
        const Uint32 frames = Uint32(fileBytes / frameSize);
        // Into the file's slot of the series buffer, or (a file larger than its slot, or
        // FrameBuffer) one frame buffer reused for each frame of the file.
        char* out = series && fileBytes <= slot && frameSize % 2 == 0
                        ? static_cast<char*>(series.get()) + std::size_t(i) * slot
                        : nullptr;
        std::vector<char> buffer(out ? 0 : frameSize + (frameSize & 1));
        Uint32 fragment = 0;
        for (Uint32 f = 0; f < frames; ++f) {
            OFString colourModel;
            char* to = out ? out + std::size_t(f) * frameSize : buffer.data();
            const OFCondition c = pixels->getUncompressedFrame(
                ds, f, fragment, to, out ? frameSize : Uint32(buffer.size()), colourModel);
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
    (void)target;
    r.error = "this build has no DCMTK";
#endif
    return r;
}

}  // namespace diaphane::bench
