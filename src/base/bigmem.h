/* bigmem.h: zeroed buffers of megabytes on huge pages where the kernel
 * gives them. */
#ifndef SNELL_BIGMEM_H
#define SNELL_BIGMEM_H

#include <stddef.h>

/* n items of size bytes, zeroed, or NULL; release with free(). Marked
 * malloc-like: the compiler may assume the buffer aliases nothing (the
 * photon grid's fill loop is three times longer without it once the call
 * is not inlined). */
__attribute__((malloc)) void *bigmem_calloc(size_t n, size_t size);
/* The same, not zeroed (malloc below 2 MB). */
__attribute__((malloc)) void *bigmem_alloc(size_t n, size_t size);

#endif
