/* arena.h: bump allocators. The parse and the scene each own one arena and
 * free it whole; nothing allocated from an arena is freed one by one. */
#ifndef SNELL_ARENA_H
#define SNELL_ARENA_H

#include <stddef.h>

typedef struct ArenaBlock ArenaBlock;
typedef struct { ArenaBlock *head; size_t total; } Arena;

void *arena_alloc(Arena *a, size_t n);          /* zeroed; aborts via diag on OOM */
/* arena_alloc, but NULL when memory runs out: for a caller that has
 * something of its own to free before it reports the error. */
void *arena_try_alloc(Arena *a, size_t n);
void *arena_dup(Arena *a, const void *p, size_t n);
char *arena_strdup(Arena *a, const char *s);
void arena_free(Arena *a);

#endif
