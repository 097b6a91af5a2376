// heap_peak: the peak of a process's live heap bytes and, at that peak, every block of 1 MiB or more
// with the stack that allocated it (heaptrack's interpreter needed 15 GB for one 2048² card).
//   gcc -shared -fPIC -O2 -o /tmp/heap_peak.so scripts/heap_peak.c -ldl -lpthread
//   LD_PRELOAD=/tmp/heap_peak.so HEAP_PEAK_OUT=/tmp/peak.txt build/release/app/origamic generate ...
//   scripts/heap_peak.py /tmp/peak.txt      (groups the blocks by stack, names the functions)
// Preload the program itself, not /usr/bin/time: every preloaded process writes the file at its exit.
// retainLargeAllocations' warm-up (24 MiB blocks freed at once, core/common/Memory.cpp) is not counted.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <execinfo.h>
#include <malloc.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

extern void* __libc_malloc(size_t);
extern void __libc_free(void*);
extern void* __libc_realloc(void*, size_t);
extern void* __libc_calloc(size_t, size_t);
extern void* __libc_memalign(size_t, size_t);

enum { kBig = 1 << 20, kSlots = 1 << 16, kDepth = 14, kKept = 4096, kIgnored = 64 };
typedef struct {
    void* p;
    size_t n;
    void* stack[kDepth];
    int depth;
} Block;

static Block live[kSlots], atPeak[kKept];  // open addressing by address
static int atPeakCount;
static size_t liveBytes, peakBytes, bigBytes, peakBigBytes;
static void* ignored[kIgnored];
static int ignoredCount;
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static __thread int inHook;  // backtrace() may allocate

static size_t slotOf(void* p) { return ((uintptr_t)p >> 12) * 2654435761u % kSlots; }

static void snapshot(void)
{
    atPeakCount = 0;
    for (int i = 0; i < kSlots && atPeakCount < kKept; ++i)
        if (live[i].p) atPeak[atPeakCount++] = live[i];
}

static void onAlloc(void* p, size_t requested)
{
    if (!p) return;
    if (requested == (24u << 20)) {
        pthread_mutex_lock(&lock);
        const int ignore = ignoredCount < kIgnored;
        if (ignore) ignored[ignoredCount++] = p;
        pthread_mutex_unlock(&lock);
        if (ignore) return;
    }
    const size_t n = malloc_usable_size(p);
    Block b = {0};
    if (n >= kBig && !inHook) {
        inHook = 1;
        b.depth = backtrace(b.stack, kDepth);
        inHook = 0;
    }
    pthread_mutex_lock(&lock);
    liveBytes += n;
    if (n >= kBig) {
        size_t i = slotOf(p);
        while (live[i].p) i = (i + 1) % kSlots;
        b.p = p;
        b.n = n;
        live[i] = b;
        bigBytes += n;
    }
    if (liveBytes > peakBytes + kBig || (liveBytes > peakBytes && n >= kBig)) {
        peakBytes = liveBytes;
        peakBigBytes = bigBytes;
        snapshot();
    }
    pthread_mutex_unlock(&lock);
}

static void onFree(void* p)
{
    if (!p) return;
    const size_t n = malloc_usable_size(p);
    pthread_mutex_lock(&lock);
    for (int k = 0; k < ignoredCount; ++k)
        if (ignored[k] == p) {
            ignored[k] = NULL;
            pthread_mutex_unlock(&lock);
            return;
        }
    liveBytes -= n;
    if (n >= kBig) {
        size_t i = slotOf(p);
        while (live[i].p != p) i = (i + 1) % kSlots;
        live[i].p = NULL;
        bigBytes -= n;
        // Backward-shift deletion keeps every later block of the probe chain reachable.
        for (size_t j = (i + 1) % kSlots; live[j].p; j = (j + 1) % kSlots) {
            const size_t home = slotOf(live[j].p);
            const int stays = i <= j ? (i < home && home <= j) : (i < home || home <= j);
            if (stays) continue;
            live[i] = live[j];
            live[j].p = NULL;
            i = j;
        }
    }
    pthread_mutex_unlock(&lock);
}

void* malloc(size_t n)
{
    void* p = __libc_malloc(n);
    onAlloc(p, n);
    return p;
}
void free(void* p)
{
    onFree(p);
    __libc_free(p);
}
void* calloc(size_t a, size_t b)
{
    void* p = __libc_calloc(a, b);
    onAlloc(p, a * b);
    return p;
}
void* realloc(void* q, size_t n)
{
    onFree(q);
    void* p = __libc_realloc(q, n);
    onAlloc(p ? p : (n ? q : NULL), n);  // a failed realloc leaves q allocated
    return p;
}
void* memalign(size_t a, size_t n)
{
    void* p = __libc_memalign(a, n);
    onAlloc(p, n);
    return p;
}
void* aligned_alloc(size_t a, size_t n) { return memalign(a, n); }
int posix_memalign(void** out, size_t a, size_t n)
{
    void* p = memalign(a, n);
    if (!p) return 12;  // ENOMEM
    *out = p;
    return 0;
}

__attribute__((destructor)) static void report(void)
{
    inHook = 1;
    if (peakBytes < (8u << 20)) return;  // a helper process (a shell, time): not the one measured
    FILE* f = fopen(getenv("HEAP_PEAK_OUT") ? getenv("HEAP_PEAK_OUT") : "/tmp/heap_peak.txt", "w");
    if (!f) return;
    fprintf(f, "peak live %zu MB, of it blocks of 1 MiB or more %zu MB in %d blocks\n", peakBytes >> 20, peakBigBytes >> 20,
            atPeakCount);
    for (int i = 0; i < atPeakCount; ++i) {
        fprintf(f, "BLOCK %zu", atPeak[i].n);
        for (int k = 1; k < atPeak[i].depth; ++k) {
            Dl_info in;
            if (dladdr(atPeak[i].stack[k], &in) && in.dli_fname)
                fprintf(f, " %s+0x%lx", in.dli_fname, (unsigned long)((char*)atPeak[i].stack[k] - (char*)in.dli_fbase));
            else
                fprintf(f, " ?");
        }
        fprintf(f, "\n");
    }
    fclose(f);
}
