/* arena.c: bump allocation in large blocks.
 *
 * The scene and the parse each own one arena; everything in it dies at
 * once in arena_free(). Blocks are chained newest first; a request larger
 * than the usual block size gets a block of its own so nothing is wasted
 * on a huge allocation. Memory is always zeroed, which lets constructors
 * rely on "absent" meaning 0 or NULL.
 *
 * Blocks grow with the arena: the first is 64 KB, each later one about as
 * large as everything allocated so far, up to 32 MB. From 2 MB on a block
 * is mapped from the kernel on huge pages (MADV_HUGEPAGE): zero already,
 * no memset, and a page is only paid for when first used. A scene of a
 * million spheres (a third of a gigabyte of arena) then first-touches ~170
 * pages instead of ~85,000, at ~15 us a fault on the virtual machines
 * snell is measured on, and the render's walk over those objects misses
 * the TLB far less.
 */
#define _DEFAULT_SOURCE            /* MAP_ANONYMOUS, MADV_HUGEPAGE */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include "base/arena.h"
#include "base/diag.h"

#define ARENA_BLOCK (64 * 1024)
#define ARENA_BLOCK_MAX ((size_t)32 << 20)
#define HUGE_PAGE ((size_t)2 << 20)

struct ArenaBlock {
	ArenaBlock *next;
	size_t used, cap;
	size_t mapped;                  /* bytes mapped (0: calloc'd) */
	max_align_t data[];
};

/* bytes (a multiple of HUGE_PAGE) of zeroed memory aligned to a huge
 * page, advised to be backed by them; NULL when the kernel says no. */
static void *map_huge(size_t bytes)
{
	if (bytes > SIZE_MAX - HUGE_PAGE)
		return NULL;
	size_t len = bytes + HUGE_PAGE;
	char *p = mmap(NULL, len, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
	if (p == MAP_FAILED)
		return NULL;
	char *q = (char *)(((uintptr_t)p + HUGE_PAGE - 1) & ~(uintptr_t)(HUGE_PAGE - 1));
	if (q > p)
		munmap(p, (size_t)(q - p));
	if (p + len > q + bytes)
		munmap(q + bytes, (size_t)(p + len - (q + bytes)));
#ifdef MADV_HUGEPAGE
	madvise(q, bytes, MADV_HUGEPAGE);
#endif
	return q;
}

void *arena_try_alloc(Arena *a, size_t n)
{
	const size_t align = sizeof(max_align_t);
	if (n > SIZE_MAX - sizeof(ArenaBlock) - align)
		return NULL;
	n = (n + align - 1) / align * align;
	if (n == 0)
		n = align;
	ArenaBlock *b = a->head;
	if (!b || b->cap - b->used < n) {
		/* a power of two, header included, so that a mapped block is
		 * whole huge pages */
		size_t bytes = ARENA_BLOCK;
		while (bytes < a->total && bytes < ARENA_BLOCK_MAX)
			bytes *= 2;
		if (n > bytes - sizeof(ArenaBlock))
			bytes = sizeof(ArenaBlock) + n;
		size_t mapped = 0;
		b = NULL;
		if (bytes >= HUGE_PAGE) {
			mapped = (bytes + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE;
			b = mapped >= bytes ? map_huge(mapped) : NULL;
			if (!b)
				mapped = 0;
		}
		if (!b && !(b = calloc(1, bytes)))
			return NULL;
		b->cap = (mapped ? mapped : bytes) - sizeof(ArenaBlock);
		b->mapped = mapped;
		b->next = a->head;
		a->head = b;
	}
	void *p = (char *)b->data + b->used;
	b->used += n;
	a->total += n;
	return p;
}

void *arena_alloc(Arena *a, size_t n)
{
	void *p = arena_try_alloc(a, n);
	if (!p)
		diag_fatal("out of memory");
	return p;
}

void *arena_dup(Arena *a, const void *p, size_t n)
{
	void *q = arena_alloc(a, n);
	if (n)
		memcpy(q, p, n);
	return q;
}

char *arena_strdup(Arena *a, const char *s)
{
	return arena_dup(a, s, strlen(s) + 1);
}

void arena_free(Arena *a)
{
	ArenaBlock *b = a->head;
	while (b) {
		ArenaBlock *next = b->next;
		if (b->mapped)
			munmap(b, b->mapped);
		else
			free(b);
		b = next;
	}
	a->head = NULL;
	a->total = 0;
}
