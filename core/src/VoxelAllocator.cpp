#include "core/VoxelAllocator.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace diaphane {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kHugeFrom = std::size_t(4) << 20;

}  // namespace

void* allocateVoxelBytes(std::size_t bytes) {
    void* p = nullptr;
    if (bytes < kHugeFrom) {
        p = std::malloc(bytes == 0 ? 1 : bytes);
        if (!p) throw std::bad_alloc();
        return p;
    }
    // Whole 2 MiB pages, aligned, that the kernel may back by transparent huge pages: a loaded
    // volume is written once from end to end, and 4 KiB pages cost a fault each (6400 for a
    // 25 MB CT, most of its load time once the copies were gone).
    const std::size_t size = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    if (posix_memalign(&p, kHugePage, size) != 0 || !p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    (void)madvise(p, size, MADV_HUGEPAGE);  // a hint: "never" in sysfs or no free huge page
#endif
    return p;
}

void freeVoxelBytes(void* p) noexcept { std::free(p); }

}  // namespace diaphane
