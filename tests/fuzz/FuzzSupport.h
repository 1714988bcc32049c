#pragma once
// Shared by the fuzz targets: each input is written to a file in a private scratch folder
// (in memory when /dev/shm exists) and loaded through the public entry point, so the fuzzer
// exercises exactly what a user's file goes through. Only diaphane::Error may come out; any
// other exception, crash, leak or sanitizer report is a finding.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/Error.h"
#include "io/VolumeLoader.h"

namespace diaphane::fuzz {

inline const std::string& scratchDir() {
    static const std::string dir = [] {
        std::error_code ec;
        const std::string base =
            std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : "/tmp";
        const std::string d = base + "/diaphane-fuzz-" + std::to_string(::getpid());
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

inline std::string writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
    const std::string path = scratchDir() + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

/// Loads, touching the result so that wrong sizes show up under the sanitizers.
inline void loadQuietly(const io::LoadRequest& r) {
    try {
        const io::LoadedVolume v = io::loadVolume(r);
        if (!v.volume ||
            v.volume->byteCount() != v.volume->voxelCount() * bytesPerVoxel(v.volume->type())) {
            std::abort();
        }
        volatile float sink = v.volume->valueRange().y;
        (void)sink;
        if (v.labels && v.labels->dims() != v.volume->dims()) std::abort();
    } catch (const Error&) {
        // Bad input must end here, as an Error naming the file.
    }
}

/// A small budget keeps a file that declares a huge image from using more memory than the
/// fuzzer allows; one thread keeps runs reproducible.
inline io::LoadRequest request(const std::string& path, io::VolumeFormat format) {
    io::LoadRequest r;
    r.path = path;
    r.format = format;
    r.memoryBudgetBytes = std::size_t(64) << 20;
    r.threads = 1;
    return r;
}

}  // namespace diaphane::fuzz
