#include "common/Memory.h"

#include <cstdint>
#include <cstdlib>  // defines __GLIBC__ on glibc systems
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace origamic {

namespace {

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)  // AddressSanitizer's allocator keeps its own heap
// Asks for transparent huge pages on the first part of the heap the images come from: a fresh 2 MiB
// page faults once instead of 512 times, which on this kind of virtual machine made a process's first
// card about a third slower than its reruns. Blocks below the mmap threshold come from the heap, one
// after the other; once freed they stay there (the trim threshold), and so does the advice.
void adviseHugePages()
{
    constexpr std::size_t kBlock = 24u << 20, kBlocks = 16, kHuge = 2u << 20;
    std::vector<void*> blocks;
    for (std::size_t i = 0; i < kBlocks; ++i)
        if (void* b = std::malloc(kBlock)) blocks.push_back(b);
    for (void* b : blocks) {
        const auto lo = (reinterpret_cast<std::uintptr_t>(b) + kHuge - 1) & ~(kHuge - 1);
        const auto hi = (reinterpret_cast<std::uintptr_t>(b) + kBlock) & ~(kHuge - 1);
        if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // advice only: failure is harmless
    }
    for (void* b : blocks) std::free(b);
}
#endif

} // namespace

void retainLargeAllocations()
{
#if defined(__GLIBC__)
    static const bool done = [] {
        // Two heaps for every thread: with one, the refinement's starts queued on its lock (84,791
        // futex calls for one cow card), and each further heap keeps freed blocks of its own.
        mallopt(M_ARENA_MAX, 2);
        mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);  // glibc's largest: images up to 32 MiB come from the heap
        mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);  // and stay there between runs
#if !defined(__SANITIZE_ADDRESS__)
        adviseHugePages();
#endif
        return true;
    }();
    (void)done;
#endif
}

} // namespace origamic
