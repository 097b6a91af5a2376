#pragma once
// Rasters of a rerun are the same size as the last run's: keeping freed memory in the heap avoids
// a page fault per 4 KiB of every fresh image, which cost more than the algorithms themselves here.

namespace origamic {

/// Makes glibc keep large freed blocks for reuse instead of returning them to the system, in two heaps
/// that every thread shares, with transparent huge pages asked for on its first 384 MiB. Safe to call often;
/// does its work once per process, and a program calls it before it starts threads. A no-op on
/// other C libraries.
void retainLargeAllocations();

} // namespace origamic
