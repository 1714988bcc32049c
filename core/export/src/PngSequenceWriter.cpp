#include "export/PngSequenceWriter.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <regex>
#include <vector>

#include "core/Error.h"

namespace diaphane::exporting {
namespace {

namespace fs = std::filesystem;

bool isFrameName(const std::string& name) {
    static const std::regex kFrame("frame-[0-9]{5,}\\.png");
    return std::regex_match(name, kFrame);
}

// A fresh hidden folder ".<name>.<suffix>XXXXXX" next to path.
std::string makeSibling(const fs::path& path, const char* suffix) {
    const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::string name(1, '.');
    name += path.filename().string();
    name += suffix;
    name += "XXXXXX";
    std::string tmpl = (parent / name).string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) {
        throw Error(path.string(),
                    std::string("cannot create a folder next to it: ") + std::strerror(errno));
    }
    return buf.data();
}

}  // namespace

std::string PngSequenceWriter::frameName(int index) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame-%05d.png", index);
    return buf;
}

PngSequenceWriter::PngSequenceWriter(const std::string& folder, int width, int height)
    : folder_(fs::path(folder).lexically_normal().string()), width_(width), height_(height) {
    if (width < 1 || height < 1) throw Error(folder, "the frames are empty");
    // "out/" names the folder "out": strip the trailing separator lexically_normal leaves.
    while (folder_.size() > 1 && folder_.back() == '/') folder_.pop_back();
    std::error_code ec;
    if (fs::exists(folder_, ec)) {
        if (!fs::is_directory(folder_, ec)) throw Error(folder_, "exists and is not a folder");
        for (const auto& entry : fs::directory_iterator(folder_, ec)) {
            if (!isFrameName(entry.path().filename().string())) {
                throw Error(folder_,
                            "the folder holds other files than an earlier movie's "
                            "frame-*.png; choose an empty or new folder");
            }
        }
    }
    temp_ = makeSibling(folder_, ".frames.");
}

PngSequenceWriter::~PngSequenceWriter() {
    if (!finished_ && !temp_.empty()) {
        std::error_code ec;
        fs::remove_all(temp_, ec);
    }
}

void PngSequenceWriter::write(const Rgba8Image& frame) {
    if (finished_) throw Error(folder_, "the sequence is already finished");
    if (frame.width != width_ || frame.height != height_) {
        throw Error(folder_, "a frame has the wrong size");
    }
    writePng((fs::path(temp_) / frameName(frames_)).string(), frame);
    ++frames_;
}

void PngSequenceWriter::finish() {
    if (finished_) throw Error(folder_, "the sequence is already finished");
    std::error_code ec;
    // An earlier sequence moves aside first: rename() replaces only an empty folder.
    std::string old;
    if (fs::exists(folder_, ec) && !fs::is_empty(folder_, ec)) {
        old = makeSibling(folder_, ".old.");
        if (std::rename(folder_.c_str(), old.c_str()) != 0) {
            const int e = errno;
            fs::remove(old, ec);
            throw Error(folder_, std::string("cannot replace the folder: ") + std::strerror(e));
        }
    }
    if (std::rename(temp_.c_str(), folder_.c_str()) != 0) {
        const int e = errno;
        if (!old.empty()) (void)std::rename(old.c_str(), folder_.c_str());
        throw Error(folder_, std::string("cannot move the frames into place: ") + std::strerror(e));
    }
    finished_ = true;
    if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace diaphane::exporting
