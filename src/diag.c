/* diag.c: every message about a scene file goes through here.
 *
 * Sources are registered once with their full text, so that a message can
 * quote the offending line and put a caret under the column; the lexer never
 * has to keep line buffers for that. An error prints and then longjmps to the
 * single recovery point the caller set (diag_recovery): whoever set it owns
 * the cleanup, so no parse function has to unwind by hand.
 */
#define _POSIX_C_SOURCE 200809L
#include "diag.h"

#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

typedef struct {
	char *name;
	const char *text;
	size_t len;
} Source;

static Source *sources;
static int nsources, capsources;
static int nerrors, nwarnings;
static int quiet;

jmp_buf *diag_recovery;

const char *diag_register_source(const char *name, const char *text, size_t len)
{
	if (nsources == capsources) {
		capsources = capsources ? capsources * 2 : 16;
		Source *ns = realloc(sources, (size_t)capsources * sizeof *ns);
		if (!ns) {
			fputs("snell: error: out of memory\n", stderr);
			exit(1);
		}
		sources = ns;
	}
	Source *s = &sources[nsources++];
	s->name = strdup(name);
	if (!s->name) {
		fputs("snell: error: out of memory\n", stderr);
		exit(1);
	}
	s->text = text;
	s->len = len;
	return s->name;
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

/* Quote the line and put a caret under the column. Tabs before the column
 * are copied so that the caret lines up whatever the terminal's tab width. */
static void quote_line(SrcLoc loc)
{
	const Source *s = find_source(loc.file);
	if (!s || loc.line < 1)
		return;
	size_t i = 0;
	for (int line = 1; line < loc.line && i < s->len; i++)
		if (s->text[i] == '\n')
			line++;
	if (i >= s->len && loc.line > 1)
		return;
	size_t end = i;
	while (end < s->len && s->text[end] != '\n' && s->text[end] != '\r')
		end++;
	fprintf(stderr, "%.*s\n", (int)(end - i), s->text + i);
	for (int c = 1; c < loc.col && i + (size_t)(c - 1) < end; c++)
		fputc(s->text[i + (size_t)(c - 1)] == '\t' ? '\t' : ' ', stderr);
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
	for (int i = 0; i < nsources; i++)
		free(sources[i].name);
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
