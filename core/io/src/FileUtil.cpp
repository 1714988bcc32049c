#include "FileUtil.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/Error.h"

namespace diaphane::io {

namespace fs = std::filesystem;

ReadOnlyFile::ReadOnlyFile(const std::string& path) : path_(path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(path, "is a folder, not a file");
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
    if (std::fseek(file_, 0, SEEK_END) != 0) {
        std::fclose(file_);
        throw Error(path, "cannot seek (not a regular file)");
    }
    const long end = std::ftell(file_);
    if (end < 0) {
        std::fclose(file_);
        throw Error(path, "cannot determine the file size");
    }
    size_ = std::uint64_t(end);
    std::rewind(file_);
}

ReadOnlyFile::~ReadOnlyFile() {
    if (file_) std::fclose(file_);
}

void ReadOnlyFile::seek(std::uint64_t offset) {
    if (offset > size_) {
        throw Error(path_, "data offset " + std::to_string(offset) + " is beyond the end of the " +
                               std::to_string(size_) + "-byte file");
    }
    if (std::fseek(file_, long(offset), SEEK_SET) != 0) throw Error(path_, "cannot seek");
}

std::size_t ReadOnlyFile::read(void* dst, std::size_t n) {
    const std::size_t got = std::fread(dst, 1, n, file_);
    if (got < n && std::ferror(file_)) throw Error(path_, "read error");
    return got;
}

void ReadOnlyFile::readExactly(void* dst, std::size_t n) {
    const long before = std::ftell(file_);
    if (read(dst, n) != n) {
        throw Error(path_, "file ends early: needed " + std::to_string(n) + " bytes at offset " +
                               std::to_string(before) + " of " + std::to_string(size_));
    }
}

std::vector<std::uint8_t> readFileBytes(const std::string& path, std::size_t maxBytes) {
    ReadOnlyFile f(path);
    if (f.size() > maxBytes) {
        throw Error(path, "file of " + std::to_string(f.size() >> 20) + " MiB is larger than " +
                              std::to_string(maxBytes >> 20) + " MiB allowed");
    }
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(f.size()));
    if (!bytes.empty()) f.readExactly(bytes.data(), bytes.size());
    return bytes;
}

std::string readFilePrefix(const std::string& path, std::size_t n) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return {};
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return {};
    std::string s(n, '\0');
    s.resize(std::fread(s.data(), 1, n, f));
    std::fclose(f);
    return s;
}

bool naturalLess(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const unsigned char ca = a[i], cb = b[j];
        if (std::isdigit(ca) && std::isdigit(cb)) {
            std::size_t ei = i, ej = j;
            while (ei < a.size() && std::isdigit((unsigned char)a[ei])) ++ei;
            while (ej < b.size() && std::isdigit((unsigned char)b[ej])) ++ej;
            // Compare the digit runs as numbers without overflow: skip leading zeros, then
            // length, then digits.
            std::size_t si = i, sj = j;
            while (si + 1 < ei && a[si] == '0') ++si;
            while (sj + 1 < ej && b[sj] == '0') ++sj;
            if (ei - si != ej - sj) return ei - si < ej - sj;
            const int c = a.compare(si, ei - si, b, sj, ej - sj);
            if (c != 0) return c < 0;
            if (ei - i != ej - j) return ei - i < ej - j;  // fewer leading zeros first
            i = ei;
            j = ej;
            continue;
        }
        const int la = std::tolower(ca), lb = std::tolower(cb);
        if (la != lb) return la < lb;
        ++i;
        ++j;
    }
    if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
    return a < b;  // equal ignoring case and zeros: keep a total order
}

namespace {
bool hidden(const fs::path& p) {
    const std::string name = p.filename().string();
    return !name.empty() && name[0] == '.';
}
}  // namespace

std::vector<std::string> listFiles(const std::string& folder) {
    std::error_code ec;
    fs::directory_iterator it(folder, ec);
    if (ec) throw Error(folder, "cannot list the folder: " + ec.message());
    std::vector<std::string> out;
    for (const auto& entry : it) {
        if (hidden(entry.path())) continue;
        std::error_code e2;
        if (entry.is_regular_file(e2)) out.push_back(entry.path().string());
    }
    std::sort(out.begin(), out.end(), naturalLess);
    return out;
}

std::vector<std::string> listFilesRecursive(const std::string& folder, std::size_t maxFiles) {
    std::error_code ec;
    fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw Error(folder, "cannot list the folder: " + ec.message());
    std::vector<std::string> out;
    for (auto end = fs::recursive_directory_iterator(); it != end; it.increment(ec)) {
        if (ec) throw Error(folder, "cannot list the folder: " + ec.message());
        if (hidden(it->path())) {
            if (it->is_directory(ec)) it.disable_recursion_pending();
            continue;
        }
        std::error_code e2;
        if (it->is_regular_file(e2)) {
            out.push_back(it->path().string());
            if (out.size() > maxFiles) {
                throw Error(folder, "holds more than " + std::to_string(maxFiles) + " files");
            }
        }
    }
    std::sort(out.begin(), out.end(), naturalLess);
    return out;
}

std::string toLower(std::string s) {
    for (char& c : s) c = char(std::tolower((unsigned char)c));
    return s;
}

std::string trim(const std::string& s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace((unsigned char)s[b])) ++b;
    while (e > b && std::isspace((unsigned char)s[e - 1])) --e;
    return s.substr(b, e - b);
}

std::string extensionOf(const std::string& path) {
    return toLower(fs::path(path).extension().string());
}

std::string doubleExtensionOf(const std::string& path) {
    const fs::path p(path);
    const std::string last = toLower(p.extension().string());
    const std::string inner = toLower(p.stem().extension().string());
    return inner + last;
}

std::string fileNameOf(const std::string& path) { return fs::path(path).filename().string(); }

std::string parentOf(const std::string& path) {
    const fs::path p = fs::path(path).parent_path();
    return p.empty() ? std::string(".") : p.string();
}

std::string resolveRelative(const std::string& path, const std::string& relativeTo) {
    const fs::path p(path);
    if (p.is_absolute()) return path;
    return (fs::path(parentOf(relativeTo)) / p).lexically_normal().string();
}

}  // namespace diaphane::io
