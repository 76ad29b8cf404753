/* parse_spline.c: `spline { }` declarations and their calls S(t).
 *
 * A spline is read whole into the scene arena, sorted as its entries come
 * (a t given twice keeps the later vector), with the natural spline's
 * coefficients solved once; a declared spline named first is copied and
 * extended. S(t) and S(t, kind) are evaluated while parsing; a spline
 * function (func_compile.c) evaluates the same structure per point.
 */
#include "lang/parse_spline.h"
#include "lang/parse_api.h"

#include <stdlib.h>
#include <string.h>

static int kind_of(const PTok *t)
{
	if (t->t.kind != TK_KEYWORD)
		return 0;
	switch (t->t.code) {
	case KW_LINEAR_SPLINE: return SPL_LINEAR;
	case KW_QUADRATIC_SPLINE: return SPL_QUADRATIC;
	case KW_CUBIC_SPLINE: return SPL_CUBIC;
	case KW_NATURAL_SPLINE: return SPL_NATURAL;
	}
	return 0;
}

static bool at_spline_ident(Parse *p)
{
	const PTok *t = tok_peek(p);
	return t->t.kind == TK_IDENT && expr_ident_kind(p) == VAL_SPLINE;
}

static SplineEntry *grow(Parse *p, Spline *s, int *cap)
{
	if (s->n + 1 < *cap)
		return s->e;
	int nc = *cap ? *cap * 2 : 16;
	SplineEntry *ne = arena_alloc(&p->scene->arena, (size_t)nc * sizeof *ne);
	if (s->n)
		memcpy(ne, s->e, (size_t)s->n * sizeof *ne);
	*cap = nc;
	return ne;
}

/* spline = "spline" "{" [ IDENT ] { spline_type } { float [","] full [","] } "}" ;
 * spline_type = "linear_spline" | "quadratic_spline" | "cubic_spline" | "natural_spline" ;
 * After the keyword. A float entry is promoted to two components, as in
 * POV-Ray; the spline has as many components as its longest entry. */
const Spline *parse_spline(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	Spline *s = arena_alloc(&p->scene->arena, sizeof *s);
	s->kind = SPL_LINEAR;
	s->terms = 2;
	int cap = 0;
	if (at_spline_ident(p)) {
		PTok id = tok_next(p);
		const Spline *base = parse_ident_value(p, &id, VAL_SPLINE)->ptr;
		*s = *base;
		cap = 0;
		s->e = NULL;
		int n = base->n;
		s->n = 0;
		while (cap <= n)
			cap = cap ? cap * 2 : 16;
		s->e = arena_alloc(&p->scene->arena, (size_t)cap * sizeof *s->e);
		memcpy(s->e, base->e, (size_t)n * sizeof *s->e);
		s->n = n;
	}
	for (int k; (k = kind_of(tok_peek(p))) != 0;) {
		tok_next(p);
		s->kind = (SplineKind)k;
	}
	while (parse_at_float(p)) {
		double t = expr_float(p);
		parse_optional_comma(p);
		SrcLoc at = tok_peek(p)->t.loc;
		Value v;
		expr_full(p, &v);
		if (v.kind != VAL_FLOAT && v.kind != VAL_VECTOR && v.kind != VAL_COLOUR)
			diag_error(at, "a spline entry needs a float or a vector, found %s %s", val_kind_article(v.kind),
			           val_kind_name(v.kind));
		double e[5] = {0, 0, 0, 0, 0};
		int terms = v.n;
		if (v.kind == VAL_FLOAT) {
			e[0] = e[1] = v.v[0];
			terms = 2;
		} else {
			for (int i = 0; i < v.n && i < 5; i++)
				e[i] = v.v[i];
		}
		if (terms > s->terms)
			s->terms = terms;
		parse_optional_comma(p);
		s->e = grow(p, s, &cap);
		spline_insert(s, t, e);
	}
	if (s->n < 1)
		diag_error(kw->t.loc, "a spline must have at least one entry");
	parse_close_block(p, kw);
	double *work = arena_alloc(&p->scene->arena, (size_t)s->n * 4 * sizeof *work);
	spline_finish(s, work);
	return s;
}

/* spline_call = IDENT "(" full [ "," spline_type ] ")" ;
 * With a kind, a copy of the spline of that kind is evaluated. */
void parse_spline_call(Parse *p, const PTok *id, const Spline *s, Value *out)
{
	parse_expect_punct(p, '(', "to call the spline");
	double t = expr_float(p);
	Spline tmp;
	const Spline *use = s;
	if (parse_take_punct(p, ',')) {
		PTok k = tok_next(p);
		int kind = kind_of(&k);
		if (!kind)
			parse_expected(p, &k, "linear_spline, quadratic_spline, natural_spline or cubic_spline");
		if (kind != (int)s->kind) {
			/* a copy of another kind: the natural one needs its coefficients */
			tmp = *s;
			tmp.kind = (SplineKind)kind;
			tmp.e = malloc((size_t)s->n * sizeof *tmp.e);
			double *work = malloc((size_t)s->n * 4 * sizeof *work);
			if (!tmp.e || !work) {
				free(tmp.e);
				free(work);
				diag_error(id->t.loc, "out of memory evaluating the spline");
			}
			memcpy(tmp.e, s->e, (size_t)s->n * sizeof *tmp.e);
			spline_finish(&tmp, work);
			free(work);
			use = &tmp;
		}
	}
	double v[5];
	spline_eval(use, t, v);
	if (use == &tmp)
		free(tmp.e);
	parse_expect_punct(p, ')', "to close the spline call");
	memset(out, 0, sizeof *out);
	out->kind = VAL_VECTOR;
	out->n = s->terms;
	memcpy(out->v, v, (size_t)s->terms * sizeof *v);
}
