/* Large zeroed arrays, on transparent huge pages where the kernel offers
 * them (bigmem.h).
 *
 * The results of an envelope (55 KB a point: 15 MB for jp-lin over 0:28:0.1)
 * or of a sweep with its trims (52 MB for the 41 x 41 x 31 sweep) are
 * written once, page by page.  With 4 KB pages that is a page fault for
 * every 4 KB: 3,800 for the envelope, 13,000 for the sweep, and in a
 * virtual machine each costs several microseconds (jp-lin spent 0.03 s of
 * its 0.08 s in them).  A block of 2 MB or more is therefore mapped
 * directly, aligned to 2 MB and advised MADV_HUGEPAGE (Linux; honoured
 * when transparent huge pages are "always" or "madvise"), so that the
 * kernel backs it with 2 MB pages: a fault per 2 MB.  Anonymous mappings
 * are zero, as calloc's memory.  Smaller blocks, and systems without
 * mmap or MADV_HUGEPAGE, and builds under AddressSanitizer, get calloc.
 * A header before the block says how it was made, for jp_big_free.
 */
#include "bigmem.h"

#include <stdint.h>
#include <stdlib.h>

#if defined(__linux__)
#include <sys/mman.h>
#endif

/* under AddressSanitizer, calloc's blocks, whose ends it watches (a mapping
 * has slack it cannot see into) */
#if defined(__SANITIZE_ADDRESS__)
#define JP_BIGMEM_MAP 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JP_BIGMEM_MAP 0
#endif
#endif
#if !defined(JP_BIGMEM_MAP) && defined(__linux__) && defined(MADV_HUGEPAGE)
#define JP_BIGMEM_MAP 1
#endif
#ifndef JP_BIGMEM_MAP
#define JP_BIGMEM_MAP 0
#endif

#define HUGE_PAGE ((size_t)2 << 20)

struct header {
    void *base;  /* what to unmap or free */
    size_t len;  /* the mapping's length; 0: calloc's */
};

/* the header's size, a multiple of every object's alignment */
#define HDR (((sizeof(struct header) + 15) / 16) * 16)

void *jp_big_calloc(size_t n, size_t size)
{
    if (n == 0 || size == 0 || n > (SIZE_MAX - 2 * HUGE_PAGE) / size)
        return NULL;
    const size_t bytes = n * size;
#if JP_BIGMEM_MAP
    if (bytes >= HUGE_PAGE) {
        const size_t len = (bytes + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE;
        const size_t maplen = len + HUGE_PAGE; /* room to align, and for the header */
        void *map = mmap(NULL, maplen, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (map != MAP_FAILED) {
            const uintptr_t first = (uintptr_t)map + HDR;
            char *p = (char *)((first + HUGE_PAGE - 1) & ~(uintptr_t)(HUGE_PAGE - 1));
            madvise(p, len, MADV_HUGEPAGE); /* advice: 4 KB pages if refused */
            struct header *h = (struct header *)(p - HDR);
            h->base = map;
            h->len = maplen;
            return p;
        }
    }
#endif
    char *b = calloc(1, bytes + HDR);
    if (!b)
        return NULL;
    struct header *h = (struct header *)b;
    h->base = b;
    h->len = 0;
    return b + HDR;
}

void jp_big_free(void *p)
{
    if (!p)
        return;
    const struct header *h = (const struct header *)((char *)p - HDR);
#if JP_BIGMEM_MAP
    if (h->len) {
        munmap(h->base, h->len);
        return;
    }
#endif
    free(h->base);
}
