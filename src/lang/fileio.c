/* fileio.c: the scene language's own files: #fopen, #read, #write, #fclose.
 *
 * A scene may write text (HTML pages, include files it then includes, data
 * for a later frame) and read back comma-separated data: floats, vectors
 * and string literals. As in POV-Ray 3.7:
 *   - #fopen defines a global file identifier; `read` looks the file up
 *     like an include (working folder, library paths), `write` and
 *     `append` create it in the working folder;
 *   - #read assigns each named identifier the next datum; the datum after
 *     the last one is the end of the file, and the identifier of the file
 *     then becomes undefined, which is what `#while (defined(F))` tests;
 *     when the last datum has no comma after it, the end is found at once;
 *   - #write prints strings as they are, floats as "%g" and vectors as
 *     "<%g,%g,...> " (with the space), and the integer types (`uint8`,
 *     `sint16be`, ...) as raw bytes, rounded and clamped to their range;
 *   - #fclose of an identifier that is not an open file does nothing.
 * A file read is lexed whole once, with the scene's own lexer, so a bad
 * datum is reported at its line and column in the data file.
 */
#define _POSIX_C_SOURCE 200809L
#include "lang/directive.h"
#include "lang/expr.h"
#include "lang/keywords.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct UserFile {
	const char *name;              /* as the scene gave it (parse arena) */
	FILE *out;                     /* write or append; NULL when reading */
	const TokFile *in;             /* read: the whole file, lexed */
	int pos;                       /* next token of `in` */
	UserFile *next;                /* every file opened, closed by dir_free */
};

void fileio_close_all(Parse *p)
{
	for (UserFile *u = p->user_files; u; u = u->next)
		if (u->out) {
			fclose(u->out);
			u->out = NULL;
		}
	p->user_files = NULL;
}

static UserFile *file_of(const PTok *t)
{
	if (t->t.kind == TK_IDENT && t->sym && t->sym->val.kind == VAL_FILE)
		return t->sym->val.ptr;
	return NULL;
}

static void expect(Parse *p, int c, const char *what)
{
	PTok t = tok_next(p);
	if (t.t.kind != TK_PUNCT || t.t.code != c)
		parse_expected(p, &t, what);
}

static bool next_is(Parse *p, int c)
{
	const PTok *t = tok_peek(p);
	return t->t.kind == TK_PUNCT && t->t.code == c;
}

/* fopen = "#fopen" IDENT string_expr ( "read" | "write" | "append" ) ; */
void fileio_fopen(Parse *p, const Token *d)
{
	(void)d;
	Token id = tok_raw_next(p);
	if (id.kind == TK_KEYWORD)
		diag_error(id.loc, "`%.*s` is a reserved word and cannot be used as the name of a file",
		           id.len, id.text);
	if (id.kind != TK_IDENT) {
		char buf[96];
		diag_error(id.loc, "expected an identifier to name the file in #fopen, found %s",
		           lex_describe(&id, buf, sizeof buf));
	}
	SrcLoc name_at = tok_peek(p)->t.loc;
	char *name = expr_string(p);
	PTok mode = tok_next(p);
	int m = mode.t.kind == TK_KEYWORD ? mode.t.code : -1;
	if (m != KW_READ && m != KW_WRITE && m != KW_APPEND)
		parse_expected(p, &mode, "`read`, `write` or `append` after the file name in #fopen");
	UserFile *u = arena_alloc(&p->arena, sizeof *u);
	memset(u, 0, sizeof *u);
	u->name = name;
	if (m == KW_READ) {
		char *path = dir_find_file(p, name);
		u->in = dir_load_data_file(p, path, name);
		if (!u->in)
			diag_error(name_at, "cannot open file '%s' for reading: %s", name, strerror(errno));
	} else {
		u->out = fopen(name, m == KW_WRITE ? "w" : "a");
		if (!u->out)
			diag_error(name_at, "cannot open file '%s' for %s: %s", name,
			           m == KW_WRITE ? "writing" : "appending", strerror(errno));
		dir_forget_file(p, name);      /* an include of it reads what is written now */
	}
	u->next = p->user_files;
	p->user_files = u;
	Sym *s = sym_define(&p->syms, p->syms.global, id.text, id.len);
	memset(&s->val, 0, sizeof s->val);
	s->val.kind = VAL_FILE;
	s->val.ptr = u;
}

static void close_file(Sym *s)
{
	UserFile *u = s->val.ptr;
	if (u->out) {
		fclose(u->out);
		u->out = NULL;
	}
	u->in = NULL;
	memset(&s->val, 0, sizeof s->val);   /* no longer defined() */
}

/* fclose = "#fclose" IDENT ; */
void fileio_fclose(Parse *p, const Token *d)
{
	(void)d;
	Token id = tok_raw_next(p);
	if (id.kind != TK_IDENT)
		return;
	Sym *s = sym_lookup(&p->syms, id.text, id.len);
	if (s && s->val.kind == VAL_FILE)
		close_file(s);
}

/* ---- reading data ---- */

static const Token *dpeek(UserFile *u) { return &u->in->toks.tok[u->pos]; }
static const Token *dnext(UserFile *u)
{
	const Token *t = dpeek(u);
	if (t->kind != TK_EOF)
		u->pos++;
	return t;
}
static bool dpunct(UserFile *u, int c)
{
	const Token *t = dpeek(u);
	return t->kind == TK_PUNCT && t->code == c;
}

_Noreturn static void bad_datum(const Token *t, const char *what)
{
	char buf[96];
	diag_error(t->loc, "expected %s in the data file, found %s", what, lex_describe(t, buf, sizeof buf));
}

/* A signed number: any run of '+' and '-' before a literal. */
static double datum_float(UserFile *u)
{
	double sign = 1;
	while (dpunct(u, '+') || dpunct(u, '-'))
		if (dnext(u)->code == '-')
			sign = -sign;
	const Token *t = dnext(u);
	if (t->kind != TK_NUMBER)
		bad_datum(t, "a number");
	return sign * t->num;
}

/* One datum into *v; false at the end of the file (v untouched). */
static bool read_datum(Parse *p, UserFile *u, Value *v)
{
	const Token *t = dpeek(u);
	if (t->kind == TK_EOF)
		return false;
	Value out;
	memset(&out, 0, sizeof out);
	if (t->kind == TK_STRING) {
		dnext(u);
		out.kind = VAL_STRING;
		out.str = expr_decode_string(p, t);
	} else if (t->kind == TK_PUNCT && t->code == '<') {
		dnext(u);
		int n = 0;
		double c[5];
		while (!dpunct(u, '>')) {
			if (n == 5)
				diag_error(dpeek(u)->loc, "vector data too long in the data file (at most 5 components)");
			c[n++] = datum_float(u);
			if (dpunct(u, ','))
				dnext(u);
		}
		dnext(u);
		if (n < 2)
			diag_error(t->loc, "a vector in the data file needs at least 2 components");
		out.kind = n == 5 ? VAL_COLOUR : VAL_VECTOR;
		out.n = n;
		for (int i = 0; i < n; i++)
			out.v[i] = n == 5 ? (float)c[i] : c[i];
	} else if ((t->kind == TK_PUNCT && (t->code == '+' || t->code == '-')) || t->kind == TK_NUMBER) {
		out.kind = VAL_FLOAT;
		out.n = 1;
		out.v[0] = datum_float(u);
	} else {
		bad_datum(t, "a float, a vector or a string literal");
	}
	*v = out;
	return true;
}

/* read = "#read" "(" IDENT [ "," ] IDENT { [ "," ] IDENT } ")" ; */
void fileio_read(Parse *p, const Token *d)
{
	(void)d;
	expect(p, '(', "'(' after #read");
	PTok ft = tok_next(p);
	UserFile *u = file_of(&ft);
	if (!u)
		parse_expected(p, &ft, "an open file's identifier in #read");
	if (!u->in)
		diag_error(ft.t.loc, "cannot read from '%s': it is open for writing", u->name);
	Sym *fsym = ft.sym;
	bool at_end = false;
	if (next_is(p, ','))
		tok_next(p);
	while (!next_is(p, ')')) {
		PTok it = tok_next(p);
		Token id = it.t;
		if (id.kind != TK_IDENT)
			parse_expected(p, &it, "an identifier to read into");
		if (!at_end) {
			Value v;
			if (read_datum(p, u, &v)) {
				Sym *s = sym_lookup(&p->syms, id.text, id.len);
				if (!s)
					s = sym_define(&p->syms, p->syms.global, id.text, id.len);
				s->val = v;
				/* the separator after a datum; with none, the next token
				 * tells whether this was the last */
				if (dpunct(u, ','))
					dnext(u);
				else if (dpeek(u)->kind == TK_EOF)
					at_end = true;
			} else {
				at_end = true;
			}
		}
		if (next_is(p, ','))
			tok_next(p);
	}
	tok_next(p);
	if (at_end)
		close_file(fsym);
}

/* ---- writing ---- */

static void write_int(FILE *f, int type, const Value *v, SrcLoc at)
{
	long lo, hi;
	int bytes;
	bool big = false;
	switch (type) {
	case KW_SINT8: lo = -128; hi = 127; bytes = 1; break;
	case KW_UINT8: lo = 0; hi = 255; bytes = 1; break;
	case KW_SINT16BE: big = true; /* fall through */
	case KW_SINT16LE: lo = -32768; hi = 32767; bytes = 2; break;
	case KW_UINT16BE: big = true; /* fall through */
	case KW_UINT16LE: lo = 0; hi = 65535; bytes = 2; break;
	case KW_SINT32BE: big = true; /* fall through */
	default: lo = -2147483647L - 1; hi = 2147483647L; bytes = 4; break;
	}
	if (v->kind != VAL_FLOAT && v->kind != VAL_VECTOR && v->kind != VAL_COLOUR)
		diag_error(at, "expected a float or a vector after `%s` in #write", kw_name(type));
	int n = v->kind == VAL_FLOAT ? 1 : v->n;
	for (int i = 0; i < n; i++) {
		double x = v->v[i];
		long val = x <= lo ? lo : x >= hi ? hi : (long)floor(x + 0.5);
		for (int j = 0; j < bytes; j++) {
			int shift = (big ? bytes - 1 - j : j) * 8;
			fputc((int)((unsigned long)val >> shift) & 0xff, f);
		}
	}
}

static bool int_type(int code)
{
	switch (code) {
	case KW_SINT8: case KW_UINT8: case KW_SINT16BE: case KW_SINT16LE: case KW_UINT16BE:
	case KW_UINT16LE: case KW_SINT32BE: case KW_SINT32LE:
		return true;
	}
	return false;
}

/* write = "#write" "(" IDENT { [ "," ] write_item } ")" ;
 * write_item = string_expr | add | ( "sint8" | "uint8" | "sint16be" | "sint16le" |
 *     "uint16be" | "uint16le" | "sint32be" | "sint32le" ) add { add } ; */
void fileio_write(Parse *p, const Token *d)
{
	(void)d;
	expect(p, '(', "'(' after #write");
	PTok ft = tok_next(p);
	UserFile *u = file_of(&ft);
	if (!u)
		parse_expected(p, &ft, "an open file's identifier in #write");
	if (!u->out)
		diag_error(ft.t.loc, "cannot write to '%s': it is open for reading", u->name);
	for (;;) {
		if (next_is(p, ',')) {
			tok_next(p);
			continue;
		}
		if (next_is(p, ')'))
			break;
		const PTok *t = tok_peek(p);
		int type = t->t.kind == TK_KEYWORD && int_type(t->t.code) ? t->t.code : 0;
		SrcLoc at = t->t.loc;
		if (type)
			tok_next(p);
		Value v;
		expr_add(p, &v);             /* as in POV-Ray: a '<' starts a vector here */
		if (type) {
			/* the type holds up to the next ',' or ')' */
			write_int(u->out, type, &v, at);
			while (!next_is(p, ',') && !next_is(p, ')')) {
				at = tok_peek(p)->t.loc;
				expr_add(p, &v);
				write_int(u->out, type, &v, at);
			}
			continue;
		}
		switch (v.kind) {
		case VAL_STRING:
			fputs(v.str, u->out);
			break;
		case VAL_FLOAT:
			fprintf(u->out, "%g", v.v[0]);
			break;
		case VAL_VECTOR:
		case VAL_COLOUR:
			fputc('<', u->out);
			for (int i = 0; i < v.n; i++)
				fprintf(u->out, i ? ",%g" : "%g", v.v[i]);
			fputs("> ", u->out);
			break;
		default:
			diag_error(at, "expected a string, a float or a vector to #write, found %s %s",
			           val_kind_article(v.kind), val_kind_name(v.kind));
		}
	}
	tok_next(p);
	if (ferror(u->out))
		diag_error(ft.t.loc, "cannot write to '%s': %s", u->name, strerror(errno));
}
