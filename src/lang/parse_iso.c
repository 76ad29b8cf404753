/* parse_iso.c: shapes made of user functions (isosurface), whose bodies
 * func_compile.c compiles; the shapes themselves are geometry's. */
#include "lang/parse_api.h"
#include "lang/func_compile.h"
#include "geometry/shapes.h"

#include <math.h>

enum { ISO_MAX_TRACE = 10 };

/* iso_container = "contained_by" "{" ( "box" "{" vector [","] vector "}"
 *     | "sphere" "{" vector [","] float "}" ) "}" ; */
static void iso_container(Parse *p, const PTok *kw, IsoParams *q)
{
	parse_open_block(p, kw);
	PTok k = tok_next(p);
	if (k.t.kind == TK_KEYWORD && k.t.code == KW_BOX) {
		parse_open_block(p, &k);
		Vec3 a = expr_vector(p), b = parse_comma_vector(p);
		parse_close_block(p, &k);
		q->sphere = false;
		q->lo = v3(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z));
		q->hi = v3(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z));
	} else if (k.t.kind == TK_KEYWORD && k.t.code == KW_SPHERE) {
		parse_open_block(p, &k);
		q->centre = expr_vector(p);
		q->radius = parse_comma_float(p);
		parse_close_block(p, &k);
		q->sphere = true;
	} else {
		parse_expected(p, &k, "`box` or `sphere` in contained_by");
	}
	parse_close_block(p, kw);
}

/* isosurface = "isosurface" "{" "function" "{" fn_or "}" { iso_item } object_modifiers "}" ;
 * iso_item = iso_container | "threshold" float | "accuracy" float | "max_gradient" float
 *     | "evaluate" float [","] float [","] float | "open" | "max_trace" float
 *     | "all_intersections" ; */
Object *parse_isosurface(Parse *p, const PTok *kw)
{
	(void)kw;
	PTok fk = tok_next(p);
	if (fk.t.kind != TK_KEYWORD || fk.t.code != KW_FUNCTION)
		parse_expected(p, &fk, "`function` (an isosurface starts with its function)");
	const FnProg *fn = fnc_parse_xyz(p, &fk);
	IsoParams q = {.lo = {-1, -1, -1}, .hi = {1, 1, 1}, .accuracy = 0.001, .max_gradient = 1.1,
	               .closed = true, .max_trace = 1, .loc = fk.t.loc};
	SrcLoc acc_at = fk.t.loc, mg_at = fk.t.loc, mt_at = fk.t.loc;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD)
			break;
		int code = t->t.code;
		if (code == KW_CONTAINED_BY) {
			PTok ck = tok_next(p);
			iso_container(p, &ck, &q);
		} else if (code == KW_THRESHOLD) {
			tok_next(p);
			q.threshold = expr_float(p);
		} else if (code == KW_ACCURACY) {
			acc_at = tok_next(p).t.loc;
			q.accuracy = expr_float(p);
		} else if (code == KW_MAX_GRADIENT) {
			mg_at = tok_next(p).t.loc;
			q.max_gradient = expr_float(p);
		} else if (code == KW_MAX_TRACE) {
			mt_at = tok_next(p).t.loc;
			q.max_trace = expr_to_int(expr_float(p));
		} else if (code == KW_EVALUATE) {
			tok_next(p);
			q.eval = true;
			q.eval_param[0] = expr_float(p);
			q.eval_param[1] = parse_comma_float(p);
			q.eval_param[2] = parse_comma_float(p);
		} else if (code == KW_OPEN) {
			tok_next(p);
			q.closed = false;
		} else if (code == KW_ALL_INTERSECTIONS) {
			tok_next(p);
			q.max_trace = ISO_MAX_TRACE;
		} else {
			break;
		}
	}
	if (!(q.accuracy > 0)) {
		diag_warning(acc_at, "isosurface 'accuracy' is not positive; using 0.001 (the default)");
		q.accuracy = 0.001;
	}
	if (!(q.max_gradient > 0)) {
		diag_warning(mg_at, "isosurface 'max_gradient' is not positive; using 1.1 (the default)");
		q.max_gradient = 1.1;
	}
	if (q.max_trace > ISO_MAX_TRACE) {
		diag_warning(mt_at, "isosurface 'max_trace' exceeds the maximum of %d; using %d", ISO_MAX_TRACE,
		             ISO_MAX_TRACE);
		q.max_trace = ISO_MAX_TRACE;
	}
	if (q.max_trace < 1) {
		diag_warning(mt_at, "isosurface 'max_trace' is not positive; using 1 (the default)");
		q.max_trace = 1;
	}
	return isosurface_new(p->scene, fn, &q);
}
