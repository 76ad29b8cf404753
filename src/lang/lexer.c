/* lexer.c: POV-Ray scene text -> an array of located tokens.
 *
 * The lexer is pure: it knows comments, numbers, strings, words and
 * punctuation, and nothing of what they mean. A `#` followed by a word
 * becomes one directive token; running it is directive.c's business. A file
 * is lexed once, whole, so that loops and macros can later jump back to a
 * token index instead of re-reading text.
 */
#include "lang/lexer.h"
#include "lang/keywords.h"

#include <ctype.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	const char *name, *p, *end;
	int line, col;
	TokArray *out;
} Lexer;

static SrcLoc here(const Lexer *lx)
{
	SrcLoc l = {lx->name, lx->line, lx->col};
	return l;
}

/* A line ends at LF, CRLF or a lone CR (old Mac files); POV-Ray counts
 * lines the same way. */
static bool at_line_end(const Lexer *lx)
{
	return *lx->p == '\n' || (*lx->p == '\r' && (lx->p + 1 >= lx->end || lx->p[1] != '\n'));
}

static void advance(Lexer *lx)
{
	if (at_line_end(lx)) {
		lx->line++;
		lx->col = 1;
	} else {
		lx->col++;
	}
	lx->p++;
}

static Token *push(Lexer *lx, TokKind kind, SrcLoc loc, const char *text, int len)
{
	TokArray *a = lx->out;
	if (a->n == a->cap) {
		a->cap = a->cap ? a->cap * 2 : 1024;
		Token *nt = realloc(a->tok, (size_t)a->cap * sizeof *nt);
		if (!nt)
			diag_fatal("out of memory lexing %s", lx->name);
		a->tok = nt;
	}
	Token *t = &a->tok[a->n++];
	memset(t, 0, sizeof *t);
	t->kind = kind;
	t->loc = loc;
	t->text = text;
	t->len = len;
	return t;
}

/* Whitespace per POV-Ray: anything isspace, plus NUL and Ctrl-Z, which
 * old DOS files carry. Comments nest for the block form. */
static void skip_space(Lexer *lx)
{
	while (lx->p < lx->end) {
		unsigned char c = (unsigned char)*lx->p;
		if (isspace(c) || c == 0 || c == 26) {
			advance(lx);
		} else if (c == '/' && lx->p + 1 < lx->end && lx->p[1] == '/') {
			while (lx->p < lx->end && *lx->p != '\n' && *lx->p != '\r')
				advance(lx);
		} else if (c == '/' && lx->p + 1 < lx->end && lx->p[1] == '*') {
			SrcLoc open = here(lx);
			int depth = 0;
			do {
				if (lx->p + 1 < lx->end && lx->p[0] == '/' && lx->p[1] == '*') {
					depth++;
					advance(lx);
					advance(lx);
				} else if (lx->p + 1 < lx->end && lx->p[0] == '*' && lx->p[1] == '/') {
					depth--;
					advance(lx);
					advance(lx);
				} else if (lx->p < lx->end) {
					advance(lx);
				} else {
					diag_error(open, "no '*/' closing this comment");
				}
			} while (depth > 0);
		} else {
			return;
		}
	}
}

static int is_word_start(int c) { return isalpha(c) || c == '_'; }
static int is_word_char(int c) { return isalnum(c) || c == '_'; }

static void lex_number(Lexer *lx)
{
	SrcLoc loc = here(lx);
	const char *s = lx->p;
	while (lx->p < lx->end && isdigit((unsigned char)*lx->p))
		advance(lx);
	if (lx->p < lx->end && *lx->p == '.')
		advance(lx);
	while (lx->p < lx->end && isdigit((unsigned char)*lx->p))
		advance(lx);
	if (lx->p < lx->end && (*lx->p == 'e' || *lx->p == 'E')) {
		const char *q = lx->p + 1;
		if (q < lx->end && (*q == '+' || *q == '-'))
			q++;
		if (q < lx->end && isdigit((unsigned char)*q)) {
			while (lx->p < q)
				advance(lx);
			while (lx->p < lx->end && isdigit((unsigned char)*lx->p))
				advance(lx);
		}
	}
	int len = (int)(lx->p - s);
	if (len > 255)
		diag_error(loc, "numeric literal longer than 255 characters");
	char buf[256];
	memcpy(buf, s, (size_t)len);
	buf[len] = 0;
	Token *t = push(lx, TK_NUMBER, loc, s, len);
	t->num = strtod(buf, NULL);
	if (isinf(t->num))
		diag_warning(loc, "number %s is beyond the range of a double; it is read as infinity", buf);
}

/* Only \" matters here: it must not end the string. Other escapes are
 * decoded where the string is used (file names are never decoded). As in
 * POV-Ray a string may span lines (the line breaks are part of it), but a
 * backslash may not end a line inside one. */
static void lex_string(Lexer *lx)
{
	SrcLoc loc = here(lx);
	advance(lx);
	const char *s = lx->p;
	while (lx->p < lx->end && *lx->p != '"') {
		if (*lx->p == '\\' && lx->p + 1 < lx->end) {
			if (lx->p[1] == '\n' || lx->p[1] == '\r')
				diag_error(here(lx), "a backslash ends this line inside a string "
				           "(the string opened at line %d, column %d)", loc.line, loc.col);
			advance(lx);
		}
		advance(lx);
	}
	if (lx->p >= lx->end)
		diag_error(loc, "string not closed before the end of the file (a string may span lines, so it runs on from here)");
	int len = (int)(lx->p - s);
	advance(lx);
	push(lx, TK_STRING, loc, s, len);
}

static void lex_word(Lexer *lx, TokKind as, SrcLoc loc)
{
	const char *s = lx->p;
	while (lx->p < lx->end && is_word_char((unsigned char)*lx->p))
		advance(lx);
	int len = (int)(lx->p - s);
	if (len > 255)
		diag_error(loc, "identifier longer than 255 characters");
	int kw = kw_lookup(s, len);
	if (as == TK_DIRECTIVE) {
		Token *t = push(lx, TK_DIRECTIVE, loc, s, len);
		t->code = kw;
		return;
	}
	Token *t = push(lx, kw >= 0 ? TK_KEYWORD : TK_IDENT, loc, s, len);
	t->code = kw;
}

static int two_char(const char *p, const char *end)
{
	if (p + 1 >= end || p[1] != '=')
		return 0;
	switch (p[0]) {
	case '<': return PUNCT_LE;
	case '>': return PUNCT_GE;
	case '!': return PUNCT_NE;
	}
	return 0;
}

/* POV-Ray only says which byte it met; say what kind of byte it is. */
_Noreturn static void illegal(SrcLoc loc, unsigned char c)
{
	if (c > ' ' && c < 127)
		diag_error(loc, "illegal character '%c' (0x%02x) in input file", c, c);
	if (c < ' ' || c == 127)
		diag_error(loc, "illegal control character 0x%02x in input file (is this a binary file?)", c);
	diag_error(loc, "illegal byte 0x%02x in input file: outside strings and comments a scene must be "
	           "plain ASCII", c);
}

void lex_file(const char *name, const char *text, size_t len, TokArray *out)
{
	Lexer lx = {name, text, text + len, 1, 1, out};
	out->n = 0;
	if (len >= 3 && memcmp(text, "\xEF\xBB\xBF", 3) == 0)
		lx.p += 3;
	else if (len >= 2 && (memcmp(text, "\xFF\xFE", 2) == 0 || memcmp(text, "\xFE\xFF", 2) == 0))
		diag_error(here(&lx), "the file is UTF-16 (it starts with a UTF-16 byte order mark); scene "
		           "files must be ASCII or UTF-8");
	/* End of file is placed just after the last token, so that "found end
	 * of file" quotes the line where the text stopped. */
	SrcLoc last_end = here(&lx);
	for (;;) {
		skip_space(&lx);
		if (lx.p >= lx.end)
			break;
		unsigned char c = (unsigned char)*lx.p;
		SrcLoc loc = here(&lx);
		if (isdigit(c) || (c == '.' && lx.p + 1 < lx.end && isdigit((unsigned char)lx.p[1]))) {
			lex_number(&lx);
		} else if (c == '"') {
			lex_string(&lx);
		} else if (is_word_start(c)) {
			lex_word(&lx, TK_IDENT, loc);
		} else if (c == '#') {
			/* As in POV-Ray, space and comments may follow the '#', and a
			 * '#' before anything but a word is dropped (a stray '#' at
			 * the end of a line); the directive layer drops it before a
			 * word that names no directive. */
			advance(&lx);
			skip_space(&lx);
			if (lx.p < lx.end && is_word_start((unsigned char)*lx.p))
				lex_word(&lx, TK_DIRECTIVE, loc);
		} else if (two_char(lx.p, lx.end)) {
			Token *t = push(&lx, TK_PUNCT, loc, lx.p, 2);
			t->code = two_char(lx.p, lx.end);
			advance(&lx);
			advance(&lx);
		} else if (strchr("{}()[]<>=+-*/,;.?:!&|", c) && c) {
			Token *t = push(&lx, TK_PUNCT, loc, lx.p, 1);
			t->code = c;
			advance(&lx);
		} else {
			illegal(loc, c);
		}
		last_end = here(&lx);
	}
	push(&lx, TK_EOF, last_end, lx.end, 0);
}

void lex_free(TokArray *a)
{
	free(a->tok);
	a->tok = NULL;
	a->n = a->cap = 0;
}

const char *lex_describe(const Token *t, char *buf, size_t n)
{
	switch (t->kind) {
	case TK_EOF:
		snprintf(buf, n, "end of file");
		break;
	case TK_NUMBER:
		snprintf(buf, n, "number %.*s", t->len, t->text);
		break;
	case TK_STRING:
		snprintf(buf, n, "string \"%.*s\"", t->len > 40 ? 40 : t->len, t->text);
		break;
	case TK_IDENT:
		snprintf(buf, n, "identifier `%.*s`", t->len, t->text);
		break;
	case TK_KEYWORD:
		snprintf(buf, n, "`%.*s`", t->len, t->text);
		break;
	case TK_DIRECTIVE:
		snprintf(buf, n, "`#%.*s`", t->len, t->text);
		break;
	case TK_PUNCT:
		snprintf(buf, n, "'%.*s'", t->len, t->text);
		break;
	}
	return buf;
}
