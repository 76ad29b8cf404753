/* alloc_inject.c: allocation-failure injection, for test builds only.
 *
 * Built into snell when configure is given --enable-alloc-inject (the
 * default with --enable-sanitizers). The link wraps malloc, calloc,
 * realloc, strdup, strndup, aligned_alloc and asprintf for snell's own objects, so every
 * allocation any file in src/ makes comes through here, whoever wrote the
 * call and whether or not it goes through a helper; the C library's
 * internal allocations and OpenImageIO's (in the snell-oiio.so module, which
 * is linked on its own) do not.
 *
 * SNELL_FAIL_ALLOC=N makes the N-th allocation (counting from 1) return
 * NULL, once; the ones after it succeed, so the cleanup that follows runs
 * for real. SNELL_FAIL_ALLOC=0 fails nothing and prints, at exit,
 * "snell: allocations: K" on stderr, so a test knows how far to sweep.
 */
#define _GNU_SOURCE
#include <stdarg.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t size);
void *__real_realloc(void *p, size_t n);
char *__real_strdup(const char *s);
char *__real_strndup(const char *s, size_t n);
void *__real_aligned_alloc(size_t align, size_t n);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t size);
void *__wrap_realloc(void *p, size_t n);
char *__wrap_strdup(const char *s);
char *__wrap_strndup(const char *s, size_t n);
void *__wrap_aligned_alloc(size_t align, size_t n);
int __wrap_asprintf(char **out, const char *fmt, ...);

static atomic_long calls;
static long fail_at = -1;          /* -1: not read yet; 0: count only */

static void report(void)
{
	fprintf(stderr, "snell: allocations: %ld\n", atomic_load(&calls));
}

/* The first allocation happens in main()'s thread before any other
 * starts, so reading the variable there needs no lock. */
static bool fail_now(void)
{
	if (fail_at < 0) {
		const char *v = getenv("SNELL_FAIL_ALLOC");
		fail_at = v ? strtol(v, NULL, 10) : 0;
		if (fail_at < 0)
			fail_at = 0;
		if (v && fail_at == 0)
			atexit(report);
	}
	long k = atomic_fetch_add(&calls, 1) + 1;
	return k == fail_at;
}

void *__wrap_malloc(size_t n)
{
	return fail_now() ? NULL : __real_malloc(n);
}

void *__wrap_calloc(size_t n, size_t size)
{
	return fail_now() ? NULL : __real_calloc(n, size);
}

/* realloc(p, 0) frees and cannot fail */
void *__wrap_realloc(void *p, size_t n)
{
	return n && fail_now() ? NULL : __real_realloc(p, n);
}

char *__wrap_strdup(const char *s)
{
	return fail_now() ? NULL : __real_strdup(s);
}

char *__wrap_strndup(const char *s, size_t n)
{
	return fail_now() ? NULL : __real_strndup(s, n);
}

void *__wrap_aligned_alloc(size_t align, size_t n)
{
	return fail_now() ? NULL : __real_aligned_alloc(align, n);
}

int __wrap_asprintf(char **out, const char *fmt, ...)
{
	if (fail_now())
		return -1;
	va_list ap;
	va_start(ap, fmt);
	int r = vasprintf(out, fmt, ap);
	va_end(ap);
	return r;
}
