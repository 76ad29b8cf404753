/* bigmem.c: zeroed buffers of megabytes on huge pages where the kernel
 * gives them.
 *
 * On the virtual machines snell is measured on, the first touch of a 4 KB
 * page costs about 15 us: a 640x480 float picture is 1,200 pages (18 ms,
 * 2-4% of a bench scene's CPU time), the photon map's count grid 1,000.
 * A buffer of 2 MB or more is asked for aligned to 2 MB and advised as
 * MADV_HUGEPAGE (transparent_hugepage set to "madvise", as Debian ships
 * it): the same picture then costs ~2.5 ms. The advice is only advice; a
 * kernel that refuses it gives ordinary pages. Smaller buffers take calloc.
 */
#define _DEFAULT_SOURCE            /* MADV_HUGEPAGE */
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "base/bigmem.h"

#define HUGE_PAGE ((size_t)2 << 20)

/* n * size bytes, zeroed if zero: on huge pages from 2 MB on, below that
 * from calloc or malloc; NULL when out of memory or when n * size
 * overflows. */
static void *big(size_t n, size_t size, bool zero)
{
	if (size && n > SIZE_MAX / size)
		return NULL;
	size_t bytes = n * size;
	if (bytes < HUGE_PAGE)
		return zero ? calloc(n, size) : malloc(bytes);
	size_t whole = (bytes + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE;
	void *b = aligned_alloc(HUGE_PAGE, whole);
	if (!b)
		return NULL;
#ifdef MADV_HUGEPAGE
	madvise(b, whole, MADV_HUGEPAGE);
#endif
	if (zero)
		memset(b, 0, bytes);
	return b;
}

void *bigmem_calloc(size_t n, size_t size)
{
	return big(n, size, true);
}

void *bigmem_alloc(size_t n, size_t size)
{
	return big(n, size, false);
}
