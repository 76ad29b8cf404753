/* Reading a whole file into memory, the one way every stage does it. */
#ifndef SNELL_BASE_FILE_H
#define SNELL_BASE_FILE_H

#include <stddef.h>

/* The whole of `path`, NUL-terminated (the NUL is not counted in *len),
 * malloc'ed; or NULL with errno set. A folder is refused with EISDIR
 * (fopen opens one, and it would read as an empty file). */
char *file_read_all(const char *path, size_t *len);

/* A message for file_read_all's errno. */
const char *file_error(int e);

#endif
