/* bigmem.h: zeroed buffers of megabytes on huge pages where the kernel
 * gives them. */
#ifndef SNELL_BIGMEM_H
#define SNELL_BIGMEM_H

#include <stddef.h>

/* n items of size bytes, zeroed, or NULL; release with free(). */
void *bigmem_calloc(size_t n, size_t size);
/* The same, not zeroed (malloc below 2 MB). */
void *bigmem_alloc(size_t n, size_t size);

#endif
