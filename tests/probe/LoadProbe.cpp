// load_probe: our loader (io::loadVolume) against DCMTK's own decode of the same DICOM files
// (bench::DcmtkDecode, into a series buffer as `diaphane-cli bench --real` times it; also, by CPU
// time only, into a reused frame buffer), alternated run by run in one
// process, without rendering anything (issue 16's load goal: ours >= 80 % of DCMTK's
// throughput). A measuring tool, not a test.
//
//   load_probe [--runs N] [--threads N] [--dcmtk DIR] PATH [PATH ...]
//
// PATH is anything io::loadVolume opens (a DICOM folder, a NRRD header, ...); --dcmtk DIR
// gives the DICOM files DCMTK decodes for the next PATH (the decompressed copy of a JPEG 2000
// series: DCMTK 3.6.7 has no JPEG 2000 decoder); by default those of PATH itself (the files
// under it with a DICM marker). Without PATH: the real series in ../shared/data.
//
// Prints per path: our median and fastest load and its median CPU time (all threads), the same
// for DCMTK's decode, ours as a percentage of DCMTK's throughput, and a hash of the loaded volume
// (voxels, type, geometry, warnings), so that a change to the loader can show it gives the same
// volume.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <time.h>

#include "bench/BenchScenes.h"
#include "bench/DcmtkDecode.h"
#include "bench/FrameTiming.h"
#include "io/VolumeLoader.h"

using namespace diaphane;
using namespace diaphane::bench;
namespace fs = std::filesystem;

namespace {

struct Target {
    std::string path;
    std::string dcmtkDir;  // empty: path itself
};

std::vector<std::string> dicomFilesUnder(const std::string& root) {
    std::vector<std::string> out;
    auto take = [&](const fs::path& f) {
        std::ifstream in(f, std::ios::binary);
        char head[132] = {};
        in.read(head, sizeof head);
        if (in.gcount() == 132 && std::memcmp(head + 128, "DICM", 4) == 0)
            out.push_back(f.string());
    };
    std::error_code ec;
    if (!fs::is_directory(root, ec)) {
        if (fs::is_regular_file(root, ec)) take(root);
    } else {
        for (const auto& e : fs::recursive_directory_iterator(root, ec)) {
            if (e.is_regular_file()) take(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// CPU time of the process (all threads), ms: on a machine others load, wall time measures the
// scheduler as much as the work.
double cpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

struct Hash {
    std::uint64_t h = 1469598103934665603ull;
    void add(const void* p, std::size_t n) {
        const auto* b = static_cast<const std::uint8_t*>(p);
        for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    template <typename T>
    void value(const T& v) {
        add(&v, sizeof v);
    }
    void text(const std::string& s) { add(s.data(), s.size() + 1); }
};

std::uint64_t hashOf(const io::LoadedVolume& v) {
    Hash h;
    const Volume& vol = *v.volume;
    h.add(vol.bytes(), vol.byteCount());
    h.value(vol.dims());
    h.value(int(vol.type()));
    h.value(vol.spacing());
    h.value(vol.origin());
    h.value(vol.direction());
    h.text(vol.description);
    const io::VolumeMetadata& m = v.metadata;
    for (const std::string& w : m.warnings) h.text(w);
    h.text(m.modality);
    h.text(m.units);
    h.text(m.transferSyntax);
    h.value(m.windowCenter.value_or(-1.0));
    h.value(m.windowWidth.value_or(-1.0));
    h.value(m.fileCount);
    return h.h;
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 5, threads = 2;
    std::vector<Target> targets;
    std::string dcmtkNext;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (a == "--runs") {
            runs = std::max(1, std::atoi(next().c_str()));
        } else if (a == "--threads") {
            threads = std::atoi(next().c_str());
        } else if (a == "--dcmtk") {
            dcmtkNext = next();
        } else if (a.rfind("--", 0) == 0) {
            std::fprintf(stderr, "unknown option %s\n", a.c_str());
            return 2;
        } else {
            targets.push_back({a, dcmtkNext});
            dcmtkNext.clear();
        }
    }
    if (targets.empty()) {
        const std::string d = defaultDataRoot();
        targets = {{d + "/lidc_idri_0314_ct_subset", ""},
                   {d + "/totalseg_example/example_ct_dicom",
                    d + "/totalseg_example/example_ct_dicom_uncompressed_gdcm"},
                   {d + "/totalseg_example/example_ct_dicom_uncompressed_gdcm", ""},
                   {d + "/stanford_cthead/CThead.nhdr", ""},
                   {d + "/i2nii_format_zoo/DICOM", ""},
                   {d + "/dicom2nifti_tests/siemens_multiframe/anatomical", ""},
                   {d + "/dicom2nifti_tests/generic/compressed_j2k", ""},
                   {d + "/dicom2nifti_tests/generic/compressed_jpeg", ""},
                   {d + "/dicom2nifti_tests/generic/compressed_jpegls", ""},
                   {d + "/dicom2nifti_tests/generic/compressed_rle", ""}};
    }
    std::printf(
        "%d runs, %d threads; ours = io::loadVolume, DCMTK = loadFile + "
        "getUncompressedFrame per file\n",
        runs, threads);
    for (const Target& t : targets) {
        io::LoadRequest r;
        r.path = t.path;
        r.threads = threads;
        const std::vector<std::string> files =
            dicomFilesUnder(t.dcmtkDir.empty() ? t.path : t.dcmtkDir);
        std::uint64_t hash = 0;
        glm::ivec3 dims(0);
        std::string type;
        Timing ours, dcmtk, oursCpu, dcmtkCpu, frameCpu;
        double pixelBytes = 0.0;
        std::string dcmtkError;
        try {
            // One untimed load of each first: the files in the page cache for both.
            const io::LoadedVolume first = io::loadVolume(r);
            hash = hashOf(first);
            dims = first.volume->dims();
            type = std::string(scalarTypeName(first.volume->type()));
            if (!files.empty()) (void)DcmtkDecode::run(files, threads);
            for (int run = 0; run < runs; ++run) {
                auto decode = [&] {
                    if (files.empty()) return;
                    const double cpu = cpuMs();
                    const DcmtkDecodeResult d = DcmtkDecode::run(files, threads);
                    if (d.ran) {
                        dcmtkCpu.ms.push_back(cpuMs() - cpu);
                        const double again = cpuMs();
                        (void)DcmtkDecode::run(files, threads, DcmtkTarget::FrameBuffer);
                        frameCpu.ms.push_back(cpuMs() - again);
                        dcmtk.ms.push_back(d.ms);
                        pixelBytes = d.pixelBytes;
                    } else {
                        dcmtkError = d.error;
                    }
                };
                if (run % 2) decode();
                const double cpu = cpuMs();
                const auto start = std::chrono::steady_clock::now();
                (void)io::loadVolume(r);
                ours.ms.push_back(msSince(start));
                oursCpu.ms.push_back(cpuMs() - cpu);
                if (run % 2 == 0) decode();
            }
        } catch (const std::exception& e) {
            std::printf("%s: %s\n", t.path.c_str(), e.what());
            continue;
        }
        std::printf("%s\n  %dx%dx%d %s, hash %016llx\n  ours %8.2f ms (min %.2f, cpu %.2f)",
                    t.path.c_str(), dims.x, dims.y, dims.z, type.c_str(), (unsigned long long)hash,
                    ours.median(), ours.min(), oursCpu.median());
        if (!dcmtk.ms.empty()) {
            std::printf(
                "  DCMTK %8.2f ms (min %.2f, cpu %.2f; %zu files, %.1f MB of pixels)  ours "
                "at %.0f %% of DCMTK's throughput (%.0f %% by cpu)",
                dcmtk.median(), dcmtk.min(), dcmtkCpu.median(), files.size(), pixelBytes / 1e6,
                100.0 * dcmtk.median() / ours.median(),
                100.0 * dcmtkCpu.median() / oursCpu.median());
            std::printf("\n  DCMTK into a reused frame buffer: cpu %.2f ms, ours at %.0f %% by cpu",
                        frameCpu.median(), 100.0 * frameCpu.median() / oursCpu.median());
        } else if (!dcmtkError.empty()) {
            std::printf("  DCMTK: %s", dcmtkError.c_str());
        }
        std::printf("\n");
        std::fflush(stdout);
    }
    return 0;
}
