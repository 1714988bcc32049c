#include "core/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/Error.h"

namespace diaphane {
namespace {

std::string errnoText(int e) { return std::strerror(e); }

// The mode a newly created file gets: 0666 less the process umask. Read from /proc rather than
// with umask(2), which would briefly change it for every thread.
mode_t newFileMode() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("Umask:", 0) == 0) {
            return mode_t(0666) & ~mode_t(std::strtoul(line.c_str() + 6, nullptr, 8));
        }
    }
    return 0644;
}

void syncFolder(const std::string& folder) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    // Best effort: the rename is already atomic; this makes it durable across a power cut.
    (void)::fsync(fd);
    ::close(fd);
}

}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
    namespace fs = std::filesystem;
    const fs::path t(target_);
    if (t.filename().empty()) throw Error(target_, "not a file name");
    const fs::path folder = t.has_parent_path() ? t.parent_path() : fs::path(".");
    // Built by appending: GCC 12 warns falsely (-Wrestrict) about "." + std::string.
    std::string name(1, '.');
    name += t.filename().string();
    name += ".XXXXXX";
    const std::string tmpl = (folder / name).string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
    if (fd_ < 0) {
        const int e = errno;
        throw Error(target_, "cannot create a file in " + folder.string() + ": " + errnoText(e));
    }
    temp_ = buf.data();
    // Keep the permissions of the file being replaced; a new file gets the usual ones.
    struct stat st {};
    const mode_t mode = ::stat(target_.c_str(), &st) == 0 ? (st.st_mode & 07777) : newFileMode();
    (void)::fchmod(fd_, mode);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::write(std::string_view bytes) {
    if (fd_ < 0) throw Error(target_, "the file was already closed");
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            const int e = errno;
            discard();
            throw Error(target_, "cannot write: " + errnoText(e));
        }
        bytes.remove_prefix(std::size_t(n));
    }
}

void AtomicFile::commit() {
    if (fd_ < 0) throw Error(target_, "the file was already closed");
    if (::fsync(fd_) != 0) {
        const int e = errno;
        discard();
        throw Error(target_, "cannot flush to disk: " + errnoText(e));
    }
    if (::close(fd_) != 0) {
        const int e = errno;
        fd_ = -1;
        discard();
        throw Error(target_, "cannot close: " + errnoText(e));
    }
    fd_ = -1;
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        const int e = errno;
        discard();
        throw Error(target_, "cannot replace the file: " + errnoText(e));
    }
    committed_ = true;
    const std::filesystem::path t(target_);
    syncFolder(t.has_parent_path() ? t.parent_path().string() : std::string("."));
}

void AtomicFile::discard() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!committed_ && !temp_.empty()) {
        ::unlink(temp_.c_str());
        temp_.clear();
    }
}

}  // namespace diaphane
