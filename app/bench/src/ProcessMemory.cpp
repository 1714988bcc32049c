#include "bench/ProcessMemory.h"

#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace diaphane::bench {
namespace {

// A "Name:   123 kB" line of /proc/self/status, bytes.
double statusField(const char* name) {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return 0.0;
    char line[256];
    double bytes = 0.0;
    const std::size_t n = std::strlen(name);
    while (std::fgets(line, sizeof line, f)) {
        if (std::strncmp(line, name, n) == 0 && line[n] == ':') {
            bytes = 1024.0 * std::strtod(line + n + 1, nullptr);
            break;
        }
    }
    std::fclose(f);
    return bytes;
}

}  // namespace

double ProcessMemory::residentBytes() { return statusField("VmRSS"); }

double ProcessMemory::peakBytes() { return statusField("VmHWM"); }

bool ProcessMemory::resetPeak() {
    malloc_trim(0);
    std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
    if (!f) return false;
    const bool wrote = std::fputs("5", f) >= 0;
    return std::fclose(f) == 0 && wrote;
}

}  // namespace diaphane::bench
