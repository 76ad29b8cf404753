/* diag.c: every message about a scene file goes through here.
 *
 * Sources are registered once with their full text, so that a message can
 * quote the offending line and put a caret under the column; the lexer never
 * has to keep line buffers for that. An error prints and then longjmps to the
 * single recovery point the caller set (diag_recovery): whoever set it owns
 * the cleanup, so no parse function has to unwind by hand.
 */
#define _POSIX_C_SOURCE 200809L
#include "base/diag.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

typedef struct {
	char *name;
	const char *text;
	size_t len;
	bool owned;        /* text handed over by diag_adopt_text */
} Source;

static Source *sources;
static int nsources, capsources;
static int nerrors, nwarnings;
static int quiet;

jmp_buf *diag_recovery;

const char *diag_register_source(const char *name, const char *text, size_t len)
{
	if (nsources == capsources) {
		int cap = capsources ? capsources * 2 : 16;
		Source *ns = realloc(sources, (size_t)cap * sizeof *ns);
		if (!ns)
			diag_fatal("out of memory");
		sources = ns;
		capsources = cap;
	}
	char *copy = strdup(name);
	if (!copy)
		diag_fatal("out of memory");
	Source *s = &sources[nsources++];
	s->name = copy;
	s->text = text;
	s->len = len;
	s->owned = false;
	return s->name;
}

void diag_adopt_text(char *text)
{
	if (!text)
		return;
	for (int i = 0; i < nsources; i++)
		if (sources[i].text == text) {
			sources[i].owned = true;
			return;
		}
	free(text);
}

void diag_release_texts(void)
{
	for (int i = 0; i < nsources; i++)
		if (sources[i].owned) {
			free((char *)sources[i].text);
			sources[i].text = NULL;
			sources[i].len = 0;
			sources[i].owned = false;
		}
}

static const Source *find_source(const char *name)
{
	/* Names are compared by pointer first: the lexer hands out the stored one. */
	for (int i = nsources - 1; i >= 0; i--)
		if (sources[i].name == name)
			return &sources[i];
	for (int i = nsources - 1; i >= 0; i--)
		if (strcmp(sources[i].name, name) == 0)
			return &sources[i];
	return NULL;
}

/* Is t[0..n) well-formed UTF-8 (lead bytes followed by their continuation
 * bytes)? Overlong forms are not worth telling apart here. */
static bool utf8_ok(const unsigned char *t, size_t n)
{
	for (size_t i = 0; i < n;) {
		int more = t[i] < 0x80 ? 0 : (t[i] & 0xE0) == 0xC0 ? 1 : (t[i] & 0xF0) == 0xE0 ? 2
		         : (t[i] & 0xF8) == 0xF0 ? 3 : -1;
		if (more < 0 || i + (size_t)more >= n)
			return false;
		for (int k = 1; k <= more; k++)
			if ((t[i + (size_t)k] & 0xC0) != 0x80)
				return false;
		i += (size_t)more + 1;
	}
	return true;
}

enum { QUOTE_WIDTH = 160, QUOTE_BEFORE = 100 };

/* Quote the line and put a caret under the column. Columns count bytes; on
 * the caret line tabs are copied and UTF-8 continuation bytes take no room,
 * so the caret lines up on a terminal whatever its tab width. Control bytes
 * (and every non-ASCII byte of a line that is not UTF-8) print as '?', and a
 * line longer than QUOTE_WIDTH is cut to a window around the column. */
static void quote_line(SrcLoc loc)
{
	const Source *s = find_source(loc.file);
	if (!s || !s->text || loc.line < 1)
		return;
	const unsigned char *t = (const unsigned char *)s->text;
	size_t i = 0;
	for (int line = 1; line < loc.line && i < s->len; i++)
		if (t[i] == '\n' || (t[i] == '\r' && (i + 1 >= s->len || t[i + 1] != '\n')))
			line++;
	if (i >= s->len && loc.line > 1)
		return;
	size_t end = i;
	while (end < s->len && t[end] != '\n' && t[end] != '\r')
		end++;
	size_t at = loc.col > 1 ? i + (size_t)(loc.col - 1) : i;
	if (at > end)
		at = end;
	/* the lexer skips a UTF-8 byte order mark without counting it */
	if (loc.line == 1 && end - i >= 3 && memcmp(t, "\xEF\xBB\xBF", 3) == 0) {
		i += 3;
		at = at + 3 > end ? end : at + 3;
	}
	size_t from = i, to = end;
	if (end - i > QUOTE_WIDTH) {
		from = at - i > QUOTE_BEFORE ? at - QUOTE_BEFORE : i;
		to = end - from > QUOTE_WIDTH ? from + QUOTE_WIDTH : end;
		while (from > i && (t[from] & 0xC0) == 0x80)
			from--;
		while (to < end && (t[to] & 0xC0) == 0x80)
			to++;
	}
	bool utf8 = utf8_ok(t + from, to - from);
	if (from > i)
		fputs("...", stderr);
	for (size_t k = from; k < to; k++) {
		unsigned char c = t[k];
		bool shown = c == '\t' || (c >= ' ' && c != 127 && (c < 0x80 || utf8));
		fputc(shown ? c : '?', stderr);
	}
	fputs(to < end ? "...\n" : "\n", stderr);
	if (from > i)
		fputs("   ", stderr);
	for (size_t k = from; k < at; k++) {
		if (t[k] == '\t')
			fputc('\t', stderr);
		else if (!utf8 || (t[k] & 0xC0) != 0x80)
			fputc(' ', stderr);
	}
	fputs("^\n", stderr);
}

static void report(SrcLoc loc, const char *kind, const char *fmt, va_list ap)
{
	if (loc.file)
		fprintf(stderr, "%s:%d:%d: %s: ", loc.file, loc.line, loc.col, kind);
	else
		fprintf(stderr, "snell: %s: ", kind);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	if (loc.file)
		quote_line(loc);
}

_Noreturn static void unwind(void)
{
	fflush(stderr);
	if (diag_recovery)
		longjmp(*diag_recovery, 1);
	exit(1);
}

_Noreturn void diag_error(SrcLoc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(loc, "error", fmt, ap);
	va_end(ap);
	nerrors++;
	unwind();
}

void diag_warning(SrcLoc loc, const char *fmt, ...)
{
	nwarnings++;
	if (quiet)
		return;
	va_list ap;
	va_start(ap, fmt);
	report(loc, "warning", fmt, ap);
	va_end(ap);
}

_Noreturn void diag_fatal(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	SrcLoc none = {NULL, 0, 0};
	report(none, "error", fmt, ap);
	va_end(ap);
	nerrors++;
	unwind();
}

int diag_error_count(void) { return nerrors; }
int diag_warning_count(void) { return nwarnings; }
void diag_set_quiet(int q) { quiet = q; }

void diag_reset(void)
{
	for (int i = 0; i < nsources; i++) {
		free(sources[i].name);
		if (sources[i].owned)
			free((char *)sources[i].text);
	}
	free(sources);
	sources = NULL;
	nsources = capsources = 0;
	nerrors = nwarnings = 0;
}

static uintptr_t stack_base;
static size_t stack_budget;

void diag_stack_mark(void)
{
	char here;
	struct rlimit r;
	size_t limit = 8u << 20;
	if (getrlimit(RLIMIT_STACK, &r) == 0 && r.rlim_cur != RLIM_INFINITY && r.rlim_cur < limit)
		limit = (size_t)r.rlim_cur;
	stack_base = (uintptr_t)&here;
	stack_budget = limit / 2;
}

void diag_stack_check(SrcLoc loc)
{
	char here;
	uintptr_t now = (uintptr_t)&here;
	/* the stack grows down on every machine snell targets */
	if (stack_base && now < stack_base && stack_base - now > stack_budget)
		diag_error(loc, "nested too deeply: the recursion here has used more than %zu KiB of stack (runaway recursion?)", stack_budget >> 10);
}

int diag_errbuf(char *err, size_t errlen, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	if (err && errlen)
		vsnprintf(err, errlen, fmt, ap);
	va_end(ap);
	return -1;
}
