/* parse_shapes.c: objects -> the Scene graph: the shapes, CSG, `object { }`
 * and the modifiers every object takes.
 *
 * Shapes are found through one table (parse_find_shape) so that a new shape
 * is one row and one small parse function; the statements around them
 * (camera, lights, settings, declarations) are parser.c's.
 */
#include "lang/parse_api.h"
#include "geometry/shapes.h"
#include "base/stats.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_CSG_DEPTH = 1000 };
/* ---- objects ---- */

static Texture *own_top_texture(Parse *p, Object *o)
{
	Scene *s = p->scene;
	if (o->tex.nlayers == 0) {
		o->tex.layers = arena_alloc(&s->arena, sizeof *o->tex.layers);
		o->tex.layers[0] = parse_texture_copy(p, s->default_texture);
		o->tex.nlayers = 1;
		return o->tex.layers[0];
	}
	if (o->tex.layers[0]->pattern)
		diag_error(p->prev->loc, "cannot layer over a patterned texture");
	Texture **layers = arena_dup(&s->arena, o->tex.layers, (size_t)o->tex.nlayers * sizeof *layers);
	layers[0] = parse_texture_copy(p, layers[0]);
	o->tex.layers = layers;
	return layers[0];
}

static void push_layers(Parse *p, TextureStack *dst, const TextureStack *add)
{
	Scene *s = p->scene;
	int n = dst->nlayers + add->nlayers;
	Texture **layers = arena_alloc(&s->arena, (size_t)n * sizeof *layers);
	for (int i = 0; i < add->nlayers; i++)
		layers[i] = add->layers[i];
	for (int i = 0; i < dst->nlayers; i++)
		layers[add->nlayers + i] = dst->layers[i];
	dst->layers = layers;
	dst->nlayers = n;
}

static bool starts_object(const PTok *t)
{
	if (t->t.kind != TK_KEYWORD)
		return false;
	int c = t->t.code;
	return parse_find_shape(c) || c == KW_OBJECT || c == KW_UNION || c == KW_MERGE ||
	       c == KW_INTERSECTION || c == KW_DIFFERENCE;
}

static ValKind declared_kind(const PTok *id);

/* bound_clip = object_item { object_item } { transform_item } ;
 * The objects of a clipped_by or bounded_by block, then transforms that
 * apply to all of them. They may carry no texture (POV-Ray's rule), those
 * of an object pattern may. */
int parse_bound_clip(Parse *p, Object ***out, bool notexture)
{
	Object **l = NULL;
	int n = 0, cap = 0;
	/* a declared object alone counts (POV-Ray's Parse_Object takes it) */
	while (starts_object(tok_peek(p)) ||
	       (tok_peek(p)->t.kind == TK_IDENT && parse_starts_object(tok_peek(p)) &&
	        declared_kind(tok_peek(p)) != VAL_LIGHT)) {
		PTok ok = tok_next(p);
		Object *c = parse_object_item(p, &ok);
		if (!c)
			continue;
		if (notexture && c->tex.nlayers)
			diag_error(ok.t.loc, "a clipped_by or bounded_by object may not have a texture");
		if (n == cap) {
			cap = cap ? 2 * cap : 4;
			Object **nl = arena_alloc(&p->scene->arena, (size_t)cap * sizeof *nl);
			for (int i = 0; i < n; i++)
				nl[i] = l[i];
			l = nl;
		}
		l[n++] = c;
	}
	Transform t;
	while (parse_transform_item(p, &t))
		for (int i = 0; i < n; i++)
			object_transform(p->scene, l[i], &t);
	if (!n)
		parse_expected(p, tok_peek(p), "an object");
	*out = l;
	return n;
}

static void append_list(Parse *p, Object ***dst, int *nd, Object **add, int na)
{
	Object **l = arena_alloc(&p->scene->arena, (size_t)(*nd + na) * sizeof *l);
	for (int i = 0; i < *nd; i++)
		l[i] = (*dst)[i];
	for (int i = 0; i < na; i++)
		l[*nd + i] = add[i];
	*dst = l;
	*nd += na;
}

/* clipped_by = "clipped_by" "{" ( "bounded_by" | bound_clip ) "}" ;
 * bounded_by = "bounded_by" "{" ( "clipped_by" | bound_clip ) "}" ;
 * The keyword alone inside links the two lists into one, as POV-Ray does. */
static void parse_clipped_by(Parse *p, Object *o, const PTok *kw, bool clip)
{
	parse_open_block(p, kw);
	bool linked = o->nclip && o->clip == o->bound;
	if (parse_take_kw(p, clip ? KW_BOUNDED_BY : KW_CLIPPED_BY)) {
		if (clip ? o->nclip > 0 : o->nbound > 0)
			diag_error(kw->t.loc, clip ? "cannot link bounds with previous clips"
			                           : "cannot link clips with previous bounds");
		if (clip) { o->clip = o->bound; o->nclip = o->nbound; }
		else { o->bound = o->clip; o->nbound = o->nclip; }
	} else {
		if (linked)
			diag_error(kw->t.loc, clip ? "cannot add clips after linking bounds and clips"
			                           : "cannot add bounds after linking bounds and clips");
		Object **l;
		int n = parse_bound_clip(p, &l, true);
		if (clip)
			append_list(p, &o->clip, &o->nclip, l, n);
		else
			append_list(p, &o->bound, &o->nbound, l, n);
	}
	parse_close_block(p, kw);
	object_limit_box(o);
}

/* object_modifier = transform_item | texture | interior_texture | pigment | normal | finish | interior
 *                 | material | "no_shadow" | "no_image" | "no_reflection"
 *                 | "no_radiosity" [bool] | object_radiosity
 *                 | "double_illuminate" | "hollow" [bool] | "inverse"
 *                 | "split_union" float | clipped_by | bounded_by | "uv_mapping" ; */
bool parse_object_modifier(Parse *p, Object *o)
{
	Transform t;
	if (parse_transform_item(p, &t)) {
		object_transform(p->scene, o, &t);
		return true;
	}
	const PTok *pk = tok_peek(p);
	if (pk->t.kind != TK_KEYWORD)
		return false;
	switch (pk->t.code) {
	case KW_TEXTURE: {
		TextureStack add = {0};
		PTok kw = tok_next(p);
		parse_texture(p, NULL, &add);
		parse_check_layering(&o->tex, &add, kw.t.loc);
		push_layers(p, &o->tex, &add);
		return true;
	}
	case KW_INTERIOR_TEXTURE: {
		TextureStack add = {0};
		PTok kw = tok_next(p);
		parse_texture(p, NULL, &add);
		parse_check_layering(&o->int_tex, &add, kw.t.loc);
		push_layers(p, &o->int_tex, &add);
		return true;
	}
	case KW_PIGMENT: {
		tok_next(p);
		Texture *tx = own_top_texture(p, o);
		tx->pigment = parse_pigment(p, tx->pigment);
		return true;
	}
	case KW_FINISH: {
		tok_next(p);
		Texture *tx = own_top_texture(p, o);
		tx->finish = parse_finish(p, tx->finish);
		return true;
	}
	case KW_NORMAL: {
		PTok kw = tok_next(p);
		Texture *tx = own_top_texture(p, o);
		parse_texture_normal(p, tx, &kw);
		return true;
	}
	case KW_INTERIOR:
		tok_next(p);
		o->interior = parse_interior(p, o->interior);
		return true;
	case KW_UV_MAPPING: {
		/* as POV-Ray: only while the object has no texture of its own, or
		 * its transforms would already have moved that texture */
		PTok kw = tok_next(p);
		if (o->tex.nlayers)
			diag_error(kw.t.loc, "uv_mapping must be specified before texture");
		o->uv_mapping = true;
		p->scene->settings.uses_uv = true;
		return true;
	}
	case KW_MATERIAL: {
		PTok mk = tok_next(p);
		Material m = {{0}, o->interior};
		parse_material(p, &m);
		if (m.tex.nlayers) {
			parse_check_layering(&o->tex, &m.tex, mk.t.loc);
			push_layers(p, &o->tex, &m.tex);
		}
		o->interior = m.interior;
		return true;
	}
	case KW_NO_SHADOW: tok_next(p); o->no_shadow = parse_flag_value(p); return true;
	case KW_NO_IMAGE: tok_next(p); o->no_image = parse_flag_value(p); return true;
	case KW_NO_REFLECTION: tok_next(p); o->no_reflection = parse_flag_value(p); return true;
	case KW_NO_RADIOSITY: tok_next(p); o->no_radiosity = parse_flag_value(p); return true;
	case KW_RADIOSITY: {
		PTok kw = tok_next(p);
		parse_object_radiosity(p, o, &kw);
		return true;
	}
	case KW_PHOTONS: {
		PTok kw = tok_next(p);
		parse_object_photons(p, o, &kw);
		return true;
	}
	case KW_DOUBLE_ILLUMINATE: tok_next(p); o->double_illuminate = parse_flag_value(p); return true;
	case KW_HOLLOW: tok_next(p); o->hollow = parse_flag_value(p); return true;
	case KW_INVERSE: tok_next(p); o->inverse = !o->inverse; return true;
	case KW_SPLIT_UNION: {
		/* POV-Ray's merge is a kind of union: it takes the keyword (and
		 * never splits anyway) */
		PTok kw = tok_next(p);
		if (o->csg != CSG_UNION && o->csg != CSG_MERGE)
			diag_error(kw.t.loc, "split_union found in non-union object");
		o->no_split = fabs(expr_float(p)) <= 1e-10;
		return true;
	}
	case KW_CUTAWAY_TEXTURES: {
		PTok kw = tok_next(p);
		if (o->csg != CSG_INTERSECTION && o->csg != CSG_DIFFERENCE)
			diag_error(kw.t.loc, "cutaway_textures can only be used with intersection and difference");
		o->cutaway = true;
		return true;
	}
	case KW_CLIPPED_BY: case KW_BOUNDED_BY: {
		PTok kw = tok_next(p);
		parse_clipped_by(p, o, &kw, kw.t.code == KW_CLIPPED_BY);
		return true;
	}
	}
	return false;
}

/* sphere = "sphere" "{" vector [","] float object_modifiers "}" ; */
static Object *parse_sphere(Parse *p, const PTok *kw)
{
	(void)kw;
	Vec3 c = expr_vector(p);
	double r = parse_comma_float(p);
	return sphere_new(p->scene, c, r);
}

/* plane = "plane" "{" vector [","] float object_modifiers "}" ; */
static Object *parse_plane(Parse *p, const PTok *kw)
{
	Vec3 n = expr_vector(p);
	double d = parse_comma_float(p);
	if (v3len(n) < 1e-10)
		diag_error(kw->t.loc, "plane with a zero normal");
	return plane_new(p->scene, n, d);
}

/* box = "box" "{" vector [","] vector object_modifiers "}" ; */
static Object *parse_box(Parse *p, const PTok *kw)
{
	(void)kw;
	Vec3 a = expr_vector(p);
	Vec3 b = parse_comma_vector(p);
	return box_new(p->scene, a, b);
}


/* cylinder = "cylinder" "{" vector [","] vector [","] float [ "open" ] object_modifiers "}" ; */
static Object *parse_cylinder(Parse *p, const PTok *kw)
{
	Vec3 a = expr_vector(p);
	Vec3 b = parse_comma_vector(p);
	double r = parse_comma_float(p);
	bool open = parse_take_kw(p, KW_OPEN);
	Object *o = cylinder_new(p->scene, a, b, r, open);
	if (!o)
		diag_error(kw->t.loc, "degenerate cylinder (both ends at the same point)");
	return o;
}

/* cone = "cone" "{" vector [","] float [","] vector [","] float [ "open" ] object_modifiers "}" ; */
static Object *parse_cone(Parse *p, const PTok *kw)
{
	Vec3 a = expr_vector(p);
	double ra = parse_comma_float(p);
	Vec3 b = parse_comma_vector(p);
	double rb = parse_comma_float(p);
	bool open = parse_take_kw(p, KW_OPEN);
	Object *o = cone_new(p->scene, a, ra, b, rb, open);
	if (!o)
		diag_error(kw->t.loc, "degenerate cone (both ends at the same point)");
	return o;
}

/* torus = "torus" "{" float [","] float [ "sturm" ] object_modifiers "}" ; */
static Object *parse_torus(Parse *p, const PTok *kw)
{
	(void)kw;
	double R = expr_float(p);
	double r = parse_comma_float(p);
	parse_take_kw(p, KW_STURM);
	return torus_new(p->scene, R, r);
}

static bool sturm_modifier(Parse *p, Object *o, const PTok *t)
{
	(void)o;
	if (t->t.kind == TK_KEYWORD && t->t.code == KW_STURM) {
		tok_next(p);
		parse_flag_value(p);
		return true;
	}
	return false;
}

/* disc = "disc" "{" vector [","] vector [","] float [ "," float ] object_modifiers "}" ; */
static Object *parse_disc(Parse *p, const PTok *kw)
{
	Vec3 c = expr_vector(p);
	Vec3 n = parse_comma_vector(p);
	double r = parse_comma_float(p);
	double hole = 0;
	if (parse_take_punct(p, ','))
		hole = expr_float(p);
	Object *o = disc_new(p->scene, c, n, r, hole);
	if (!o)
		diag_error(kw->t.loc, "disc with a zero normal");
	return o;
}

/* triangle = "triangle" "{" vector [","] vector [","] vector object_modifiers "}" ; */
static Object *parse_triangle(Parse *p, const PTok *kw)
{
	Vec3 v[3];
	v[0] = expr_vector(p);
	v[1] = parse_comma_vector(p);
	v[2] = parse_comma_vector(p);
	bool degenerate = false;
	Object *o = triangle_new(p->scene, v[0], v[1], v[2], &degenerate);
	if (degenerate)
		diag_warning(kw->t.loc, "degenerate triangle (zero area): it is never hit");
	return o;
}

/* smooth_triangle = "smooth_triangle" "{" vector [","] vector [","] vector [","] vector [","]
 *                   vector [","] vector object_modifiers "}" ; */
static Object *parse_smooth_triangle(Parse *p, const PTok *kw)
{
	Vec3 pt[3], n[3];
	pt[0] = expr_vector(p);
	n[0] = parse_comma_vector(p);
	for (int i = 1; i < 3; i++) {
		pt[i] = parse_comma_vector(p);
		n[i] = parse_comma_vector(p);
	}
	bool degenerate = false;
	Object *o = smooth_triangle_new(p->scene, pt, n, &degenerate);
	if (degenerate)
		diag_warning(kw->t.loc, "degenerate smooth_triangle: it is never hit");
	return o;
}

/* polygon = "polygon" "{" float { "," vector } object_modifiers "}" ; */
static Object *parse_polygon(Parse *p, const PTok *kw)
{
	SrcLoc at = tok_peek(p)->t.loc;
	int n = expr_to_int(expr_float(p));
	if (n < 3)
		diag_error(at, "a polygon needs at least 3 points");
	Vec3 *pts = arena_alloc(&p->arena, (size_t)n * sizeof *pts);
	for (int i = 0; i < n; i++)
		pts[i] = parse_comma_vector(p);
	bool closed_it = false, degenerate = false;
	Object *o = polygon_new(p->scene, pts, n, &closed_it, &degenerate);
	if (!o)
		diag_error(kw->t.loc, "invalid polygon");
	if (closed_it)
		diag_warning(kw->t.loc, "polygon not closed: closing it");
	if (degenerate)
		diag_warning(kw->t.loc, "degenerate polygon: it is never hit");
	return o;
}

/* quadric = "quadric" "{" vector [","] vector [","] vector [","] float object_modifiers "}" ; */
static Object *parse_quadric(Parse *p, const PTok *kw)
{
	(void)kw;
	Vec3 a = expr_vector(p);
	Vec3 b = parse_comma_vector(p);
	Vec3 c = parse_comma_vector(p);
	double j = parse_comma_float(p);
	return quadric_new(p->scene, a, b, c, j);
}

/* poly_coefficients = "<" float { [","] float } ">" ;
 * exactly poly_term_count(order) of them, in POV-Ray's term order. */
static double *poly_coefficients(Parse *p, const PTok *kw, int order)
{
	int n = poly_term_count(order);
	double *c = arena_alloc(&p->arena, (size_t)n * sizeof *c);
	const char *what = kw->t.code == KW_CUBIC ? "a cubic" : kw->t.code == KW_QUARTIC ? "a quartic" : NULL;
	char name[48];
	if (!what) {
		snprintf(name, sizeof name, "a poly of order %d", order);
		what = name;
	}
	parse_expect_punct(p, '<', "to start the coefficients");
	for (int i = 0; i < n; i++) {
		if (i > 0)
			parse_optional_comma(p);
		const PTok *t = tok_peek(p);
		if (t->t.kind == TK_PUNCT && t->t.code == '>')
			diag_error(t->t.loc, "%s has %d coefficients, not %d", what, n, i);
		c[i] = expr_float(p);
	}
	const PTok *t = tok_peek(p);
	if (!(t->t.kind == TK_PUNCT && t->t.code == '>')) {
		if (t->t.kind == TK_PUNCT && t->t.code == ',')
			tok_next(p);
		t = tok_peek(p);
		if (parse_at_float(p))
			diag_error(t->t.loc, "%s has %d coefficients: expected '>' after the last", what, n);
	}
	parse_expect_punct(p, '>', "after the coefficients");
	return c;
}

/* poly = "poly" "{" float [","] poly_coefficients [ "sturm" ] object_modifiers "}" ; */
static Object *parse_poly(Parse *p, const PTok *kw)
{
	SrcLoc at = tok_peek(p)->t.loc;
	int order = expr_to_int(expr_float(p));
	if (order < 2 || order > 35)
		diag_error(at, "the order of a poly must be 2 to 35, not %d", order);
	parse_optional_comma(p);
	double *c = poly_coefficients(p, kw, order);
	parse_take_kw(p, KW_STURM);
	return poly_new(p->scene, order, c);
}

/* polynomial = "polynomial" "{" float [","] { "xyz" "(" float "," float "," float ")" ":" float [","] }
 *     object_modifiers "}" ;
 * The poly written term by term; terms not given are 0. */
static Object *parse_polynomial(Parse *p, const PTok *kw)
{
	(void)kw;
	SrcLoc at = tok_peek(p)->t.loc;
	int order = expr_to_int(expr_float(p));
	if (order < 2 || order > 35)
		diag_error(at, "the order of a polynomial must be 2 to 35, not %d", order);
	parse_optional_comma(p);
	int n = poly_term_count(order);
	double *c = arena_alloc(&p->arena, (size_t)n * sizeof *c);
	for (int i = 0; i < n; i++)
		c[i] = 0;
	while (parse_at_kw(p, KW_XYZ)) {
		SrcLoc tat = tok_next(p).t.loc;
		parse_expect_punct(p, '(', "after xyz");
		int e[3];
		for (int k = 0; k < 3; k++) {
			if (k)
				parse_expect_punct(p, ',', "between the powers of xyz( )");
			e[k] = expr_to_int(expr_float(p));
		}
		parse_expect_punct(p, ')', "after the powers of xyz( )");
		parse_expect_punct(p, ':', "before the coefficient");
		double v = expr_float(p);
		parse_optional_comma(p);
		if (e[0] < 0 || e[1] < 0 || e[2] < 0 || e[0] + e[1] + e[2] > order)
			diag_error(tat, "xyz(%d, %d, %d) is not a term of a polynomial of order %d", e[0], e[1], e[2], order);
		/* POV-Ray's order: x's power descending, then y's, then z's */
		int term = 0;
		for (int i = order; i >= 0; i--)
			for (int j = order - i; j >= 0; j--)
				for (int k = order - i - j; k >= 0; k--, term++)
					if (i == e[0] && j == e[1] && k == e[2])
						c[term] = v;
	}
	return poly_new(p->scene, order, c);
}

/* cubic = "cubic" "{" poly_coefficients [ "sturm" ] object_modifiers "}" ;
 * quartic = "quartic" "{" poly_coefficients [ "sturm" ] object_modifiers "}" ; */
static Object *parse_cubic_quartic(Parse *p, const PTok *kw)
{
	int order = kw->t.code == KW_CUBIC ? 3 : 4;
	double *c = poly_coefficients(p, kw, order);
	parse_take_kw(p, KW_STURM);
	return poly_new(p->scene, order, c);
}

/* blob_modifiers = { transform_item | "texture" texture_body | "pigment" pigment_body
 *     | "finish" finish_body } ;
 * A component's own transforms and texture; a transform moves the texture
 * written before it, as POV-Ray's do. */
static void blob_modifiers(Parse *p, BlobBuilder *bb, int comp)
{
	Object *tex = NULL;          /* holds the component's texture as it is built */
	for (;;) {
		Transform t;
		if (parse_transform_item(p, &t)) {
			if (comp >= 0)
				blob_transform_component(bb, comp, &t);
			if (tex)
				object_transform(p->scene, tex, &t);
			continue;
		}
		const PTok *k = tok_peek(p);
		if (k->t.kind != TK_KEYWORD)
			break;
		if (!kw_supported(k->t.code))
			parse_unsupported(p, &k->t);   /* `normal` in a component, for now */
		if (k->t.code != KW_TEXTURE && k->t.code != KW_PIGMENT && k->t.code != KW_FINISH &&
		    k->t.code != KW_NORMAL)
			break;
		if (!tex)
			tex = sphere_new(p->scene, v3(0, 0, 0), 1);
		if (!parse_object_modifier(p, tex))
			break;
	}
	if (tex && tex->tex.nlayers && comp >= 0)
		blob_component_texture(bb, comp, arena_dup(&p->scene->arena, &tex->tex, sizeof tex->tex));
}

/* blob = "blob" "{" { "threshold" float | blob_sphere | blob_cylinder
 *     | "component" float [","] float [","] vector } object_modifiers "}" ;
 * blob_sphere = "sphere" "{" vector [","] float [","] [ "strength" ] float blob_modifiers "}" ;
 * blob_cylinder = "cylinder" "{" vector [","] vector [","] float [","] [ "strength" ] float
 *     blob_modifiers "}" ; */
static Object *parse_blob(Parse *p, const PTok *kw)
{
	BlobBuilder *bb = blob_begin(p->scene);
	double threshold = 1;
	int n = 0;
	for (;;) {
		if (parse_take_kw(p, KW_THRESHOLD)) {
			threshold = expr_float(p);
			continue;
		}
		if (parse_take_kw(p, KW_COMPONENT)) {
			double st = expr_float(p);
			double r = parse_comma_float(p);
			Vec3 c = parse_comma_vector(p);
			blob_add_sphere(bb, c, r, st);
			n++;
			continue;
		}
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD || (t->t.code != KW_SPHERE && t->t.code != KW_CYLINDER))
			break;
		PTok ck = tok_next(p);
		parse_open_block(p, &ck);
		int comp;
		if (ck.t.code == KW_SPHERE) {
			Vec3 c = expr_vector(p);
			double r = parse_comma_float(p);
			parse_optional_comma(p);
			parse_take_kw(p, KW_STRENGTH);
			double st = expr_float(p);
			comp = blob_add_sphere(bb, c, r, st);
		} else {
			Vec3 a = expr_vector(p);
			Vec3 b = parse_comma_vector(p);
			double r = parse_comma_float(p);
			parse_optional_comma(p);
			parse_take_kw(p, KW_STRENGTH);
			double st = expr_float(p);
			comp = blob_add_cylinder(bb, a, b, r, st);
			if (comp < 0)
				diag_error(ck.t.loc, "degenerate cylindrical component in blob (both ends at the same point)");
		}
		blob_modifiers(p, bb, comp);
		parse_close_block(p, &ck);
		n++;
	}
	if (n == 0)
		diag_error(kw->t.loc, "a blob needs at least one component");
	return blob_end(bb, threshold);
}

/* `hierarchy` (a mesh's or blob's): whether POV-Ray builds the shape's own
 * bounding tree. It changes only the speed, and we always build it. */
static bool hierarchy_modifier(Parse *p, Object *o, const PTok *t)
{
	(void)o;
	if (t->t.kind == TK_KEYWORD && t->t.code == KW_HIERARCHY) {
		tok_next(p);
		parse_flag_value(p);
		return true;
	}
	return false;
}

/* POV-Ray takes `sturm` and `hierarchy` among a blob's modifiers. */
static bool blob_modifier(Parse *p, Object *o, const PTok *t)
{
	return hierarchy_modifier(p, o, t) || sturm_modifier(p, o, t);
}

/* A mesh triangle's texture, or a texture_list of three texture identifiers
 * (one per vertex), as POV-Ray reads them: the texture block holds one
 * texture identifier and nothing else (POV-Ray refuses a texture body or a
 * modifier there). */
static void mesh_texture(Parse *p, const TextureStack *tex[3])
{
	for (;;) {
		if (parse_at_kw(p, KW_TEXTURE)) {
			PTok kw = tok_next(p);
			parse_open_block(p, &kw);
			SrcLoc at = tok_peek(p)->t.loc;
			Value *v = parse_leading_ident(p, VAL_TEXTURE, "a texture identifier");
			if (!v)
				diag_error(at, "a mesh triangle's texture must be a texture identifier (POV-Ray takes no texture body there)");
			parse_close_block(p, &kw);
			tex[0] = v->ptr;
			tex[1] = tex[2] = NULL;
			continue;
		}
		if (!parse_at_kw(p, KW_TEXTURE_LIST))
			return;
		PTok kw = tok_next(p);
		parse_open_block(p, &kw);
		for (int i = 0; i < 3; i++) {
			if (i) parse_optional_comma(p);
			SrcLoc at = tok_peek(p)->t.loc;
			Value *v = parse_leading_ident(p, VAL_TEXTURE, "a texture identifier");
			if (!v)
				diag_error(at, "expected a texture identifier (one for each vertex) in texture_list");
			tex[i] = v->ptr;
		}
		parse_close_block(p, &kw);
		return;   /* POV-Ray reads nothing after a texture_list */
	}
}

/* mesh = "mesh" "{" { mesh_triangle | "inside_vector" vector } object_modifiers "}" ;
 * mesh_triangle = ("triangle" | "smooth_triangle") "{" vectors [ "uv_vectors" uv [","] uv [","] uv ]
 *     { "texture" "{" TEXTURE_IDENT "}" } [ "texture_list" "{" TEXTURE_IDENT [","] TEXTURE_IDENT [","] TEXTURE_IDENT "}" ] "}" ; */
static Object *parse_mesh(Parse *p, const PTok *kw)
{
	MeshBuilder *mb = mesh_begin(p->scene);
	for (;;) {
		const PTok *t = tok_peek(p);
		bool smooth = t->t.kind == TK_KEYWORD && t->t.code == KW_SMOOTH_TRIANGLE;
		if (t->t.kind == TK_KEYWORD && t->t.code == KW_INSIDE_VECTOR) {
			tok_next(p);
			mesh_inside_vector(mb, expr_vector(p));
			continue;
		}
		if (!smooth && !(t->t.kind == TK_KEYWORD && t->t.code == KW_TRIANGLE))
			break;
		PTok tk = tok_next(p);
		parse_open_block(p, &tk);
		MeshFace f = {0};
		Vec3 n[3];
		double uv[3][2];
		for (int i = 0; i < 3; i++) {
			f.p[i] = expr_vector(p);
			parse_optional_comma(p);
			if (smooth) {
				n[i] = expr_vector(p);
				parse_optional_comma(p);
			}
		}
		if (parse_take_kw(p, KW_UV_VECTORS)) {
			for (int i = 0; i < 3; i++) {
				if (i) parse_optional_comma(p);
				expr_vector_n(p, uv[i], 2);
			}
			f.uv = (const double (*)[2])uv;
		}
		mesh_texture(p, f.tex);
		parse_close_block(p, &tk);
		f.n = smooth ? n : NULL;
		mesh_add_face(mb, &f);
	}
	int ndeg = 0;
	Object *o = mesh_end(mb, &ndeg);
	if (ndeg)
		diag_warning(kw->t.loc, "%d degenerate triangle%s dropped from the mesh", ndeg, ndeg == 1 ? "" : "s");
	return o;
}

/* A count at the head of a mesh2 list: POV-Ray truncates it to an int. */
static int mesh2_count(Parse *p)
{
	int n = expr_to_int(expr_float(p));
	parse_optional_comma(p);
	return n;
}

/* One index triple of a mesh2 list: a vector truncated to ints, each in
 * [0, limit); `what` names the list for the error. */
static void mesh2_triple(Parse *p, int idx[3], int limit, const char *what)
{
	SrcLoc at = tok_peek(p)->t.loc;
	Vec3 v = expr_vector(p);
	parse_optional_comma(p);
	idx[0] = expr_to_int(v.x);
	idx[1] = expr_to_int(v.y);
	idx[2] = expr_to_int(v.z);
	for (int k = 0; k < 3; k++)
		if (idx[k] < 0 || idx[k] >= limit)
			diag_error(at, "%s index %d out of range 0..%d", what, idx[k], limit - 1);
}

typedef struct { int v[3], n[3], uv[3], tex[3]; } Mesh2Face;

/* mesh2 = "mesh2" "{" { "vertex_vectors" "{" float { [","] vector } "}"
 *         | "normal_vectors" "{" float { [","] vector } "}" | "uv_vectors" "{" float { [","] uv } "}" }
 *     [ "texture_list" "{" float { [","] texture } "}" ]
 *     "face_indices" "{" float { [","] vector [ [","] float [ [","] float [ [","] float ] ] ] } "}"
 *     { "uv_indices" "{" float { [","] vector } "}" | "normal_indices" "{" float { [","] vector } "}" }
 *     { "inside_vector" vector } object_modifiers "}" ;
 * The sections come in this order, as POV-Ray reads them; the lists hold
 * exactly as many items as their counts say. */
static Object *parse_mesh2(Parse *p, const PTok *kw)
{
	Vec3 *verts = NULL, *norms = NULL;
	double (*uvs)[2] = NULL;
	int nverts = 0, nnorms = 0, nuvs = 0, ntex = 0;
	const TextureStack **texs = NULL;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD)
			break;
		int code = t->t.code;
		if (code != KW_VERTEX_VECTORS && code != KW_NORMAL_VECTORS && code != KW_UV_VECTORS &&
		    code != KW_TEXTURE_LIST)
			break;
		PTok sk = tok_next(p);
		parse_open_block(p, &sk);
		int n = mesh2_count(p);
		if (code == KW_VERTEX_VECTORS) {
			if (nverts > 0)
				diag_warning(sk.t.loc, "a second vertex_vectors block: the first is ignored");
			if (n <= 0)
				diag_error(sk.t.loc, "vertex_vectors needs at least one vertex");
			verts = arena_alloc(&p->arena, sizeof *verts * (size_t)n);
			for (int i = 0; i < n; i++) {
				verts[i] = expr_vector(p);
				parse_optional_comma(p);
			}
			nverts = n;
		} else if (code == KW_NORMAL_VECTORS) {
			if (nnorms > 0)
				diag_warning(sk.t.loc, "a second normal_vectors block: the first is ignored");
			nnorms = n > 0 ? n : 0;
			norms = arena_alloc(&p->arena, sizeof *norms * (size_t)(nnorms ? nnorms : 1));
			bool warned = false;
			for (int i = 0; i < nnorms; i++) {
				SrcLoc at = tok_peek(p)->t.loc;
				Vec3 v = expr_vector(p);
				parse_optional_comma(p);
				/* POV-Ray turns a zero normal into <1,0,0>, with a warning */
				if (fabs(v.x) < 1e-10 && fabs(v.y) < 1e-10 && fabs(v.z) < 1e-10) {
					v = v3(1, 0, 0);
					if (!warned)
						diag_warning(at, "a zero normal in mesh2 is taken as <1,0,0>");
					warned = true;
				}
				norms[i] = v3norm(v);
			}
		} else if (code == KW_UV_VECTORS) {
			if (nuvs > 0)
				diag_warning(sk.t.loc, "a second uv_vectors block: the first is ignored");
			nuvs = n > 0 ? n : 0;
			uvs = arena_alloc(&p->arena, sizeof *uvs * (size_t)(nuvs ? nuvs : 1));
			for (int i = 0; i < nuvs; i++) {
				expr_vector_n(p, uvs[i], 2);
				parse_optional_comma(p);
			}
		} else {
			ntex = n > 0 ? n : 0;
			texs = arena_alloc(&p->arena, sizeof *texs * (size_t)(ntex ? ntex : 1));
			for (int i = 0; i < ntex; i++) {
				PTok tk = tok_next(p);
				if (!(tk.t.kind == TK_KEYWORD && tk.t.code == KW_TEXTURE))
					diag_error(tk.t.loc, "expected `texture` (%d of the %d in the texture_list)", i + 1, ntex);
				TextureStack one = {0};
				parse_texture(p, NULL, &one);
				texs[i] = arena_dup(&p->scene->arena, &one, sizeof one);
				parse_optional_comma(p);
			}
		}
		parse_close_block(p, &sk);
		if (code == KW_TEXTURE_LIST)
			break;   /* POV-Ray reads the vector lists before the texture_list */
	}
	if (nverts == 0)
		diag_error(kw->t.loc, "a mesh2 needs vertex_vectors");
	PTok fk = tok_next(p);
	if (!(fk.t.kind == TK_KEYWORD && fk.t.code == KW_FACE_INDICES)) {
		if (fk.t.kind == TK_KEYWORD && !kw_supported(fk.t.code))
			parse_unsupported(p, &fk.t);
		diag_error(fk.t.loc, "expected face_indices in mesh2 (after its vector lists and texture_list)");
	}
	parse_open_block(p, &fk);
	int nfaces = mesh2_count(p);
	if (nfaces <= 0)
		diag_error(fk.t.loc, "face_indices needs at least one face");
	Mesh2Face *faces = arena_alloc(&p->arena, sizeof *faces * (size_t)nfaces);
	for (int i = 0; i < nfaces; i++) {
		Mesh2Face *f = &faces[i];
		mesh2_triple(p, f->v, nverts, "face");
		/* up to three texture indices after the vertices' */
		for (int k = 0; k < 3; k++) {
			f->tex[k] = -1;
			if (!parse_at_float(p))
				continue;
			SrcLoc at = tok_peek(p)->t.loc;
			int ti = expr_to_int(expr_float(p));
			parse_optional_comma(p);
			if (ti < 0 || ti >= ntex)
				diag_error(at, "texture index %d out of range (the texture_list has %d)", ti, ntex);
			f->tex[k] = ti;
			if (k == 1 && !parse_at_float(p))
				/* POV-Ray then blends with a texture that is not there */
				diag_error(at, "a face takes one texture index or three (one per vertex), not two");
		}
	}
	parse_close_block(p, &fk);
	bool have_uvi = false, have_ni = false;
	int nnormal_faces = 0;
	for (;;) {
		bool uvi = parse_at_kw(p, KW_UV_INDICES);
		if (!uvi && !parse_at_kw(p, KW_NORMAL_INDICES))
			break;
		PTok ik = tok_next(p);
		if (uvi ? have_uvi : have_ni)
			diag_error(ik.t.loc, "a mesh2 takes one %s block", uvi ? "uv_indices" : "normal_indices");
		parse_open_block(p, &ik);
		SrcLoc at = tok_peek(p)->t.loc;
		int n = mesh2_count(p);
		if (uvi) {
			have_uvi = true;
			if (n != nfaces)
				diag_error(at, "uv_indices must give one entry per face (%d faces, %d given)", nfaces, n);
			for (int i = 0; i < n; i++)
				mesh2_triple(p, faces[i].uv, nuvs, "uv");
		} else {
			have_ni = true;
			if (n > nfaces)
				diag_error(at, "normal_indices gives more entries (%d) than there are faces (%d)", n, nfaces);
			nnormal_faces = n > 0 ? n : 0;
			for (int i = 0; i < nnormal_faces; i++)
				mesh2_triple(p, faces[i].n, nnorms, "normal");
		}
		parse_close_block(p, &ik);
	}
	/* left out, the uv and normal indices are the faces' own when each
	 * vertex has its own uv or normal (POV-Ray's rule) */
	if (!have_uvi && nuvs > 1 && nuvs != nverts)
		diag_error(kw->t.loc, "mesh2 has %d uv_vectors for %d vertices and no uv_indices", nuvs, nverts);
	if (!have_ni && nnorms > 0) {
		if (nnorms != nverts)
			diag_error(kw->t.loc, "mesh2 has %d normal_vectors for %d vertices and no normal_indices",
			           nnorms, nverts);
		nnormal_faces = nfaces;
		for (int i = 0; i < nfaces; i++)
			for (int k = 0; k < 3; k++) faces[i].n[k] = faces[i].v[k];
	}
	MeshBuilder *mb = mesh_begin(p->scene);
	while (parse_take_kw(p, KW_INSIDE_VECTOR))
		mesh_inside_vector(mb, expr_vector(p));
	for (int i = 0; i < nfaces; i++) {
		const Mesh2Face *f = &faces[i];
		MeshFace mf = {0};
		Vec3 n[3];
		double uv[3][2];
		for (int k = 0; k < 3; k++) {
			mf.p[k] = verts[f->v[k]];
			if (i < nnormal_faces) n[k] = norms[f->n[k]];
			if (nuvs > 0) {
				int u = have_uvi ? f->uv[k] : nuvs == 1 ? 0 : f->v[k];
				uv[k][0] = uvs[u][0];
				uv[k][1] = uvs[u][1];
			}
			mf.tex[k] = f->tex[k] >= 0 ? texs[f->tex[k]] : NULL;
		}
		if (f->tex[1] < 0)
			mf.tex[1] = mf.tex[2] = NULL;
		mf.n = i < nnormal_faces ? n : NULL;
		mf.uv = nuvs > 0 ? (const double (*)[2])uv : NULL;
		mesh_add_face(mb, &mf);
	}
	int ndeg = 0;
	Object *o = mesh_end(mb, &ndeg);
	if (ndeg)
		diag_warning(kw->t.loc, "%d degenerate face%s dropped from the mesh2", ndeg, ndeg == 1 ? "" : "s");
	return o;
}

/* bicubic_patch = "bicubic_patch" "{" { "type" float | "flatness" float | "u_steps" float
 *         | "v_steps" float | "accuracy" float }
 *     [ "uv_vectors" vector [","] vector [","] vector [","] vector | float [ float ] float float ]
 *     [","] vector { [","] vector } object_modifiers "}" ;
 * Sixteen control points. The old form gives the type, a flatness for
 * types 2 and 3, and the steps as bare numbers. */
static Object *parse_bicubic_patch(Parse *p, const PTok *kw)
{
	BicubicSpec bs = {.type = -1, .st = {{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
	SrcLoc type_at = kw->t.loc;
	for (;;) {
		if (parse_at_float(p)) {
			/* the old form, which POV-Ray also takes after keywords: bare
			 * numbers, no commas between them */
			type_at = tok_peek(p)->t.loc;
			diag_warning(type_at, "bicubic_patch parameters should be given with keywords (type, flatness, u_steps, v_steps)");
			bs.type = expr_to_int(expr_float(p));
			bs.flatness = 0.1;
			if (bs.type == 2 || bs.type == 3)
				bs.flatness = expr_float(p);
			bs.usteps = expr_to_int(expr_float(p));
			bs.vsteps = expr_to_int(expr_float(p));
			break;
		}
		if (parse_at_kw(p, KW_TYPE)) {
			tok_next(p);
			type_at = tok_peek(p)->t.loc;
			bs.type = expr_to_int(expr_float(p));
		} else if (parse_take_kw(p, KW_FLATNESS)) {
			bs.flatness = expr_float(p);
		} else if (parse_take_kw(p, KW_U_STEPS)) {
			bs.usteps = expr_to_int(expr_float(p));
		} else if (parse_take_kw(p, KW_V_STEPS)) {
			bs.vsteps = expr_to_int(expr_float(p));
		} else if (parse_take_kw(p, KW_ACCURACY)) {
			expr_float(p);   /* POV-Ray reads it and uses it nowhere */
		} else if (parse_take_kw(p, KW_UV_VECTORS)) {
			for (int i = 0; i < 4; i++) {
				if (i) parse_optional_comma(p);
				expr_vector_n(p, bs.st[i], 2);
			}
			break;
		} else {
			break;
		}
	}
	if (bs.type > 1) {
		diag_warning(type_at, "bicubic_patch type %d is no longer supported: type 1 is used", bs.type);
		bs.type = 1;
	}
	if (bs.type < 0)
		diag_error(type_at, "a bicubic_patch needs `type 0` or `type 1`");
	/* the split doubles the subpatches with each step: POV-Ray runs out of
	 * memory long before this */
	if (bs.usteps > 10 || bs.vsteps > 10)
		diag_error(kw->t.loc, "bicubic_patch u_steps and v_steps above 10 are not supported (%d, %d)",
		           bs.usteps, bs.vsteps);
	parse_optional_comma(p);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			if (i || j) parse_optional_comma(p);
			bs.cp[i][j] = expr_vector(p);
		}
	return bicubic_patch_new(p->scene, &bs);
}

/* julia_fractal = "julia_fractal" "{" vector4 { "max_iteration" float
 *         | "slice" vector4 [","] float | "precision" float | "quaternion" | "hypercomplex"
 *         | "sqr" | "cube" | "reciprocal" | "pwr" "(" float "," float ")" | julia_function }
 *     object_modifiers "}" ;
 * julia_function = "exp" | "ln" | "sin" | "asin" | "cos" | "acos" | "tan" | "atan"
 *     | "sinh" | "asinh" | "cosh" | "acosh" | "tanh" | "atanh" ;
 * The last algebra and function given count; quaternions take only sqr and cube. */
static Object *parse_julia_fractal(Parse *p, const PTok *kw)
{
	static const int funcs[][2] = {
		{KW_EXP, JULIA_EXP}, {KW_LN, JULIA_LN}, {KW_SIN, JULIA_SIN}, {KW_ASIN, JULIA_ASIN},
		{KW_COS, JULIA_COS}, {KW_ACOS, JULIA_ACOS}, {KW_TAN, JULIA_TAN}, {KW_ATAN, JULIA_ATAN},
		{KW_SINH, JULIA_SINH}, {KW_ASINH, JULIA_ASINH}, {KW_COSH, JULIA_COSH},
		{KW_ACOSH, JULIA_ACOSH}, {KW_TANH, JULIA_TANH}, {KW_ATANH, JULIA_ATANH},
		{KW_SQR, JULIA_SQR}, {KW_CUBE, JULIA_CUBE}, {KW_RECIPROCAL, JULIA_RECIPROCAL},
	};
	JuliaSpec js = {.slice = {0, 0, 0, 1}, .iter = 20, .precision = 1.0 / 20,
	                .algebra = JULIA_QUATERNION, .func = JULIA_SQR};
	expr_vector_n(p, js.c, 4);
	SrcLoc func_at = kw->t.loc;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD)
			break;
		int code = t->t.code;
		SrcLoc at = t->t.loc;
		if (code == KW_MAX_ITERATION) {
			tok_next(p);
			SrcLoc vat = tok_peek(p)->t.loc;
			double v = floor(expr_float(p));
			js.iter = v <= 0 ? 1 : v > JULIA_MAX_ITER ? JULIA_MAX_ITER + 1 : (int)v;
			if (js.iter > JULIA_MAX_ITER)
				diag_error(vat, "julia_fractal max_iteration above %d is not supported", JULIA_MAX_ITER);
			continue;
		}
		if (code == KW_SLICE) {
			tok_next(p);
			expr_vector_n(p, js.slice, 4);
			parse_optional_comma(p);
			js.slice_d = expr_float(p);
			double l2 = 0;
			for (int i = 0; i < 4; i++) l2 += js.slice[i] * js.slice[i];
			if (fabs(l2) < 1e-10)
				diag_error(at, "the slice vector is zero");
			if (fabs(js.slice[3]) < 1e-10)
				diag_error(at, "the slice vector's t component is zero (the slice must cross the t axis)");
			for (int i = 0; i < 4; i++) js.slice[i] /= sqrt(l2);
			continue;
		}
		if (code == KW_PRECISION) {
			tok_next(p);
			double v = expr_float(p);
			js.precision = 1.0 / (v < 1 ? 1 : v);
			continue;
		}
		if (code == KW_QUATERNION || code == KW_HYPERCOMPLEX) {
			tok_next(p);
			js.algebra = code == KW_QUATERNION ? JULIA_QUATERNION : JULIA_HYPERCOMPLEX;
			continue;
		}
		if (code == KW_PWR) {
			tok_next(p);
			func_at = at;
			js.func = JULIA_PWR;
			PTok open = parse_expect_punct(p, '(', "after pwr");
			(void)open;
			js.expo[0] = expr_float(p);
			parse_expect_punct(p, ',', "between pwr's two exponents");
			js.expo[1] = expr_float(p);
			parse_expect_punct(p, ')', "after pwr's exponents");
			continue;
		}
		bool found = false;
		for (size_t i = 0; i < sizeof funcs / sizeof funcs[0]; i++)
			if (funcs[i][0] == code) {
				tok_next(p);
				func_at = at;
				js.func = funcs[i][1];
				found = true;
				break;
			}
		if (!found)
			break;
	}
	if (js.algebra == JULIA_QUATERNION && js.func != JULIA_SQR && js.func != JULIA_CUBE)
		diag_error(func_at, "a quaternion julia_fractal takes only sqr or cube (the other functions need hypercomplex)");
	return julia_new(p->scene, &js);
}

/* spline_kind = "linear_spline" | "quadratic_spline" | "cubic_spline" | "bezier_spline" ; */
static bool take_spline_kind(Parse *p, int *kind)
{
	static const int kw[4][2] = {
		{KW_LINEAR_SPLINE, SPLINE_LINEAR}, {KW_QUADRATIC_SPLINE, SPLINE_QUADRATIC},
		{KW_CUBIC_SPLINE, SPLINE_CUBIC}, {KW_BEZIER_SPLINE, SPLINE_BEZIER},
	};
	for (int i = 0; i < 4; i++)
		if (parse_take_kw(p, kw[i][0])) {
			*kind = kw[i][1];
			return true;
		}
	return false;
}

/* prism = "prism" "{" { spline_kind | "linear_sweep" | "conic_sweep" } float [","] float [","]
 *         float { [","] vector } [ "open" ] object_modifiers "}" ; */
static Object *parse_prism(Parse *p, const PTok *kw)
{
	int kind = SPLINE_LINEAR;
	bool conic = false;
	for (;;) {
		if (take_spline_kind(p, &kind))
			continue;
		if (parse_take_kw(p, KW_LINEAR_SWEEP)) { conic = false; continue; }
		if (parse_take_kw(p, KW_CONIC_SWEEP)) { conic = true; continue; }
		break;
	}
	double h1 = expr_float(p);
	double h2 = parse_comma_float(p);
	parse_optional_comma(p);
	SrcLoc at = tok_peek(p)->t.loc;
	int n = expr_to_int(expr_float(p));
	static const char *const need[4] = {
		"a prism with linear splines needs at least three points",
		"a prism with quadratic splines needs at least five points",
		"a prism with cubic splines needs at least six points",
		"a prism with Bezier splines needs four points per segment",
	};
	static const int least[4] = {3, 5, 6, 4};
	if (n < least[kind] || (kind == SPLINE_BEZIER && n % 4))
		diag_error(at, "%s", need[kind]);
	double (*pts)[2] = arena_alloc(&p->arena, (size_t)n * sizeof *pts);
	for (int i = 0; i < n; i++) {
		parse_optional_comma(p);
		expr_vector_n(p, pts[i], 2);
	}
	bool open = parse_take_kw(p, KW_OPEN);
	int status = 0;
	Object *o = prism_new(p->scene, kind, conic, h1, h2, (const double (*)[2])pts, n, open, false, &status);
	if (status == 1)
		diag_warning(kw->t.loc, "linear prism not closed: closing it");
	else if (status == 2)
		diag_warning(kw->t.loc, "prism not closed: it is never hit");
	return o;
}

/* lathe = "lathe" "{" [ spline_kind ] float { [","] vector } object_modifiers "}" ; */
static Object *parse_lathe(Parse *p, const PTok *kw)
{
	(void)kw;
	int kind = SPLINE_LINEAR;
	take_spline_kind(p, &kind);
	SrcLoc at = tok_peek(p)->t.loc;
	int n = expr_to_int(expr_float(p));
	static const char *const need[4] = {
		"a lathe with linear splines needs at least two points",
		"a lathe with quadratic splines needs at least three points",
		"a lathe with cubic splines needs at least four points",
		"a lathe with Bezier splines needs four points per segment",
	};
	static const int least[4] = {2, 3, 4, 4};
	if (n < least[kind] || (kind == SPLINE_BEZIER && n % 4))
		diag_error(at, "%s", need[kind]);
	double (*pts)[2] = arena_alloc(&p->arena, (size_t)n * sizeof *pts);
	for (int i = 0; i < n; i++) {
		parse_optional_comma(p);
		SrcLoc pa = tok_peek(p)->t.loc;
		expr_vector_n(p, pts[i], 2);
		if (i > 0 && i < n - 1 && pts[i][0] < 0)
			diag_error(pa, "incorrect point in lathe: a negative radius");
	}
	return lathe_new(p->scene, kind, (const double (*)[2])pts, n);
}

/* sor = "sor" "{" float { [","] vector } [ "open" ] object_modifiers "}" ; */
static Object *parse_sor(Parse *p, const PTok *kw)
{
	SrcLoc at = tok_peek(p)->t.loc;
	int n = expr_to_int(expr_float(p));
	if (n < 4)
		diag_error(at, "a surface of revolution needs at least four points");
	double (*pts)[2] = arena_alloc(&p->arena, (size_t)n * sizeof *pts);
	for (int i = 0; i < n; i++) {
		parse_optional_comma(p);
		SrcLoc pa = tok_peek(p)->t.loc;
		expr_vector_n(p, pts[i], 2);
		if (pts[i][0] < 0 || (i > 1 && i < n - 1 && pts[i][1] <= pts[i - 1][1]))
			diag_error(pa, "incorrect point in surface of revolution: %s",
			           pts[i][0] < 0 ? "a negative radius" : "heights must increase");
	}
	bool open = parse_take_kw(p, KW_OPEN);
	Object *o = sor_new(p->scene, (const double (*)[2])pts, n, open);
	if (!o)
		diag_error(kw->t.loc, "incorrect point in surface of revolution");
	return o;
}

/* superellipsoid = "superellipsoid" "{" vector object_modifiers "}" ; */
static Object *parse_superellipsoid(Parse *p, const PTok *kw)
{
	(void)kw;
	double en[2];
	expr_vector_n(p, en, 2);
	return superellipsoid_new(p->scene, en[0], en[1]);
}

/* ovus = "ovus" "{" float [","] float object_modifiers "}" ; */
static Object *parse_ovus(Parse *p, const PTok *kw)
{
	double rb = expr_float(p);
	double rt = parse_comma_float(p);
	if (rb < 0 || rt < 0)
		diag_error(kw->t.loc, "both ovus radii must be positive");
	if (rt >= 2 * rb)
		diag_warning(kw->t.loc, "the ovus top radius is at least twice the bottom one: it is a sphere");
	return ovus_new(p->scene, rb, rt);
}

/* sphere_sweep = "sphere_sweep" "{" ( "linear_spline" | "cubic_spline" | "b_spline" ) [","] float
 *     { [","] vector [","] float } [ "tolerance" float ] object_modifiers "}" ; */
static Object *parse_sphere_sweep(Parse *p, const PTok *kw)
{
	(void)kw;
	int kind;
	if (parse_take_kw(p, KW_LINEAR_SPLINE))
		kind = SPHERE_SWEEP_LINEAR;
	else if (parse_take_kw(p, KW_CUBIC_SPLINE))
		kind = SPHERE_SWEEP_CUBIC;
	else if (parse_take_kw(p, KW_B_SPLINE))
		kind = SPHERE_SWEEP_B;
	else
		diag_error(tok_peek(p)->t.loc, "a sphere_sweep needs linear_spline, cubic_spline or b_spline");
	parse_optional_comma(p);
	SrcLoc at = tok_peek(p)->t.loc;
	int n = expr_to_int(expr_float(p));
	if (n < 2 || (kind != SPHERE_SWEEP_LINEAR && n < 4))
		diag_error(at, "too few spheres for a sphere_sweep with %s (at least %d)",
		           kind == SPHERE_SWEEP_LINEAR ? "linear_spline" :
		           kind == SPHERE_SWEEP_CUBIC ? "cubic_spline" : "b_spline",
		           kind == SPHERE_SWEEP_LINEAR ? 2 : 4);
	Vec3 *c = arena_alloc(&p->arena, (size_t)n * sizeof *c);
	double *r = arena_alloc(&p->arena, (size_t)n * sizeof *r);
	for (int i = 0; i < n; i++) {
		parse_optional_comma(p);
		c[i] = expr_vector(p);
		r[i] = parse_comma_float(p);
	}
	double tol = 1e-6;
	if (parse_take_kw(p, KW_TOLERANCE))
		tol = expr_float(p);
	return sphere_sweep_new(p->scene, kind, c, r, n, tol);
}

/* POV-Ray accepts `open` anywhere among a cylinder's or cone's modifiers. */
static bool open_modifier(Parse *p, Object *o, const PTok *t)
{
	if (t->t.kind != TK_KEYWORD || t->t.code != KW_OPEN)
		return false;
	tok_next(p);
	cone_set_open(p->scene, o, parse_flag_value(p));
	return true;
}

static const ShapeParser shapes[] = {
	{KW_SPHERE, parse_sphere, NULL},
	{KW_PLANE, parse_plane, NULL},
	{KW_BOX, parse_box, NULL},
	{KW_CYLINDER, parse_cylinder, open_modifier},
	{KW_CONE, parse_cone, open_modifier},
	{KW_TORUS, parse_torus, sturm_modifier},
	{KW_DISC, parse_disc, NULL},
	{KW_TRIANGLE, parse_triangle, NULL},
	{KW_SMOOTH_TRIANGLE, parse_smooth_triangle, NULL},
	{KW_POLYGON, parse_polygon, NULL},
	{KW_QUADRIC, parse_quadric, NULL},
	{KW_MESH, parse_mesh, hierarchy_modifier},
	{KW_MESH2, parse_mesh2, hierarchy_modifier},
	{KW_BICUBIC_PATCH, parse_bicubic_patch, NULL},
	{KW_JULIA_FRACTAL, parse_julia_fractal, NULL},
	{KW_ISOSURFACE, parse_isosurface, NULL},
	{KW_PARAMETRIC, parse_parametric, NULL},
	{KW_PRISM, parse_prism, sturm_modifier},
	{KW_LATHE, parse_lathe, sturm_modifier},
	{KW_SOR, parse_sor, sturm_modifier},
	{KW_SUPERELLIPSOID, parse_superellipsoid, NULL},
	{KW_OVUS, parse_ovus, sturm_modifier},
	{KW_POLY, parse_poly, sturm_modifier},
	{KW_CUBIC, parse_cubic_quartic, sturm_modifier},
	{KW_QUARTIC, parse_cubic_quartic, sturm_modifier},
	{KW_BLOB, parse_blob, blob_modifier},
	{KW_POLYNOMIAL, parse_polynomial, sturm_modifier},
	{KW_TEXT, parse_text, NULL},
	{KW_HEIGHT_FIELD, parse_height_field, hierarchy_modifier},
	{KW_SPHERE_SWEEP, parse_sphere_sweep, NULL},
};

/* shape = sphere | plane | box | cylinder | cone | torus | disc | triangle |
 *     smooth_triangle | polygon | quadric | mesh | mesh2 | bicubic_patch | julia_fractal | isosurface |
 *     prism | lathe | sor | superellipsoid | ovus | poly | cubic | quartic | polynomial | blob | text |
 *     height_field | sphere_sweep | parametric ; */
const ShapeParser *parse_find_shape(int kw)
{
	for (size_t i = 0; i < sizeof shapes / sizeof shapes[0]; i++)
		if (shapes[i].kw == kw)
			return &shapes[i];
	return NULL;
}

/* object_modifiers = { object_modifier | "open" [ float ] | "sturm" [ float ] | "hierarchy" [ float ] } ; */
static void object_modifiers(Parse *p, Object *o, const PTok *kw, const ShapeParser *sp)
{
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind == TK_PUNCT && t->t.code == '}') {
			if (o->int_tex.nlayers && !o->tex.nlayers)
				diag_error(t->t.loc, "an interior_texture needs a texture (outside) on the same object");
			parse_close_block(p, kw);
			return;
		}
		if (parse_object_modifier(p, o))
			continue;
		if (sp && sp->modifier && sp->modifier(p, o, t))
			continue;
		PTok bad = tok_next(p);
		parse_block_error(p, kw, &bad);
	}
}

void parse_object_modifiers(Parse *p, Object *o, const PTok *kw)
{
	object_modifiers(p, o, kw, NULL);
}

/* The kind of value an identifier names (an array's elements' kind). */
static ValKind declared_kind(const PTok *id)
{
	if (id->t.kind != TK_IDENT || !id->sym)
		return VAL_NONE;
	const Value *v = &id->sym->val;
	if (v->kind == VAL_ARRAY)
		return ((const Array *)v->ptr)->elem[0].kind;
	return v->kind;
}

static Object *parse_object_body(Parse *p, const PTok *kw, PTok id);

void parse_push_object(Parse *p, Object ***list, int *n, int *cap, Object *o)
{
	if (*n == *cap) {
		/* the old list stays in the parse arena */
		*cap = *cap ? *cap * 2 : 8;
		Object **nl = arena_alloc(&p->arena, (size_t)*cap * sizeof *nl);
		if (*n)
			memcpy(nl, *list, (size_t)*n * sizeof *nl);
		*list = nl;
	}
	(*list)[(*n)++] = o;
}

/* csg = ( "union" | "merge" | "intersection" | "difference" ) "{"
 *     ( OBJECT_IDENT object_modifiers | { object_item } object_modifiers ) "}" ; */
/* Declared objects nest without any braces (`#declare O = union { object
 * { O } ... }` in a loop) and the tracer descends each CSG level on the C
 * stack, so the depth (kept in each Object by csg_new) is checked here. */
static Object *parse_light_group(Parse *p, const PTok *kw);

static Object *parse_csg(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	/* As POV-Ray: `union { S ... }` with S a declared object is S with
	 * modifiers, as in object { }, whatever the CSG keyword. */
	ValKind first = declared_kind(tok_peek(p));
	if (first == VAL_OBJECT || first == VAL_LIGHT)
		return parse_object_body(p, kw, tok_next(p));
	CsgKind kind = kw->t.code == KW_UNION ? CSG_UNION : kw->t.code == KW_MERGE ? CSG_MERGE
	             : kw->t.code == KW_INTERSECTION ? CSG_INTERSECTION : CSG_DIFFERENCE;
	Object **kids = NULL;
	int n = 0, cap = 0;
	int first_light = p->scene->nlights, first_object = p->scene->nobjects;
	Object *o = NULL;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind == TK_KEYWORD && !kw_supported(t->t.code))
			parse_unsupported(p, &t->t);   /* `union { text {...} }` */
		if (parse_starts_object(t) && !o) {
			PTok ck = tok_next(p);
			Object *c = parse_object_item(p, &ck);
			if (c)
				parse_push_object(p, &kids, &n, &cap, c);
			continue;
		}
		if (!o) {
			/* POV-Ray only warns, and an empty CSG adds nothing (its
			 * lights count as members) */
			if (n + p->scene->nlights - first_light < 2)
				diag_warning(kw->t.loc, "should have at least 2 objects in csg");
			int deep = 0;
			for (int i = 0; i < n; i++)
				deep = kids[i]->depth > deep ? kids[i]->depth : deep;
			if (deep >= MAX_CSG_DEPTH)
				diag_error(kw->t.loc, "CSG nested more than %d deep", MAX_CSG_DEPTH);
			o = csg_new(p->scene, kind, kids, n);
			/* its lights (and their looks_like objects) leave the scene
			 * and go with it, placed when it is */
			int nl = p->scene->nlights - first_light;
			if (nl) {
				o->lights = arena_dup(&p->scene->arena, &p->scene->lights[first_light],
				                      (size_t)nl * sizeof *o->lights);
				o->nlights = nl;
				p->scene->nlights = first_light;
				p->scene->nobjects = first_object;
			}
		}
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			object_transform(p->scene, o, &xf);
			continue;
		}
		if (t->t.kind == TK_PUNCT && t->t.code == '}')
			break;
		if (parse_object_modifier(p, o))
			continue;
		PTok bad = tok_next(p);
		parse_block_error(p, kw, &bad);
	}
	parse_close_block(p, kw);
	return o;
}

/* light_group = "light_group" "{" { object_item }
 *     { transform_item | "global_lights" [ float ] } "}" ;
 * A union whose own light sources light only its objects (and those
 * only, unless `global_lights`, which the outermost group decides); they are
 * numbered when the group is placed. As POV-Ray's Parse_Light_Group, it
 * takes no other modifiers. */
static Object *parse_light_group(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	Object **kids = NULL;
	int n = 0, cap = 0;
	int first_light = p->scene->nlights, first_object = p->scene->nobjects;
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind == TK_KEYWORD && !kw_supported(t->t.code))
			parse_unsupported(p, &t->t);
		if (!parse_starts_object(t))
			break;
		PTok ck = tok_next(p);
		Object *c = parse_object_item(p, &ck);
		if (c)
			parse_push_object(p, &kids, &n, &cap, c);
	}
	int deep = 0;
	for (int i = 0; i < n; i++)
		deep = kids[i]->depth > deep ? kids[i]->depth : deep;
	if (deep >= MAX_CSG_DEPTH)
		diag_error(kw->t.loc, "CSG nested more than %d deep", MAX_CSG_DEPTH);
	Object *o = csg_new(p->scene, CSG_UNION, kids, n);
	o->light_group = true;
	int nl = p->scene->nlights - first_light;
	if (nl) {
		o->lights = arena_dup(&p->scene->arena, &p->scene->lights[first_light],
		                      (size_t)nl * sizeof *o->lights);
		o->nlights = nl;
		p->scene->nlights = first_light;
		p->scene->nobjects = first_object;
	}
	for (;;) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			object_transform(p->scene, o, &xf);
			continue;
		}
		const PTok *t = tok_peek(p);
		if (t->t.kind == TK_PUNCT && t->t.code == '}')
			break;
		PTok k = tok_next(p);
		if (k.t.kind == TK_KEYWORD && k.t.code == KW_GLOBAL_LIGHTS) {
			o->global_lights = parse_at_float(p) ? expr_float(p) > 0.5 : true;
			continue;
		}
		parse_block_error(p, kw, &k);
	}
	parse_close_block(p, kw);
	return o;
}

/* object = "object" "{" IDENT object_modifiers "}" ; */
static Object *parse_object(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	return parse_object_body(p, kw, tok_next(p));
}

/* After `object {`, or a CSG's '{' that an object identifier follows. */
static Object *parse_object_body(Parse *p, const PTok *kw, PTok id)
{
	if (id.t.kind == TK_KEYWORD) {
		/* POV-Ray allows a shape inside object{} too */
		const ShapeParser *sp = parse_find_shape(id.t.code);
		bool csg = id.t.code == KW_UNION || id.t.code == KW_MERGE || id.t.code == KW_INTERSECTION ||
		           id.t.code == KW_DIFFERENCE;
		if (sp || csg || id.t.code == KW_OBJECT || id.t.code == KW_LIGHT_SOURCE) {
			Object *o = parse_object_item(p, &id);
			if (!o)
				diag_error(id.t.loc, "a light_source inside object{} is not supported yet");
			object_modifiers(p, o, kw, NULL);
			return o;
		}
	}
	Value *v = parse_ident_value(p, &id, VAL_OBJECT);
	if (!v) {
		Value *lv = parse_ident_value(p, &id, VAL_LIGHT);
		if (lv) {
			Light l = *(Light *)lv->ptr;
			light_own_looks_like(p->scene, &l);
			for (;;) {
				Transform xf;
				if (!parse_transform_item(p, &xf))
					break;
				light_transform(p->scene, &l, &xf);
			}
			parse_close_block(p, kw);
			scene_add_light(p->scene, &l);
			return NULL;
		}
		parse_expected(p, &id, "an object identifier");
	}
	/* the copy shares the declared object's textures (copy-on-write) */
	Object *o = object_copy(p->scene, v->ptr);
	/* POV-Ray takes `sturm` wherever the shape has it: object { Quartic sturm } */
	static const ShapeParser sturm_ok = {0, NULL, sturm_modifier};
	static const ShapeParser blob_ok = {0, NULL, blob_modifier};
	int kind = o->ops ? o->ops->kind : -1;
	bool has_sturm = kind == SHAPE_POLY || kind == SHAPE_BLOB || kind == SHAPE_TORUS ||
	                 kind == SHAPE_PRISM || kind == SHAPE_LATHE || kind == SHAPE_SOR ||
	                 kind == SHAPE_OVUS;
	object_modifiers(p, o, kw, kind == SHAPE_BLOB ? &blob_ok : has_sturm ? &sturm_ok : NULL);
	return o;
}

bool parse_starts_object(const PTok *t)
{
	if (t->t.kind == TK_IDENT) {
		ValKind k = declared_kind(t);
		return k == VAL_OBJECT || k == VAL_LIGHT || k == VAL_LAZY;
	}
	if (t->t.kind != TK_KEYWORD)
		return false;
	int c = t->t.code;
	return parse_find_shape(c) || c == KW_OBJECT || c == KW_UNION || c == KW_MERGE ||
	       c == KW_INTERSECTION || c == KW_DIFFERENCE || c == KW_LIGHT_SOURCE ||
	       c == KW_LIGHT_GROUP;
}

/* A declared object or light written alone: POV-Ray places a copy, and
 * takes no modifiers after it (they need `object { }`). */
static Object *parse_bare_object(Parse *p, const PTok *id)
{
	bool light = declared_kind(id) == VAL_LIGHT;
	Value *v = parse_ident_value(p, id, light ? VAL_LIGHT : VAL_OBJECT);
	if (!v)
		parse_expected(p, id, "an object");
	if (light) {
		Light l = *(Light *)v->ptr;
		scene_add_light(p->scene, &l);
		return NULL;
	}
	return object_copy(p->scene, v->ptr);
}

/* object_item = shape | csg | object | light_source | OBJECT_IDENT ; (a
 * light is added to the scene directly and yields no object) */
Object *parse_object_item(Parse *p, const PTok *kw)
{
	if (kw->t.kind == TK_IDENT)
		return parse_bare_object(p, kw);
	if (kw->t.kind != TK_KEYWORD)
		parse_expected(p, kw, "an object");
	switch (kw->t.code) {
	case KW_OBJECT:
		return parse_object(p, kw);
	case KW_UNION: case KW_MERGE: case KW_INTERSECTION: case KW_DIFFERENCE:
		return parse_csg(p, kw);
	case KW_LIGHT_GROUP:
		return parse_light_group(p, kw);
	case KW_LIGHT_SOURCE: {
		Light *l = parse_light_source(p, kw);
		scene_add_light(p->scene, l);
		return NULL;
	}
	}
	const ShapeParser *sp = parse_find_shape(kw->t.code);
	if (!sp)
		parse_expected(p, kw, "an object");
	parse_open_block(p, kw);
	/* As POV-Ray's Parse_Object_Id at the head of every shape: `mesh { M
	 * scale 2 }` is object { M scale 2 }, whatever M is and whatever the
	 * shape keyword says (the mesh_camera samples write their meshes so). */
	ValKind first = declared_kind(tok_peek(p));
	if (first == VAL_OBJECT || first == VAL_LIGHT)
		return parse_object_body(p, kw, tok_next(p));
	Object *o = sp->parse(p, kw);
	object_modifiers(p, o, kw, sp);
	return o;
}
