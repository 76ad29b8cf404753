/* Whole-file reading for scene files, includes, GIF images and tile
 * files: one loop that doubles its buffer until fread comes up short, so
 * pipes and files whose size changes while being read work too. */
#include "base/file.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

char *file_read_all(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	struct stat st;
	if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
		fclose(f);
		errno = EISDIR;
		return NULL;
	}
	size_t cap = 65536, n = 0;
	char *buf = malloc(cap + 1);
	int e = ENOMEM;
	while (buf) {
		if (n == cap) {
			char *nb = cap > SIZE_MAX / 4 ? NULL : realloc(buf, cap * 2 + 1);
			if (!nb) {
				free(buf);
				buf = NULL;
				break;
			}
			buf = nb;
			cap *= 2;
		}
		size_t got = fread(buf + n, 1, cap - n, f);
		if (got == 0) {
			if (ferror(f)) {
				e = errno ? errno : EIO;
				free(buf);
				buf = NULL;
			}
			break;
		}
		n += got;
	}
	fclose(f);
	if (!buf) {
		errno = e;
		return NULL;
	}
	buf[n] = 0;
	*len = n;
	return buf;
}

const char *file_error(int e)
{
	return e == EISDIR ? "it is a folder, not a file" : strerror(e);
}
