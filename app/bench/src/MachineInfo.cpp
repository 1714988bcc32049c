#include "bench/MachineInfo.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <cmath>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

namespace diaphane::bench {

MachineInfo MachineInfo::detect() {
    MachineInfo m;
    std::ifstream cpu("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpu, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) {
                m.cpuModel = line.substr(line.find_first_not_of(" \t", colon + 1));
            }
            break;
        }
    }
    if (m.cpuModel.empty()) m.cpuModel = "unknown CPU";
    m.cores = int(std::thread::hardware_concurrency());
    utsname u{};
    if (uname(&u) == 0) {
        m.os = std::string(u.sysname) + " " + u.release + " " + u.machine;
    }
#if defined(__clang__)
    m.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
    m.compiler = "gcc " __VERSION__;
#endif
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageSize > 0) m.memoryGiB = double(pages) * double(pageSize) / (1 << 30);
    return m;
}

double loadAverage1() {
    std::ifstream in("/proc/loadavg");
    double v = std::nan("");
    if (in) in >> v;
    return v;
}

std::string utcNow() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[64];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
    return buf;
}

}  // namespace diaphane::bench
