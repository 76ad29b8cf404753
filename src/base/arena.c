/* arena.c: bump allocation in large blocks.
 *
 * The scene and the parse each own one arena; everything in it dies at
 * once in arena_free(). Blocks are chained newest first; a request larger
 * than the usual block size gets a block of its own so nothing is wasted
 * on a huge allocation. Memory is always zeroed, which lets constructors
 * rely on "absent" meaning 0 or NULL.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "base/arena.h"
#include "base/diag.h"

#define ARENA_BLOCK (64 * 1024)

struct ArenaBlock {
	ArenaBlock *next;
	size_t used, cap;
	max_align_t data[];
};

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
		size_t cap = n > ARENA_BLOCK ? n : ARENA_BLOCK;
		b = calloc(1, sizeof(ArenaBlock) + cap);
		if (!b)
			return NULL;
		b->cap = cap;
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
		free(b);
		b = next;
	}
	a->head = NULL;
	a->total = 0;
}
