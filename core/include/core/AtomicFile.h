#pragma once
// Writing a file so that it is either the old file or the complete new one, never a mix: the
// bytes go to a temporary file in the target's folder (so the rename cannot cross file
// systems), which is flushed to disk and then renamed over the target. A failure, a cancel, or
// the process dying before commit() leaves the previous file untouched.

#include <string>
#include <string_view>

namespace diaphane {

class AtomicFile {
public:
    /// Creates the temporary file (".<name>.XXXXXX" next to target). Throws diaphane::Error
    /// naming target when the folder does not exist or cannot be written.
    explicit AtomicFile(std::string target);
    /// Removes the temporary file unless commit() succeeded.
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    const std::string& target() const { return target_; }
    /// Where the bytes go until commit(). Libraries that open files by name (FFmpeg, libpng)
    /// may write here; the file's inode stays the one commit() flushes and renames.
    const std::string& temporaryPath() const { return temp_; }

    /// Appends bytes; throws diaphane::Error naming target on failure (disk full, ...).
    void write(std::string_view bytes);
    /// fsync, rename over target, fsync the folder. Throws diaphane::Error naming target; the
    /// previous target is then untouched and the temporary file removed.
    void commit();
    /// Removes the temporary file now (also what the destructor does).
    void discard();

private:
    std::string target_;
    std::string temp_;
    int fd_ = -1;
    bool committed_ = false;
};

}  // namespace diaphane
