#include "bench/BenchOptions.h"

#include <algorithm>

namespace diaphane::bench {

std::vector<std::string> splitCommaList(const std::string& list) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (pos <= list.size()) {
        const std::size_t comma = std::min(list.find(',', pos), list.size());
        if (comma > pos) out.push_back(list.substr(pos, comma - pos));
        pos = comma + 1;
    }
    return out;
}

}  // namespace diaphane::bench
