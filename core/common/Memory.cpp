#include "common/Memory.h"

#include <cstdlib>  // defines __GLIBC__ on glibc systems

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace origamic {

void retainLargeAllocations()
{
#if defined(__GLIBC__)
    static const bool done = [] {
        mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);  // glibc's largest: images up to 32 MiB come from the heap
        mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);  // and stay there between runs
        return true;
    }();
    (void)done;
#endif
}

} // namespace origamic
