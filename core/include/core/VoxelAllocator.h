#pragma once
// The allocator of voxel memory. A std::vector with it default-initializes its bytes, so a
// volume that a reader fills completely is not zero-filled first (std::vector(n, 0) still
// zero-fills), and blocks of 4 MiB or more are 2 MiB aligned and advised to the kernel as
// transparent huge pages.

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace diaphane {

/// Raw voxel memory (VoxelAllocator's), freed by freeVoxelBytes; throws std::bad_alloc.
void* allocateVoxelBytes(std::size_t bytes);
void freeVoxelBytes(void* p) noexcept;

template <typename T>
class VoxelAllocator {
public:
    static_assert(std::is_trivial_v<T>, "voxels are trivial values");
    using value_type = T;

    VoxelAllocator() = default;
    template <typename U>
    VoxelAllocator(const VoxelAllocator<U>&) {}

    T* allocate(std::size_t n) {
        if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
        return static_cast<T*>(allocateVoxelBytes(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t) noexcept { freeVoxelBytes(p); }

    /// Default-initialization: no zeroing of bytes that are about to be overwritten.
    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <typename U>
    bool operator==(const VoxelAllocator<U>&) const {
        return true;
    }
};

}  // namespace diaphane
