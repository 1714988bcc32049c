#include "core/VoxelAllocator.h"

#include <cstdlib>

namespace diaphane {

void* allocateVoxelBytes(std::size_t bytes) {
    void* p = std::malloc(bytes == 0 ? 1 : bytes);
    if (!p) throw std::bad_alloc();
    return p;
}

void freeVoxelBytes(void* p) noexcept { std::free(p); }

}  // namespace diaphane
