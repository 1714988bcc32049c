#pragma once
// Read-only file access and folder listing shared by the readers.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace diaphane::io {

/// A file opened read-only ("rb"); throws diaphane::Error naming it when it cannot be opened.
class ReadOnlyFile {
public:
    explicit ReadOnlyFile(const std::string& path);
    ~ReadOnlyFile();
    ReadOnlyFile(const ReadOnlyFile&) = delete;
    ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;

    const std::string& path() const { return path_; }
    std::uint64_t size() const { return size_; }
    void seek(std::uint64_t offset);
    /// Reads up to n bytes; returns how many were read (fewer only at the end of the file).
    std::size_t read(void* dst, std::size_t n);
    /// Reads exactly n bytes or throws ("file ends after N bytes").
    void readExactly(void* dst, std::size_t n);

private:
    std::string path_;
    std::FILE* file_ = nullptr;
    std::uint64_t size_ = 0;
};

/// The whole file, or throws when it is larger than maxBytes.
std::vector<std::uint8_t> readFileBytes(const std::string& path, std::size_t maxBytes);
/// Up to n bytes from the start of the file ("" for an unreadable file).
std::string readFilePrefix(const std::string& path, std::size_t n);

/// Regular files in a folder (not recursive), sorted in natural order; hidden files skipped.
std::vector<std::string> listFiles(const std::string& folder);
/// Regular files below a folder, recursively, sorted in natural order by path.
std::vector<std::string> listFilesRecursive(const std::string& folder, std::size_t maxFiles);

/// "img-2" before "img-10": digit runs compare as numbers, the rest case-insensitively.
bool naturalLess(const std::string& a, const std::string& b);

/// Lower-case extension with the dot (".gz" for "a.nii.gz"); "" when none.
std::string extensionOf(const std::string& path);
/// ".nii.gz" style double extensions, lower case.
std::string doubleExtensionOf(const std::string& path);
/// The file name without its folder.
std::string fileNameOf(const std::string& path);
std::string parentOf(const std::string& path);
/// path resolved against the folder of `relativeTo` unless it is absolute.
std::string resolveRelative(const std::string& path, const std::string& relativeTo);

std::string toLower(std::string s);
std::string trim(const std::string& s);

}  // namespace diaphane::io
