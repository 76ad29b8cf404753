/* directive.c: the language layer between the lexer and the parser.
 *
 * Every file is lexed once into a token array. The stream the parser reads
 * is a stack of token sources: the main file, included files and macro
 * bodies, each an index range into one of those arrays. Directives are run
 * here as they come up, so the parser never sees a `#`: a false #if branch
 * is skipped by walking indices, a #while or #for jumps back to a
 * remembered index, and a macro call pushes its body with a fresh scope.
 * Expressions inside directives are parsed by expr.c reading this same
 * stream, so directives may nest anywhere, as in POV-Ray.
 */
#define _POSIX_C_SOURCE 200809L
#include "lang/directive.h"
#include "lang/expr.h"
#include "lang/keywords.h"
#include "base/file.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

/* configure's --with-povray-includes (config.h's POV_INCLUDE_DIR). */
const char *dir_pov_include_dir(void)
{
#ifdef POV_INCLUDE_DIR
	if (POV_INCLUDE_DIR[0])
		return POV_INCLUDE_DIR;
#endif
	return "/usr/share/povray-3.7/include";
}

/* POV-Ray's own limits, so that a scene one accepts the other accepts too:
 * at most 32 files open at once, the scene included; at most 98 macro calls
 * and include files (each opens one of its 100 symbol tables, two of which
 * it keeps for itself); and at most 199 #if, #while, #for, #switch and macro
 * calls open at once, counting those inside a skipped branch. */
enum { MAX_FILES = 32, MAX_TABLES = 98, MAX_OPEN = 199, MAX_MACRO_PARAMS = 55 };

static int open_macros(const Parse *p)
{
	int n = 0;
	for (int i = 0; i < p->nframes; i++)
		n += p->frames[i].kind == FR_MACRO;
	return n;
}

/* `more` blocks are about to open on top of the control stack. */
static void check_open(Parse *p, int more, SrcLoc at)
{
	if (p->nctl + open_macros(p) + more > MAX_OPEN)
		diag_error(at, "#if, #while, #for, #switch and macro calls nested more than %d deep", MAX_OPEN);
}

static void ctl_push(Parse *p, CtlKind kind, SrcLoc loc)
{
	check_open(p, 1, loc);
	if (p->nctl == p->capctl) {
		int cap = p->capctl ? p->capctl * 2 : 32;
		Ctl *n = realloc(p->ctl, (size_t)cap * sizeof *n);
		if (!n)
			diag_fatal("out of memory");
		p->ctl = n;
		p->capctl = cap;
	}
	Ctl *c = &p->ctl[p->nctl++];
	memset(c, 0, sizeof *c);
	c->kind = kind;
	c->loc = loc;
}

static Frame *top(Parse *p) { return &p->frames[p->nframes - 1]; }

static Frame *frame_push(Parse *p, FrameKind kind, const TokFile *f, int pos, int end, SrcLoc call)
{
	/* the main file's frame is not counted */
	if (p->nframes > MAX_TABLES)
		diag_error(call, "macro calls and include files nested more than %d deep (runaway recursion?)",
		           MAX_TABLES);
	if (kind == FR_MACRO)
		check_open(p, 1, call);
	if (p->nframes == p->capframes) {
		int cap = p->capframes ? p->capframes * 2 : 16;
		Frame *n = realloc(p->frames, (size_t)cap * sizeof *n);
		if (!n)
			diag_fatal("out of memory");
		p->frames = n;
		p->capframes = cap;
	}
	Frame *fr = &p->frames[p->nframes++];
	memset(fr, 0, sizeof *fr);
	fr->kind = kind;
	fr->file = f;
	fr->pos = pos;
	fr->end = end;
	fr->ctl_base = p->nctl;
	fr->call = call;
	return fr;
}

/* The tokens of f are about to be read again: remember their lookups
 * from now on (at 16 bytes a token; a file of millions of tokens is data,
 * read once, and goes without). */
static void want_memo(Parse *p, const TokFile *f)
{
	enum { MEMO_MAX_TOKENS = 1 << 20 };
	if (f->memo || f->toks.n > MEMO_MAX_TOKENS)
		return;
	for (int i = 0; i < p->nfiles; i++)
		if (p->files[i] == f)
			p->files[i]->memo = calloc((size_t)f->toks.n, sizeof *f->memo);   /* NULL: no memo */
}

/* sym_lookup of the identifier at token pos of f, through f's memo. */
static Sym *lookup_at(Parse *p, const TokFile *f, int pos)
{
	const Token *t = &f->toks.tok[pos];
	if (!f->memo)
		return sym_lookup(&p->syms, t->text, t->len);
	SymMemo *m = &f->memo[pos];
	if (m->gen != p->syms.gen) {
		m->sym = sym_lookup(&p->syms, t->text, t->len);
		m->gen = p->syms.gen;
	}
	return m->sym;
}

static const char *ctl_name(CtlKind k)
{
	switch (k) {
	case CTL_IF: return "#if";
	case CTL_WHILE: return "#while";
	case CTL_FOR: return "#for";
	case CTL_SWITCH: return "#switch";
	}
	return "#if";
}

/* Leave the finished top frame. Only the main file's end stays: it is the
 * parser's end of file. */
static bool frame_pop(Parse *p)
{
	Frame *fr = top(p);
	if (p->nctl > fr->ctl_base) {
		Ctl *c = &p->ctl[p->nctl - 1];
		diag_error(c->loc, "%s has no matching #end before the end of this %s",
		           ctl_name(c->kind), fr->kind == FR_MACRO ? "macro" : "file");
	}
	if (p->nframes == 1)
		return false;
	sym_pop(&p->syms);
	p->nframes--;
	return true;
}

/* The raw token at the current position, leaving finished sources. */
static const Token *raw_peek(Parse *p)
{
	for (;;) {
		Frame *fr = top(p);
		if (fr->pos < fr->end && fr->file->toks.tok[fr->pos].kind != TK_EOF)
			return &fr->file->toks.tok[fr->pos];
		if (!frame_pop(p))
			return &fr->file->toks.tok[fr->file->toks.n - 1];
	}
}

const Token *tok_raw_peek(Parse *p) { return raw_peek(p); }

Token tok_raw_next(Parse *p)
{
	const Token *t = raw_peek(p);
	Token r = *t;
	if (t->kind != TK_EOF)
		top(p)->pos++;
	p->prev = t;
	return r;
}

bool tok_raw_is(Parse *p, int c)
{
	if (p->have_look)
		return p->look.t.kind == TK_PUNCT && p->look.t.code == c;
	/* Do not leave a macro or file here: its end may still hold a ';'
	 * for an outer #declare, which raw_peek would find correctly anyway. */
	const Token *t = raw_peek(p);
	return t->kind == TK_PUNCT && t->code == c;
}

_Noreturn void parse_expected(Parse *p, const PTok *found, const char *what)
{
	char buf[128];
	(void)p;
	if (found->t.kind == TK_KEYWORD && !kw_supported(found->t.code))
		parse_unsupported(p, &found->t);
	if (found->t.kind == TK_IDENT && found->sym && found->sym->val.kind == VAL_LAZY)
		expr_lazy_used(p, found->sym->val.ptr, &found->t);   /* the real reason */
	if (found->t.kind == TK_IDENT && !found->sym)
		diag_error(found->t.loc, "expected %s, found undeclared identifier `%.*s`", what,
		           found->t.len, found->t.text);
	if (found->t.kind == TK_IDENT)
		diag_error(found->t.loc, "expected %s, found identifier `%.*s` (%s %s)", what,
		           found->t.len, found->t.text, val_kind_article(found->sym->val.kind),
		           val_kind_name(found->sym->val.kind));
	diag_error(found->t.loc, "expected %s, found %s", what, lex_describe(&found->t, buf, sizeof buf));
}

_Noreturn void parse_unsupported(Parse *p, const Token *t)
{
	if (p->lazy_jmp) {
		p->lazy_loc = t->loc;
		p->lazy_kw = t->code;
		longjmp(*p->lazy_jmp, 1);
	}
	if (t->kind == TK_DIRECTIVE)
		diag_error(t->loc, "`#%.*s` is not supported yet", t->len, t->text);
	diag_error(t->loc, "`%.*s` is not supported yet", t->len, t->text);
}

_Noreturn void parse_unsupported_as(Parse *p, const Token *t, int kw, const char *what)
{
	if (p->lazy_jmp) {
		p->lazy_loc = t->loc;
		p->lazy_kw = kw;
		longjmp(*p->lazy_jmp, 1);
	}
	diag_error(t->loc, "%s is not supported yet", what);
}

/* ---- reading and lexing files ---- */


/* Take `text` (malloc'ed) as a file of the parse and lex it. The file
 * joins p->files before anything else can fail, so that dir_free() owns
 * every piece whatever error unwinds the parse. */
static TokFile *add_file(Parse *p, const char *path, const char *shown, char *text, size_t len)
{
	TokFile **files = realloc(p->files, (size_t)(p->nfiles + 1) * sizeof *files);
	TokFile *f = files ? calloc(1, sizeof *f) : NULL;
	if (files)
		p->files = files;
	if (!f) {
		free(text);
		diag_fatal("out of memory reading '%s'", shown);
	}
	p->files[p->nfiles++] = f;
	f->text = text;
	f->len = len;
	f->path = strdup(path);
	if (!f->path)
		diag_fatal("out of memory reading '%s'", shown);
	f->name = diag_register_source(shown, text, len);
	lex_file(f->name, f->text, f->len, &f->toks);
	return f;
}

static const TokFile *load(Parse *p, const char *path, const char *shown)
{
	for (int i = 0; i < p->nfiles; i++)
		if (strcmp(p->files[i]->path, path) == 0)
			return p->files[i];
	size_t len;
	char *text = file_read_all(path, &len);
	if (!text && errno == ENOMEM)
		diag_fatal("out of memory reading '%s'", shown);
	if (!text)
		return NULL;
	return add_file(p, path, shown, text, len);
}

const TokFile *dir_load_data_file(Parse *p, const char *path, const char *shown)
{
	size_t len;
	char *text = file_read_all(path, &len);
	if (!text && errno == ENOMEM)
		diag_fatal("out of memory reading '%s'", shown);
	if (!text)
		return NULL;
	/* a key no include path can equal, so includes never find it */
	char key[4200];
	snprintf(key, sizeof key, "\001%.4000s", path);
	return add_file(p, key, shown, text, len);
}

void dir_forget_file(Parse *p, const char *name)
{
	for (int i = 1; i < p->nfiles; i++) {
		const char *fp = p->files[i]->path;
		size_t n = strlen(fp), m = strlen(name);
		if (strcmp(fp, name) == 0 || (n > m && fp[n - m - 1] == '/' && strcmp(fp + n - m, name) == 0))
			p->files[i]->path[0] = 1;     /* no longer matches any path */
	}
}

static bool file_exists(const char *path)
{
	return access(path, R_OK) == 0;
}

/* §12.3: each candidate name in the working directory, then each library
 * path, then the installed include directory, and (snell's addition, as a
 * last resort) the folder of the main scene file. The path found is in the
 * parse arena, so an error after this cannot leak it. */
static char *find_include(Parse *p, const char *name)
{
	char cand[3][1024];
	if (strlen(name) > 1000)
		return NULL;
	int ncand = 0;
	size_t n = strlen(name);
	bool has_ext = n > 4 && (strcmp(name + n - 4, ".inc") == 0 || strcmp(name + n - 4, ".INC") == 0);
	if (has_ext) {
		snprintf(cand[ncand++], sizeof cand[0], "%s", name);
	} else {
		snprintf(cand[ncand++], sizeof cand[0], "%s.inc", name);
		snprintf(cand[ncand++], sizeof cand[0], "%s.INC", name);
		snprintf(cand[ncand++], sizeof cand[0], "%s", name);
	}
	char path[4096];
	for (int c = 0; c < ncand; c++) {
		if (file_exists(cand[c]))
			return arena_strdup(&p->arena, cand[c]);
		if (cand[c][0] == '/')
			continue;
		for (int i = 0; i < p->opt->nlib; i++) {
			const char *lp = p->opt->lib_paths[i];
			size_t l = strlen(lp);
			snprintf(path, sizeof path, "%.2000s%s%.1020s", lp, l && lp[l - 1] == '/' ? "" : "/", cand[c]);
			if (file_exists(path))
				return arena_strdup(&p->arena, path);
		}
		snprintf(path, sizeof path, "%s/%.1020s", dir_pov_include_dir(), cand[c]);
		if (file_exists(path))
			return arena_strdup(&p->arena, path);
	}
	const char *main_path = p->files[0]->path;
	const char *slash = strrchr(main_path, '/');
	if (slash) {
		for (int c = 0; c < ncand; c++) {
			snprintf(path, sizeof path, "%.*s/%.1020s", (int)(slash - main_path) > 2000 ? 2000 : (int)(slash - main_path), main_path, cand[c]);
			if (file_exists(path))
				return arena_strdup(&p->arena, path);
		}
	}
	return NULL;
}

char *dir_find_file(Parse *p, const char *name)
{
	if (strlen(name) > 1000 || file_exists(name) || name[0] == '/')
		return arena_strdup(&p->arena, name);
	char path[4096];
	for (int i = 0; i < p->opt->nlib; i++) {
		const char *lp = p->opt->lib_paths[i];
		size_t l = strlen(lp);
		snprintf(path, sizeof path, "%.2000s%s%.1020s", lp, l && lp[l - 1] == '/' ? "" : "/", name);
		if (file_exists(path))
			return arena_strdup(&p->arena, path);
	}
	snprintf(path, sizeof path, "%s/%.1020s", dir_pov_include_dir(), name);
	if (file_exists(path))
		return arena_strdup(&p->arena, path);
	const char *main_path = p->files[0]->path;
	const char *slash = strrchr(main_path, '/');
	if (slash) {
		int n = (int)(slash - main_path) > 2000 ? 2000 : (int)(slash - main_path);
		snprintf(path, sizeof path, "%.*s/%.1020s", n, main_path, name);
		if (file_exists(path))
			return arena_strdup(&p->arena, path);
	}
	return arena_strdup(&p->arena, name);
}

void dir_init(Parse *p, const Options *opt, Scene *scene)
{
	static const Token none = {.kind = TK_EOF};
	memset(p, 0, sizeof *p);
	p->prev = &none;
	p->opt = opt;
	p->scene = scene;
	sym_init(&p->syms, &p->arena);
	p->max_iterations = opt->max_iterations > 0 ? opt->max_iterations : 10000000L;
	p->lang_version = opt->version > 0 ? opt->version : 3.7;
	p->version_seen = opt->version > 0;
	dir_version_noise(p);
}

void dir_version_noise(Parse *p)
{
	Settings *s = &p->scene->settings;
	if (!s->noise_generator_set)
		s->noise_generator = p->lang_version < 3.5 - 1e-9 ? 1 : 2;
}

void dir_free(Parse *p)
{
	fileio_close_all(p);
	for (int i = 0; i < p->nfiles; i++) {
		lex_free(&p->files[i]->toks);
		free(p->files[i]->memo);
		diag_adopt_text(p->files[i]->text);
		free(p->files[i]->path);
		free(p->files[i]);
	}
	free(p->files);
	free(p->frames);
	free(p->ctl);
	free(p->rng);
	arena_free(&p->arena);
	p->files = NULL;
	p->frames = NULL;
	p->ctl = NULL;
	p->rng = NULL;
}

void dir_open_text(Parse *p, const char *name, const char *text)
{
	size_t len = strlen(text);
	char *copy = malloc(len + 1);
	if (!copy)
		diag_fatal("out of memory reading '%s'", name);
	memcpy(copy, text, len + 1);
	TokFile *f = add_file(p, name, name, copy, len);
	SrcLoc none = {NULL, 0, 0};
	frame_push(p, FR_FILE, f, 0, f->toks.n, none);
}

void dir_open_main(Parse *p, const char *path)
{
	const TokFile *f = load(p, path, path);
	int e = errno;
	if (!f && e == ENOENT) {
		char alt[1100];
		snprintf(alt, sizeof alt, "%s.pov", path);
		f = load(p, alt, alt);
	}
	if (!f)
		diag_fatal("cannot open input file '%s': %s", path, file_error(e));
	SrcLoc none = {NULL, 0, 0};
	frame_push(p, FR_FILE, f, 0, f->toks.n, none);
}

/* ---- skipping ---- */

static bool opens_block(int kw)
{
	return kw == KW_IF || kw == KW_IFDEF || kw == KW_IFNDEF || kw == KW_WHILE ||
	       kw == KW_FOR || kw == KW_SWITCH || kw == KW_MACRO;
}

/* Skip raw tokens of the current source up to a directive that closes the
 * innermost open block or (when stop_at_else) one that starts another
 * branch of it. Returns that directive (consumed). The block being skipped
 * is not on the control stack. */
static Token skip_block(Parse *p, bool stop_at_else, bool stop_at_case, SrcLoc opened, const char *what)
{
	Frame *fr = top(p);
	int depth = 0;
	const Token *toks = fr->file->toks.tok;
	check_open(p, 1, opened);
	for (; fr->pos < fr->end && toks[fr->pos].kind != TK_EOF; fr->pos++) {
		const Token *t = &toks[fr->pos];
		if (t->kind != TK_DIRECTIVE)
			continue;
		if (opens_block(t->code)) {
			depth++;
			check_open(p, depth + 1, t->loc);
		} else if (t->code == KW_END) {
			if (depth == 0) {
				fr->pos++;
				return *t;
			}
			depth--;
		} else if (depth == 0 && stop_at_else && (t->code == KW_ELSE || t->code == KW_ELSEIF)) {
			fr->pos++;
			return *t;
		} else if (depth == 0 && stop_at_case &&
		           (t->code == KW_CASE || t->code == KW_RANGE || t->code == KW_ELSE)) {
			fr->pos++;
			return *t;
		}
	}
	diag_error(opened, "%s has no matching #end before the end of this %s", what,
	           fr->kind == FR_MACRO ? "macro" : "file");
}

/* Skip a balanced ( ... ) of raw tokens: the condition of a #case met while
 * falling through. */
static void skip_parens(Parse *p)
{
	Frame *fr = top(p);
	const Token *toks = fr->file->toks.tok;
	int depth = 0;
	for (; fr->pos < fr->end && toks[fr->pos].kind != TK_EOF; fr->pos++) {
		const Token *t = &toks[fr->pos];
		if (t->kind == TK_PUNCT && t->code == '(')
			depth++;
		else if (t->kind == TK_PUNCT && t->code == ')' && --depth <= 0) {
			fr->pos++;
			return;
		}
	}
}

void dir_count_iteration(Parse *p, SrcLoc at)
{
	if (++p->iterations > p->max_iterations)
		diag_error(at, "more than %ld loop iterations (raise the bound with --max-loop=N)",
		           p->max_iterations);
}

/* ---- the directives ---- */

static void expect_punct(Parse *p, int c, const char *ctx)
{
	PTok t = tok_next(p);
	if (t.t.kind != TK_PUNCT || t.t.code != c) {
		char what[64];
		snprintf(what, sizeof what, "'%c' %s", c, ctx);
		parse_expected(p, &t, what);
	}
}

static Token raw_ident(Parse *p, const char *ctx)
{
	Token t = tok_raw_next(p);
	if (t.kind == TK_KEYWORD)
		diag_error(t.loc, "`%.*s` is a reserved word and cannot be used as %s", t.len, t.text, ctx);
	if (t.kind != TK_IDENT) {
		char buf[96];
		diag_error(t.loc, "expected an identifier as %s, found %s", ctx, lex_describe(&t, buf, sizeof buf));
	}
	return t;
}

static bool truth(double v) { return fabs(v) > 1e-10; }

/* if = "#if" "(" expr ")" tokens { "#elseif" "(" expr ")" tokens } [ "#else" tokens ]
 *     "#end" ; */
static void do_if(Parse *p, const Token *d, bool cond)
{
	for (;;) {
		if (cond) {
			ctl_push(p, CTL_IF, d->loc);
			return;
		}
		Token t = skip_block(p, true, false, d->loc, "#if");
		if (t.code == KW_END)
			return;
		if (t.code == KW_ELSE) {
			ctl_push(p, CTL_IF, d->loc);
			return;
		}
		cond = truth(expr_paren_float(p));
	}
}

/* ifdef = ("#ifdef" | "#ifndef") "(" IDENT ")" tokens [ "#else" tokens ] "#end" ; */
static void do_ifdef(Parse *p, const Token *d, bool want)
{
	Token paren = tok_raw_next(p);
	if (paren.kind != TK_PUNCT || paren.code != '(')
		diag_error(paren.loc, "expected '(' after #%.*s", d->len, d->text);
	Token id = tok_raw_next(p);
	bool defined = false;
	if (id.kind == TK_IDENT) {
		Sym *s = sym_lookup(&p->syms, id.text, id.len);
		defined = s && s->val.kind != VAL_NONE;
		if (defined && s->val.kind == VAL_ARRAY && tok_raw_is(p, '['))
			defined = dir_array_element(p, s, &id)->kind != VAL_NONE;   /* #ifdef (A[1]) */
	} else if (id.kind != TK_KEYWORD) {
		char buf[96];
		diag_error(id.loc, "expected an identifier in #%.*s, found %s", d->len, d->text,
		           lex_describe(&id, buf, sizeof buf));
	}
	Token close = tok_raw_next(p);
	if (close.kind != TK_PUNCT || close.code != ')')
		diag_error(close.loc, "expected ')' to close #%.*s", d->len, d->text);
	do_if(p, d, defined == want);
}

/* while = "#while" "(" expr ")" tokens "#end" ; */
static void do_while(Parse *p, const Token *d)
{
	int cond_pos = top(p)->pos;
	if (truth(expr_paren_float(p))) {
		ctl_push(p, CTL_WHILE, d->loc);
		p->ctl[p->nctl - 1].loop_pos = cond_pos;
	} else {
		skip_block(p, false, false, d->loc, "#while");
	}
}

static bool for_continues(const Ctl *c)
{
	double v = c->var->val.v[0];
	return c->step > 0 ? v <= c->end + 1e-10 : v >= c->end - 1e-10;
}

/* for = "#for" "(" IDENT "," float "," float [ "," float ] ")" tokens "#end" ; */
static void do_for(Parse *p, const Token *d)
{
	expect_punct(p, '(', "after #for");
	Token id = raw_ident(p, "the #for loop variable");
	expect_punct(p, ',', "after the #for loop variable");
	double start = expr_float(p);
	expect_punct(p, ',', "after the #for start value");
	double end = expr_float(p);
	double step = 1;
	PTok t = tok_next(p);
	if (t.t.kind == TK_PUNCT && t.t.code == ',') {
		step = expr_float(p);
		t = tok_next(p);
	}
	if (t.t.kind != TK_PUNCT || t.t.code != ')')
		parse_expected(p, &t, "')' to close #for");
	if (fabs(step) < 1e-10)
		diag_error(d->loc, "#for step must not be zero");
	Sym *var = sym_define(&p->syms, p->syms.inner, id.text, id.len);
	memset(&var->val, 0, sizeof var->val);
	var->val.kind = VAL_FLOAT;
	var->val.n = 1;
	var->val.v[0] = start;
	ctl_push(p, CTL_FOR, d->loc);
	Ctl *c = &p->ctl[p->nctl - 1];
	c->var = var;
	c->end = end;
	c->step = step;
	c->loop_pos = top(p)->pos;
	if (!for_continues(c)) {
		p->nctl--;
		skip_block(p, false, false, d->loc, "#for");
	}
}

/* case = ( "#case" "(" expr ")" | "#range" "(" float "," float ")" ) tokens ; */
static bool case_matches(Parse *p, const Token *t, double v)
{
	if (t->code == KW_ELSE)
		return true;
	if (t->code == KW_CASE)
		return fabs(expr_paren_float(p) - v) < 1e-10;
	expect_punct(p, '(', "after #range");
	double lo = expr_float(p);
	expect_punct(p, ',', "between the #range limits");
	double hi = expr_float(p);
	expect_punct(p, ')', "to close #range");
	return lo <= v && v <= hi;
}

/* switch = "#switch" "(" expr ")" { case } [ "#else" tokens ] "#end" ; */
static void do_switch(Parse *p, const Token *d)
{
	double v = expr_paren_float(p);
	for (;;) {
		Token t = skip_block(p, false, true, d->loc, "#switch");
		if (t.code == KW_END)
			return;
		if (case_matches(p, &t, v)) {
			ctl_push(p, CTL_SWITCH, d->loc);
			p->ctl[p->nctl - 1].value = v;
			return;
		}
	}
}

static void do_end(Parse *p, const Token *d)
{
	Frame *fr = top(p);
	if (p->nctl <= fr->ctl_base)
		diag_error(d->loc, "#end without an open #if, #while, #for, #switch or #macro");
	Ctl *c = &p->ctl[p->nctl - 1];
	switch (c->kind) {
	case CTL_IF:
	case CTL_SWITCH:
		p->nctl--;
		return;
	case CTL_WHILE: {
		/* The condition may call macros, which can grow (move) the frame
		 * and control stacks: keep indices, not pointers, across it. */
		int fi = p->nframes - 1, ci = p->nctl - 1;
		dir_count_iteration(p, c->loc);
		want_memo(p, fr->file);
		int after = fr->pos;
		fr->pos = c->loop_pos;
		if (!truth(expr_paren_float(p))) {
			p->frames[fi].pos = after;
			p->nctl = ci;
		}
		return;
	}
	case CTL_FOR:
		dir_count_iteration(p, c->loc);
		want_memo(p, fr->file);
		c->var->val.v[0] += c->step;
		if (for_continues(c))
			fr->pos = c->loop_pos;
		else
			p->nctl--;
		return;
	}
}

/* #else/#elseif reached while running a branch: the rest of the #if is
 * skipped. In a #switch, #else (like #case) is simply fallen through. */
static void do_else(Parse *p, const Token *d)
{
	Frame *fr = top(p);
	if (p->nctl <= fr->ctl_base)
		diag_error(d->loc, "#%.*s without an open #if", d->len, d->text);
	Ctl *c = &p->ctl[p->nctl - 1];
	if (c->kind == CTL_SWITCH && d->code == KW_ELSE)
		return;
	if (c->kind != CTL_IF)
		diag_error(d->loc, "#%.*s inside %s (opened at %d:%d) without an #if", d->len, d->text,
		           ctl_name(c->kind), c->loc.line, c->loc.col);
	SrcLoc opened = c->loc;
	p->nctl--;
	skip_block(p, false, false, opened, "#if");
}

static void do_case(Parse *p, const Token *d)
{
	Frame *fr = top(p);
	if (p->nctl <= fr->ctl_base || p->ctl[p->nctl - 1].kind != CTL_SWITCH)
		diag_error(d->loc, "#%.*s outside a #switch", d->len, d->text);
	skip_parens(p);
}

static void do_break(Parse *p, const Token *d)
{
	Frame *fr = top(p);
	int levels = 0;
	while (p->nctl > fr->ctl_base) {
		Ctl *c = &p->ctl[p->nctl - 1];
		levels++;
		p->nctl--;
		if (c->kind != CTL_IF) {
			for (int i = 0; i < levels; i++)
				skip_block(p, false, false, c->loc, ctl_name(c->kind));
			return;
		}
	}
	if (fr->kind == FR_MACRO) {
		fr->pos = fr->end;
		return;
	}
	diag_error(d->loc, "#break outside #switch, #while, #for or a macro");
}

/* macro = "#macro" IDENT "(" [ IDENT { [","] IDENT } [","] ] ")" tokens "#end" ; */
static void do_macro(Parse *p, const Token *d)
{
	Token name = raw_ident(p, "a macro name");
	/* a macro may replace a macro, not another kind of value (POV-Ray:
	 * "Expected 'undeclared identifier', float identifier found instead") */
	const Sym *old = sym_lookup(&p->syms, name.text, name.len);
	if (old && old->val.kind != VAL_NONE && old->val.kind != VAL_MACRO)
		diag_error(name.loc, "`%.*s` is already %s %s: a #macro cannot take its name; #undef it first",
		           name.len, name.text, val_kind_article(old->val.kind), val_kind_name(old->val.kind));
	Token t = tok_raw_next(p);
	if (t.kind != TK_PUNCT || t.code != '(')
		diag_error(t.loc, "expected '(' after the macro name `%.*s`", name.len, name.text);
	Macro *m = arena_alloc(&p->arena, sizeof *m);
	m->name = arena_alloc(&p->arena, (size_t)name.len + 1);
	memcpy(m->name, name.text, (size_t)name.len);
	m->loc = d->loc;
	m->params = arena_alloc(&p->arena, MAX_MACRO_PARAMS * sizeof *m->params);
	t = tok_raw_next(p);
	if (!(t.kind == TK_PUNCT && t.code == ')')) {
		for (;;) {
			if (t.kind != TK_IDENT) {
				char buf[96];
				diag_error(t.loc, "expected a parameter name in macro `%s`, found %s", m->name,
				           lex_describe(&t, buf, sizeof buf));
			}
			if (m->nparams == MAX_MACRO_PARAMS)
				diag_error(t.loc, "a macro takes at most %d parameters", MAX_MACRO_PARAMS);
			m->params[m->nparams] = arena_alloc(&p->arena, (size_t)t.len + 1);
			memcpy(m->params[m->nparams++], t.text, (size_t)t.len);
			/* as POV-Ray, the comma after a parameter may be left out,
			 * and a last one may stand before the ')' */
			t = tok_raw_next(p);
			if (t.kind == TK_PUNCT && t.code == ',')
				t = tok_raw_next(p);
			if (t.kind == TK_PUNCT && t.code == ')')
				break;
		}
	}
	Frame *fr = top(p);
	m->file = fr->file;
	m->body = fr->pos;
	skip_block(p, false, false, d->loc, "#macro");
	m->end = fr->pos - 1;
	Sym *s = sym_define(&p->syms, p->syms.global, name.text, name.len);
	memset(&s->val, 0, sizeof s->val);
	s->val.kind = VAL_MACRO;
	s->val.ptr = m;
}

/* macro_call = IDENT "(" [ argument { [","] argument } ] ")" ;
 * argument = IDENT | rvalue ; */
static void call_macro(Parse *p, const Token *name, Macro *m)
{
	expect_punct(p, '(', "to start the arguments of a macro call");
	Sym *ref[MAX_MACRO_PARAMS];
	Value val[MAX_MACRO_PARAMS];
	int n = 0;
	if (tok_raw_is(p, ')')) {
		tok_next(p);
	} else {
		for (;;) {
			if (n == m->nparams)
				diag_error(name->loc, "too many arguments for macro `%s` (it takes %d)", m->name,
				           m->nparams);
			ref[n] = NULL;
			const Token *a = raw_peek(p);
			const Token *b = a + 1;
			if (!p->have_look && a->kind == TK_IDENT && b->kind == TK_PUNCT &&
			    (b->code == ',' || b->code == ')')) {
				Token id = tok_raw_next(p);
				Sym *s = sym_lookup(&p->syms, id.text, id.len);
				if (!s || s->val.kind == VAL_NONE)
					diag_error(id.loc, "cannot pass the uninitialised identifier `%.*s` as a macro parameter",
					           id.len, id.text);
				ref[n] = s;
			} else {
				bool saved = p->rvalue_in_args;
				p->rvalue_in_args = true;
				parse_rvalue(p, &val[n]);
				p->rvalue_in_args = saved;
			}
			n++;
			/* the ',' between arguments is optional, as in POV-Ray */
			const PTok *t = tok_peek(p);
			if (t->t.kind == TK_PUNCT && t->t.code == ')') {
				tok_next(p);
				break;
			}
			if (t->t.kind == TK_PUNCT && t->t.code == ',')
				tok_next(p);
			else if (t->t.kind == TK_PUNCT && t->t.code != '(' && t->t.code != '<' &&
			         t->t.code != '-' && t->t.code != '+' && t->t.code != '!')
				parse_expected(p, t, "',' or ')' in a macro call");
		}
	}
	if (n != m->nparams)
		diag_error(name->loc, "macro `%s` takes %d argument%s, %d given (defined at %s:%d)", m->name,
		           m->nparams, m->nparams == 1 ? "" : "s", n, m->loc.file, m->loc.line);
	want_memo(p, m->file);
	Frame *fr = frame_push(p, FR_MACRO, m->file, m->body, m->end, name->loc);
	fr->mac = m;
	sym_push(&p->syms);
	for (int i = 0; i < n; i++) {
		Sym *s = sym_define(&p->syms, p->syms.inner, m->params[i], (int)strlen(m->params[i]));
		if (ref[i])
			s->ref = ref[i];
		else
			s->val = val[i];
	}
	p->syms.gen++;                 /* (the references set after their definitions) */
}

/* include = "#include" string_expr ; */
static void do_include(Parse *p, const Token *d)
{
	char *name;
	const Token *t = raw_peek(p);
	SrcLoc at = t->loc;
	if (!p->have_look && t->kind == TK_STRING) {
		Token s = tok_raw_next(p);
		name = arena_alloc(&p->arena, (size_t)s.len + 1);
		memcpy(name, s.text, (size_t)s.len);   /* file names are not escape-decoded */
	} else {
		name = expr_string(p);
	}
	char *path = find_include(p, name);
	if (!path)
		diag_error(at, "cannot find include file '%s' (searched the working directory, the library "
		           "paths and %s)", name, dir_pov_include_dir());
	int files = 0;
	bool again = false;
	for (int i = 0; i < p->nframes; i++) {
		files += p->frames[i].kind == FR_FILE;
		again = again || (p->frames[i].kind == FR_FILE && strcmp(p->frames[i].file->path, path) == 0);
	}
	if (files >= MAX_FILES)
		diag_error(d->loc, "includes nested more than %d deep (at most %d files open at once)%s%s%s",
		           MAX_FILES - 1, MAX_FILES, again ? "; '" : "", again ? path : "",
		           again ? "' is already open: does it include itself?" : "");
	const TokFile *f = load(p, path, path);
	int e = errno;
	if (!f)
		diag_error(at, "cannot read include file '%s': %s", name, file_error(e));
	frame_push(p, FR_FILE, f, 0, f->toks.n, d->loc);
	sym_push(&p->syms);
}

/* An lvalue: an identifier, or an element of an existing array. */
static Value *declare_target(Parse *p, bool local, Token *name)
{
	const Token *dep = raw_peek(p);
	if (dep->kind == TK_KEYWORD && dep->code == KW_DEPRECATED) {
		/* `#declare deprecated [once] "message" Name = ...`: snell does not
		 * track uses of deprecated names; the words are read and dropped. */
		tok_raw_next(p);
		if (raw_peek(p)->kind == TK_KEYWORD && raw_peek(p)->code == KW_ONCE)
			tok_raw_next(p);
		if (raw_peek(p)->kind == TK_STRING)
			tok_raw_next(p);
	}
	*name = raw_ident(p, "the name in a #declare");
	Sym *s = NULL;
	/* As POV-Ray: a macro's name is no variable ("Expected 'undeclared
	 * identifier', macro identifier found instead") */
	Sym *vis = lookup_at(p, top(p)->file, top(p)->pos - 1);
	if (vis && vis->val.kind == VAL_MACRO) {
		const Macro *m = vis->val.ptr;
		diag_error(name->loc, "`%.*s` is a macro (defined at %s:%d): #declare and #local cannot "
		           "set it; #undef it first", name->len, name->text, m->loc.file, m->loc.line);
	}
	/* An element of an existing array is set where the array is, a local
	 * one too (`#local A = array[4]` ... `#declare A[i] = ...` in a macro,
	 * as shapes.inc does) */
	if (tok_raw_is(p, '[')) {
		Sym *a = sym_lookup(&p->syms, name->text, name->len);
		if (a && a->val.kind == VAL_ARRAY)
			return dir_array_element(p, a, name);
	}
	if (local) {
		s = sym_define(&p->syms, p->syms.inner, name->text, name->len);
	} else if (p->syms.inner == p->syms.global) {
		/* (the loop below, with one scope) */
		s = vis ? vis : sym_define(&p->syms, p->syms.global, name->text, name->len);
	} else {
		/* As POV-Ray: #declare of a name that exists sets it where it is,
		 * the innermost (a macro's #local too); a new name is global. */
		for (Scope *sc = p->syms.inner; sc && !s; sc = sc->outer) {
			Sym *in = sym_find_in(sc, name->text, name->len);
			if (in && in->ref)
				s = sym_lookup(&p->syms, name->text, name->len);
			else if (in && in->val.kind != VAL_NONE)
				s = in;
		}
		if (!s)
			s = sym_define(&p->syms, p->syms.global, name->text, name->len);
	}
	if (!tok_raw_is(p, '['))
		return &s->val;
	return dir_array_element(p, s, name);
}

Value *dir_array_element(Parse *p, Sym *s, const Token *name)
{
	if (s->val.kind != VAL_ARRAY)
		diag_error(name->loc, "`%.*s` is not an array", name->len, name->text);
	Array *a = s->val.ptr;
	int idx = 0;
	for (int d = 0; d < a->ndim; d++) {
		tok_raw_next(p);
		double v = expr_float(p);
		expect_punct(p, ']', "to close an array index");
		int i = expr_to_int(v);
		if (v != v || i < 0 || i >= a->dims[d])
			diag_error(p->prev->loc, "array index %.15g out of range 0..%d for `%.*s`", v, a->dims[d] - 1,
			           name->len, name->text);
		idx = idx * a->dims[d] + i;
		if (d + 1 < a->ndim && !tok_raw_is(p, '['))
			diag_error(p->prev->loc, "array `%.*s` needs %d indices", name->len, name->text, a->ndim);
	}
	return &a->elem[idx];
}

/* declare = "#declare" declare_body ;
 * declare_body = [ "deprecated" [ "once" ] STRING ] IDENT { "[" float "]" } "=" rvalue [
 *     ";" ] ; */
static void do_declare(Parse *p, const Token *d, bool local)
{
	Token name;
	Value *dst = declare_target(p, local, &name);
	PTok eq = tok_next(p);
	if (eq.t.kind != TK_PUNCT || eq.t.code != '=')
		parse_expected(p, &eq, "'=' after the name in #declare");
	Value v;
	int saved_frame = p->declare_frame;
	Token saved_name = p->declare_name;
	int saved_braces = p->declare_braces;
	p->declare_frame = p->nframes;
	p->declare_name = name;
	p->declare_braces = p->braces;
	bool saved_args = p->rvalue_in_args;
	p->rvalue_in_args = false;
	parse_rvalue(p, &v);
	p->rvalue_in_args = saved_args;
	p->declare_frame = saved_frame;
	p->declare_name = saved_name;
	p->declare_braces = saved_braces;
	bool numeric = v.kind == VAL_FLOAT || v.kind == VAL_VECTOR || v.kind == VAL_COLOUR;
	if (p->have_look) {
		if (p->look.t.kind == TK_PUNCT && p->look.t.code == ';') {
			p->have_look = false;
		} else if (numeric && p->lang_version >= 3.5) {
			diag_error(p->look.t.loc, "expected ';' after the %s #declare of `%.*s` (required since "
			           "#version 3.5)", val_kind_name(v.kind), name.len, name.text);
		}
	} else if (tok_raw_is(p, ';')) {
		tok_raw_next(p);
	} else if (numeric && p->lang_version >= 3.5) {
		const Token *t = raw_peek(p);
		diag_error(t->loc, "expected ';' after the %s #declare of `%.*s` (required since #version 3.5)",
		           val_kind_name(v.kind), name.len, name.text);
	}
	(void)d;
	if (v.kind == VAL_COLOUR) {
		/* POV-Ray keeps declared colours in single precision; so do we, so
		 * that str() of a component prints what povray prints. */
		for (int i = 0; i < 5; i++)
			v.v[i] = (float)v.v[i];
	}
	*dst = v;
}

/* undef = "#undef" IDENT { "[" float "]" } ; (an element: it is unset) */
static void do_undef(Parse *p)
{
	Token id = raw_ident(p, "the name in #undef");
	if (tok_raw_is(p, '[')) {
		Sym *s = sym_lookup(&p->syms, id.text, id.len);
		if (!s)
			diag_error(id.loc, "undeclared identifier `%.*s`", id.len, id.text);
		memset(dir_array_element(p, s, &id), 0, sizeof(Value));
		return;
	}
	if (!sym_undef(&p->syms, id.text, id.len))
		diag_warning(id.loc, "#undef of `%.*s`, which is not declared", id.len, id.text);
}

/* version = "#version" [ "unofficial" ] float [ ";" ] ;
 * As in POV-Ray, a #version holds until the next one, whichever file it is
 * in: an include is not given back its includer's version at its end. The
 * first #version anywhere, an include's too, makes the version "seen" for
 * gamma (§6.1 of the notes): a scene with none of its own that includes
 * colors.inc, which sets 3.5 and then restores `version`, is a 3.7 scene. */
static void do_version(Parse *p, const Token *d)
{
	const Token *t = raw_peek(p);
	if (!p->have_look && t->kind == TK_IDENT && t->len == 10 && memcmp(t->text, "unofficial", 10) == 0) {
		tok_raw_next(p);
		tok_raw_next(p);
	}
	double v = expr_float(p);
	p->version_semicolon = true;
	if (p->have_look && p->look.t.kind == TK_PUNCT && p->look.t.code == ';')
		p->have_look = false;
	else if (tok_raw_is(p, ';'))
		tok_raw_next(p);
	else
		p->version_semicolon = false;
	if (v > 3.7 + 1e-9)
		diag_error(d->loc, "this scene requires POV-Ray version %g or later", v);
	if (!p->version_seen) {
		/* the include case is told at the end, when the version that
		 * decides gamma is known (parser.c, finish_settings) */
		p->version_from_include = d->loc.file != p->frames[0].file->name;
		if (!p->version_from_include && p->statement_seen)
			diag_warning(d->loc, "this scene had other declarations before the first #version "
			             "directive; those are read as #version 3.7");
		p->first_version = d->loc;
	}
	p->lang_version = floor(v * 100 + 0.5) / 100;
	p->version_seen = true;
	/* (POV-Ray switches the noise generator with the version; the one in
	 * force at the end of the parse is the render's, parser.c) */
	dir_version_noise(p);
}

static void do_message(Parse *p, const Token *d)
{
	if (d->code == KW_RENDER || d->code == KW_STATISTICS)
		diag_warning(d->loc, "#render and #statistics streams are no longer available "
		             "(as in POV-Ray 3.7); the text goes to the #debug stream");
	char *s = expr_string(p);
	if (d->code == KW_DEBUG || d->code == KW_RENDER || d->code == KW_STATISTICS) {
		fputs(s, stderr);
	} else if (d->code == KW_WARNING) {
		diag_warning(d->loc, "%s", s);
	} else {
		diag_error(d->loc, "parse halted by #error directive: %s", s);
	}
}

static void run_directive(Parse *p, const Token *d);

bool dir_is_directive_word(int code)
{
	switch (code) {
	case KW_DECLARE: case KW_LOCAL: case KW_UNDEF: case KW_IF: case KW_IFDEF: case KW_IFNDEF:
	case KW_ELSE: case KW_ELSEIF: case KW_END: case KW_WHILE: case KW_FOR: case KW_SWITCH:
	case KW_CASE: case KW_RANGE: case KW_BREAK: case KW_MACRO: case KW_INCLUDE: case KW_VERSION:
	case KW_DEBUG: case KW_WARNING: case KW_ERROR: case KW_DEFAULT: case KW_FOPEN: case KW_FCLOSE:
	case KW_READ: case KW_WRITE: case KW_RENDER: case KW_STATISTICS:
		return true;
	}
	return false;
}

void dir_run(Parse *p, const Token *d)
{
	run_directive(p, d);
}

/* directive = declare | "#local" declare_body | "#undef" IDENT | if | ifdef | while |
 *     for | switch | "#break" | macro | include | "#default" default | version |
 *     ("#debug" | "#warning" | "#error" | "#render" | "#statistics") string_expr | fopen | fclose | read |
 *     write ; */
static void run_directive(Parse *p, const Token *d)
{
	if (d->code != KW_VERSION && d->code != KW_DEBUG && d->code != KW_RENDER && d->code != KW_STATISTICS)
		p->statement_seen = true;
	switch (d->code) {
	case KW_DECLARE: do_declare(p, d, false); return;
	case KW_LOCAL: do_declare(p, d, true); return;
	case KW_UNDEF: do_undef(p); return;
	case KW_IF: do_if(p, d, truth(expr_paren_float(p))); return;
	case KW_IFDEF: do_ifdef(p, d, true); return;
	case KW_IFNDEF: do_ifdef(p, d, false); return;
	case KW_ELSE:
	case KW_ELSEIF: do_else(p, d); return;
	case KW_END: do_end(p, d); return;
	case KW_WHILE: do_while(p, d); return;
	case KW_FOR: do_for(p, d); return;
	case KW_SWITCH: do_switch(p, d); return;
	case KW_CASE:
	case KW_RANGE: do_case(p, d); return;
	case KW_BREAK: do_break(p, d); return;
	case KW_MACRO: do_macro(p, d); return;
	case KW_INCLUDE: do_include(p, d); return;
	case KW_VERSION: do_version(p, d); return;
	case KW_DEBUG:
	case KW_WARNING:
	case KW_ERROR:
	case KW_RENDER:
	case KW_STATISTICS: do_message(p, d); return;
	case KW_DEFAULT: parse_default(p); return;
	case KW_FOPEN: fileio_fopen(p, d); return;
	case KW_FCLOSE: fileio_fclose(p, d); return;
	case KW_READ: fileio_read(p, d); return;
	case KW_WRITE: fileio_write(p, d); return;
	}
	if (d->code >= 0)
		parse_unsupported(p, d);
	diag_error(d->loc, "unknown directive `#%.*s`", d->len, d->text);
}

/* Fill the one-token lookahead: run directives, expand macros. The
 * common token (a word, number, string or punctuation in the middle of
 * its source) takes dir_fill's short path; directives, macro calls, the
 * end of a source and `declare` without its '#' take fill_slow's loop,
 * which handles any token. */
static void fill_slow(Parse *p)
{
	while (!p->have_look) {
		const Token *rt = raw_peek(p);
		Token t = *rt;
		bool changed = false;
		if (t.kind != TK_EOF)
			top(p)->pos++;
		/* `# sphere`, `#Macro()`: the '#' is dropped; before a word that
		 * is neither a keyword nor declared it is most likely a misspelt
		 * directive, which run_directive reports */
		if (t.kind == TK_DIRECTIVE && !dir_is_directive_word(t.code) &&
		    (t.code >= 0 || sym_lookup(&p->syms, t.text, t.len))) {
			t.kind = t.code >= 0 ? TK_KEYWORD : TK_IDENT;
			changed = true;
		}
		if (t.kind == TK_DIRECTIVE) {
			/* A #declare meeting the next #declare of the same source before
			 * its value ended: the ';' is missing. Saying so here points at
			 * the right place instead of wherever the value would end. A
			 * directive inside the value's own braces (`union { #declare
			 * ...`) is part of it, and is fine. */
			if ((t.code == KW_DECLARE || t.code == KW_LOCAL) && p->declare_frame == p->nframes &&
			    p->braces == p->declare_braces && p->lang_version >= 3.5)
				diag_error(t.loc, "expected ';' to end the #declare of `%.*s` (line %d) before this "
				           "directive", p->declare_name.len, p->declare_name.text, p->declare_name.loc.line);
			diag_stack_check(t.loc);
			run_directive(p, &t);
			continue;
		}
		Sym *s = NULL;
		if (t.kind == TK_IDENT) {
			s = sym_lookup(&p->syms, t.text, t.len);
			if (s && s->val.kind == VAL_MACRO) {
				diag_stack_check(t.loc);
				call_macro(p, &t, s->val.ptr);
				continue;
			}
			if (s && s->val.kind == VAL_NONE)
				s = NULL;
		}
		if (t.kind == TK_KEYWORD && t.code == KW_DECLARE) {
			diag_warning(t.loc, "should have '#' before 'declare'");
			run_directive(p, &t);
			continue;
		}
		if (t.kind == TK_PUNCT && (t.code == '{' || t.code == '}'))
			p->braces += t.code == '{' ? 1 : -1;
		p->look.t = t;
		p->look.sym = s;
		p->have_look = true;
		p->look_src = rt;
		if (changed) {
			/* the token consumed before this one may be the other slot */
			p->nconv ^= 1;
			p->conv[p->nconv] = t;
			p->look_src = &p->conv[p->nconv];
		}
	}
}

/* The lookahead is token t of frame fr, meaning s (a name declared but
 * without a value yet means nothing). */
static inline __attribute__((always_inline)) void take_look(Parse *p, Frame *fr, const Token *t, Sym *s)
{
	if (s && s->val.kind == VAL_NONE)
		s = NULL;
	fr->pos++;
	p->look.t = *t;
	p->look.sym = s;
	p->have_look = true;
	p->look_src = t;
}

/* dir_fill's identifier whose lookup is not remembered: look it up (and
 * remember it if its file keeps a memo), then fill as dir_fill does. Out
 * of line, so that dir_fill calls nothing but in tail position and needs
 * no registers saved. */
__attribute__((noinline)) static void fill_ident(Parse *p)
{
	Frame *fr = top(p);
	const Token *t = &fr->file->toks.tok[fr->pos];
	Sym *s = lookup_at(p, fr->file, fr->pos);
	if (s && s->val.kind == VAL_MACRO) {
		fill_slow(p);
		return;
	}
	take_look(p, fr, t, s);
}

void dir_fill(Parse *p)
{
	Frame *fr = &p->frames[p->nframes - 1];
	if (fr->pos >= fr->end) {
		fill_slow(p);
		return;
	}
	const Token *t = &fr->file->toks.tok[fr->pos];
	Sym *s = NULL;
	switch (t->kind) {
	case TK_NUMBER:
	case TK_STRING:
		break;
	case TK_PUNCT:
		if (t->code == '{')
			p->braces++;
		else if (t->code == '}')
			p->braces--;
		break;
	case TK_KEYWORD:
		if (t->code == KW_DECLARE) {
			fill_slow(p);
			return;
		}
		break;
	case TK_IDENT: {
		const SymMemo *m = fr->file->memo ? &fr->file->memo[fr->pos] : NULL;
		if (!m || m->gen != p->syms.gen) {
			fill_ident(p);
			return;
		}
		s = m->sym;
		if (s && s->val.kind == VAL_MACRO) {
			fill_slow(p);
			return;
		}
		break;
	}
	default:                       /* a directive, the end of the file */
		fill_slow(p);
		return;
	}
	take_look(p, fr, t, s);
}

TokMark dir_mark(Parse *p)
{
	TokMark m = {p->nframes, top(p)->pos, p->nctl, p->syms.depth, top(p)->file, p->lang_version, p->braces};
	return m;
}

bool dir_rewind(Parse *p, TokMark m)
{
	if (p->nframes < m.nframes)
		return false;
	while (p->nframes > m.nframes) {
		sym_pop(&p->syms);
		p->nframes--;
	}
	if (top(p)->file != m.file)
		return false;
	while (p->syms.depth > m.scope_depth)
		sym_pop(&p->syms);
	top(p)->pos = m.pos;
	p->nctl = m.nctl;
	p->lang_version = m.version;
	p->braces = m.braces;
	p->have_look = false;
	return true;
}

static bool skip_one_value(Frame *fr, bool in_args);

void dir_skip_value(Parse *p, bool in_args)
{
	Frame *fr = top(p);
	const Token *toks = fr->file->toks.tok;
	int first = fr->pos;
	if (!skip_one_value(fr, in_args))
		return;
	/* layered textures: `texture {...} texture {...}` is one value */
	while (toks[first].kind == TK_KEYWORD && toks[first].code == KW_TEXTURE &&
	       fr->pos + 1 < fr->end && toks[fr->pos].kind == TK_KEYWORD && toks[fr->pos].code == KW_TEXTURE &&
	       toks[fr->pos + 1].kind == TK_PUNCT && toks[fr->pos + 1].code == '{')
		skip_one_value(fr, in_args);
}

/* One raw value: a block `word {...}` (true) or tokens up to a ';', a
 * directive, a closer that does not belong to the value, or (a macro's
 * argument) a ',' at nesting level 0 (false). */
static bool skip_one_value(Frame *fr, bool in_args)
{
	const Token *toks = fr->file->toks.tok;
	int depth = 0;
	if (fr->pos + 1 < fr->end && toks[fr->pos + 1].kind == TK_PUNCT && toks[fr->pos + 1].code == '{')
		fr->pos++;
	/* A macro call `M(...)` is a whole value unless an operator goes on
	 * with it (`#declare P = M(...)` then `object {...}` must not swallow
	 * the object; in arguments, where commas are optional, a '-' or '+'
	 * may begin the next one). */
	bool call = toks[fr->pos].kind == TK_IDENT && fr->pos + 1 < fr->end &&
	            toks[fr->pos + 1].kind == TK_PUNCT && toks[fr->pos + 1].code == '(';
	for (; fr->pos < fr->end && toks[fr->pos].kind != TK_EOF; fr->pos++) {
		const Token *t = &toks[fr->pos];
		if (t->kind == TK_PUNCT && (t->code == '{' || t->code == '(' || t->code == '[')) {
			depth++;
		} else if (t->kind == TK_PUNCT && (t->code == '}' || t->code == ')' || t->code == ']')) {
			if (depth == 0)
				return false;        /* `M(F(x))`: the ')' of the call */
			if (--depth == 0 && t->code == '}') {
				fr->pos++;
				return true;
			}
			const Token *n = t + 1;
			bool goes_on = n->kind == TK_PUNCT && (n->code == '*' || n->code == '/' || n->code == '.' ||
			               (!in_args && (n->code == '+' || n->code == '-')));
			if (depth == 0 && call && t->code == ')' && fr->pos + 1 < fr->end && !goes_on) {
				fr->pos++;
				return false;
			}
		} else if (depth == 0 && t->kind == TK_PUNCT && (t->code == ';' || (in_args && t->code == ','))) {
			return false;
		} else if (depth == 0 && t->kind == TK_DIRECTIVE) {
			return false;
		}
	}
	return false;
}
