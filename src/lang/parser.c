/* parser.c: the scene statements -> the Scene graph.
 *
 * A recursive-descent parser over the directive layer's token stream; each
 * function is named after its rule in grammar/pov.ebnf and headed by it.
 * Objects (shapes, CSG, `object { }`) are parse_shapes.c's; this file has
 * the statements around them and the shared token helpers. Errors never return: diag
 * unwinds to parse_scene's single recovery point, which frees everything.
 * A #declare whose value snell cannot build yet is not an error: the value
 * is rewound, skipped and kept as a token range, and only a use of it is
 * reported (lazy declarations).
 */
#include "lang/parser.h"
#include "lang/parse_api.h"
#include "lang/func_compile.h"
#include "lang/parse_spline.h"
#include "appearance/pattern.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* math.h in strict C11 has no M_PI */
static const double POV_PI = 3.14159265358979323846;

enum { MAX_NESTING = 500 };

/* ---- small token helpers ---- */

bool parse_at_kw(Parse *p, int kw)
{
	const PTok *t = tok_peek(p);
	return t->t.kind == TK_KEYWORD && t->t.code == kw;
}

bool parse_take_kw(Parse *p, int kw)
{
	if (!parse_at_kw(p, kw))
		return false;
	tok_next(p);
	return true;
}

bool parse_at_punct(Parse *p, int c)
{
	const PTok *t = tok_peek(p);
	return t->t.kind == TK_PUNCT && t->t.code == c;
}

bool parse_take_punct(Parse *p, int c)
{
	if (!parse_at_punct(p, c))
		return false;
	tok_next(p);
	return true;
}

PTok parse_expect_punct(Parse *p, int c, const char *ctx)
{
	PTok t = tok_next(p);
	if (t.t.kind != TK_PUNCT || t.t.code != c) {
		char what[96];
		snprintf(what, sizeof what, "'%c' %s", c, ctx);
		parse_expected(p, &t, what);
	}
	return t;
}

void parse_optional_comma(Parse *p)
{
	parse_take_punct(p, ',');
}

/* A shape's or a light's arguments after the first, each with the optional
 * comma before it (`[","] vector` in the rules). Only the commas between
 * arguments are optional ones: a comma after the last is an error. */
Vec3 parse_comma_vector(Parse *p)
{
	parse_optional_comma(p);
	return expr_vector(p);
}

double parse_comma_float(Parse *p)
{
	parse_optional_comma(p);
	return expr_float(p);
}

PTok parse_open_block(Parse *p, const PTok *kw)
{
	PTok t = tok_next(p);
	if (t.t.kind != TK_PUNCT || t.t.code != '{') {
		char what[96];
		snprintf(what, sizeof what, "'{' after `%.*s`", kw->t.len, kw->t.text);
		parse_expected(p, &t, what);
	}
	if (++p->depth > MAX_NESTING)
		diag_error(t.t.loc, "blocks nested more than %d deep", MAX_NESTING);
	diag_stack_check(t.t.loc);
	return t;
}

_Noreturn void parse_block_error(Parse *p, const PTok *kw, const PTok *found)
{
	char what[160];
	snprintf(what, sizeof what, "'}' to close '%.*s' opened at %d:%d", kw->t.len, kw->t.text,
	         kw->t.loc.line, kw->t.loc.col);
	parse_expected(p, found, what);
}

void parse_close_block(Parse *p, const PTok *kw)
{
	PTok t = tok_next(p);
	if (t.t.kind != TK_PUNCT || t.t.code != '}')
		parse_block_error(p, kw, &t);
	p->depth--;
}

bool parse_block_keyword(Parse *p, const PTok *kw, PTok *k)
{
	if (parse_at_punct(p, '}'))
		return false;
	*k = tok_next(p);
	if (k->t.kind != TK_KEYWORD)
		parse_block_error(p, kw, k);
	return true;
}

Value *parse_leading_ident(Parse *p, ValKind want, const char *what)
{
	if (tok_peek(p)->t.kind != TK_IDENT)
		return NULL;
	PTok id = tok_next(p);
	Value *v = parse_ident_value(p, &id, want);
	if (!v)
		parse_expected(p, &id, what);
	return v;
}

bool parse_at_float(Parse *p)
{
	const PTok *t = tok_peek(p);
	switch (t->t.kind) {
	case TK_NUMBER:
		return true;
	case TK_PUNCT:
		return t->t.code == '(' || t->t.code == '-' || t->t.code == '+' || t->t.code == '!';
	case TK_IDENT:
		return expr_ident_kind(p) == VAL_FLOAT;
	case TK_KEYWORD:
		switch (t->t.code) {
		case KW_ABS: case KW_ACOS: case KW_ASIN: case KW_ATAN: case KW_ATAN2: case KW_CEIL:
		case KW_COS: case KW_DIV: case KW_EXP: case KW_FLOOR: case KW_INT: case KW_LN:
		case KW_LOG: case KW_MAX: case KW_MIN: case KW_MOD: case KW_PI: case KW_POW:
		case KW_RAND: case KW_SIN: case KW_SQRT: case KW_TAN: case KW_TRUE: case KW_FALSE:
		case KW_YES: case KW_NO: case KW_ON: case KW_OFF: case KW_CLOCK: case KW_VDOT:
		case KW_VLENGTH: case KW_SELECT: case KW_DEGREES: case KW_RADIANS: case KW_VERSION:
		case KW_STRLEN: case KW_STRCMP: case KW_VAL: case KW_ASC: case KW_DEFINED:
			return true;
		}
		return false;
	default:
		return false;
	}
}

bool parse_flag_value(Parse *p)
{
	if (parse_at_float(p))
		return fabs(expr_float(p)) > 1e-10;
	return true;
}

RGB parse_rgb(Parse *p)
{
	SrcLoc at = tok_peek(p)->t.loc;
	bool kw_colour = expr_starts_colour(p);
	Value v;
	if (kw_colour) {
		Colour c = expr_colour(p);
		/* `colour 1` promotes the float to all five channels: the user
		 * wrote no filter or transmit, so there is nothing to warn of */
		bool promoted = c.r == c.g && c.g == c.b && c.b == c.f && c.f == c.t;
		if ((c.f != 0 || c.t != 0) && !promoted)
			diag_warning(at, "filter and transmit are ignored here (an RGB-only colour)");
		return rgb(c.r, c.g, c.b);
	}
	expr_add(p, &v);
	if (v.kind == VAL_FLOAT)
		return rgb(v.v[0], v.v[0], v.v[0]);
	if (v.kind != VAL_VECTOR && v.kind != VAL_COLOUR)
		diag_error(at, "expected a colour, found %s %s", val_kind_article(v.kind), val_kind_name(v.kind));
	Colour c = val_to_colour(&v);
	if (v.n > 3 && (c.f != 0 || c.t != 0))
		diag_warning(at, "filter and transmit are ignored here (an RGB-only colour)");
	return rgb(c.r, c.g, c.b);
}

Value *parse_ident_value(Parse *p, const PTok *id, ValKind want)
{
	if (id->t.kind != TK_IDENT || !id->sym)
		return NULL;
	Value *v = &id->sym->val;
	if (v->kind == VAL_ARRAY && parse_at_punct(p, '[')) {
		Array *a = v->ptr;
		int idx = 0;
		for (int d = 0; d < a->ndim; d++) {
			parse_expect_punct(p, '[', "to index an array");
			SrcLoc at = tok_peek(p)->t.loc;
			Value iv;
			expr_full(p, &iv);
			parse_expect_punct(p, ']', "to close an array index");
			int i = expr_to_int(iv.v[0]);
			if (iv.kind != VAL_FLOAT || i < 0 || i >= a->dims[d])
				diag_error(at, "array index out of range 0..%d", a->dims[d] - 1);
			idx = idx * a->dims[d] + i;
		}
		v = &a->elem[idx];
		if (v->kind == VAL_NONE)
			diag_error(id->t.loc, "array element used before it was given a value");
	}
	if (v->kind == VAL_LAZY)
		expr_lazy_used(p, v->ptr, &id->t);
	return v->kind == want ? v : NULL;
}

/* ---- transforms ---- */

static Vec3 scale_vector(Parse *p, SrcLoc at)
{
	Vec3 s = expr_vector(p);
	double *c[3] = {&s.x, &s.y, &s.z};
	for (int i = 0; i < 3; i++) {
		if (*c[i] == 0) {
			diag_warning(at, "illegal value: scale %c by 0.0, changed to 1.0", "XYZ"[i]);
			*c[i] = 1;
		}
	}
	return s;
}

/* transform_item = "translate" vector | "rotate" vector | "scale" vector
 *     | "matrix" "<" float { "," float } ">" | "transform" transform_body ;
 * transform_body = IDENT | "{" transform_block "}" ; */
bool parse_transform_item(Parse *p, Transform *t)
{
	const PTok *pk = tok_peek(p);
	if (pk->t.kind != TK_KEYWORD)
		return false;
	int code = pk->t.code;
	if (code != KW_TRANSLATE && code != KW_ROTATE && code != KW_SCALE && code != KW_MATRIX &&
	    code != KW_TRANSFORM)
		return false;
	PTok kw = tok_next(p);
	xf_identity(t);
	switch (code) {
	case KW_TRANSLATE: xf_translate(t, expr_vector(p)); break;
	case KW_ROTATE: xf_rotate(t, expr_vector(p)); break;
	case KW_SCALE: xf_scale(t, scale_vector(p, kw.t.loc)); break;
	case KW_MATRIX: {
		PTok open = parse_expect_punct(p, '<', "to start the 12 matrix values");
		double m[12];
		for (int i = 0; i < 12; i++) {
			m[i] = expr_float(p);
			if (i < 11)
				parse_expect_punct(p, ',', "between matrix values");
		}
		parse_expect_punct(p, '>', "after the 12th matrix value");
		for (int col = 0; col < 3; col++) {
			if (m[col] == 0 && m[3 + col] == 0 && m[6 + col] == 0) {
				diag_warning(open.t.loc, "matrix column %d is all zero; its diagonal entry set to 1", col);
				m[col * 3 + col] = 1;
			}
		}
		if (!xf_matrix(t, m))
			diag_error(open.t.loc, "singular matrix");
		break;
	}
	case KW_TRANSFORM: {
		Value *v = parse_leading_ident(p, VAL_TRANSFORM, "a transform identifier or '{'");
		if (v) {
			*t = *(Transform *)v->ptr;
		} else {
			PTok open = parse_open_block(p, &kw);
			(void)open;
			parse_transform_block(p, t);
			parse_close_block(p, &kw);
		}
		break;
	}
	}
	return true;
}

/* transform_block = [ IDENT ] { transform_item | "inverse" } ; */
void parse_transform_block(Parse *p, Transform *out)
{
	xf_identity(out);
	Value *v = parse_leading_ident(p, VAL_TRANSFORM, "a transform identifier");
	if (v)
		*out = *(Transform *)v->ptr;
	for (;;) {
		Transform t;
		if (parse_transform_item(p, &t)) {
			xf_compose(out, out, &t);
		} else if (parse_take_kw(p, KW_INVERSE)) {
			Transform inv;
			xf_inverse(&inv, out);
			*out = inv;
		} else {
			return;
		}
	}
}


/* projected_through = "projected_through" "{" object_item object_modifiers "}" ; */
static void parse_projected_through(Parse *p, Light *l, const PTok *k)
{
	if (l->projected_through)
		diag_error(k->t.loc, "only one projected_through is allowed in a light_source");
	parse_open_block(p, k);
	PTok id = tok_next(p);
	if (!parse_starts_object(&id))
		parse_expected(p, &id, "an object in projected_through");
	Object *o = parse_object_item(p, &id);
	if (!o)
		diag_error(id.t.loc, "a light_source cannot be projected through a light_source");
	parse_object_modifiers(p, o, k);
	/* as POV-Ray: the object only stops light, so it keeps no texture */
	if (o->interior) {
		diag_warning(k->t.loc, "projected_through objects can not have an interior; interior removed");
		o->interior = NULL;
	}
	if (o->tex.nlayers) {
		diag_warning(k->t.loc, "projected_through objects can not have a texture; texture removed");
		o->tex.nlayers = 0;
	}
	l->projected_through = o;
}

/* light_source = "light_source" "{" ( IDENT | vector [","] [ colour ] ) { light_item } "}" ;
 * light_item = "shadowless" | "parallel" | "spotlight" | "cylinder" | "point_at" vector
 *     | "radius" float | "falloff" float | "tightness" float
 *     | "fade_distance" float | "fade_power" float
 *     | "area_light" vector [","] vector [","] float [","] float
 *     | "adaptive" float | ( "jitter" | "circular" | "orient" | "area_illumination" ) [ float ]
 *     | "looks_like" "{" object_item object_modifiers "}" | projected_through
 *     | ( "media_interaction" | "media_attenuation" ) [ float ] | transform_item ; */
Light *parse_light_source(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	Light *l = arena_alloc(&p->arena, sizeof *l);
	scene_default_light(l);
	const PTok *t = tok_peek(p);
	Value *lv = NULL;
	if (t->t.kind == TK_IDENT && t->sym && t->sym->val.kind == VAL_LIGHT) {
		PTok id = tok_next(p);
		lv = parse_ident_value(p, &id, VAL_LIGHT);
		*l = *(Light *)lv->ptr;
		light_own_looks_like(p->scene, l);
	} else {
		l->location = expr_vector(p);
		parse_optional_comma(p);
		t = tok_peek(p);
		bool colour = expr_starts_colour(p) || t->t.kind == TK_NUMBER ||
		              (t->t.kind == TK_PUNCT && (t->t.code == '<' || t->t.code == '(')) ||
		              expr_ident_kind(p) == VAL_FLOAT || expr_ident_kind(p) == VAL_VECTOR;
		if (colour)
			l->colour = parse_rgb(p);
	}
	SrcLoc point_at = {0};
	bool point_at_ok = false;       /* given while the light was one that aims */
	bool was_spot = l->spotlight;
	for (;;) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			light_transform(p->scene, l, &xf);
			continue;
		}
		PTok k;
		if (!parse_block_keyword(p, kw, &k))
			break;
		switch (k.t.code) {
		/* POV-Ray 3.7 has one light type, and the last of `shadowless`,
		 * `spotlight` and `cylinder` sets it: a spotlight made shadowless
		 * is a plain point light, and a shadowless light made a spotlight
		 * casts shadows */
		case KW_SHADOWLESS:
			if (l->spotlight || l->cylinder)
				diag_warning(k.t.loc, "`shadowless` after `%s` makes this a plain shadowless point light "
				                      "(as in POV-Ray 3.7, the last light type given wins)",
				             l->spotlight ? "spotlight" : "cylinder");
			l->shadowless = true;
			l->spotlight = false;
			l->cylinder = false;
			break;
		case KW_PARALLEL: l->parallel = true; break;
		case KW_SPOTLIGHT:
			if (l->shadowless)
				diag_warning(k.t.loc, "`spotlight` after `shadowless` makes this light cast shadows "
				                      "(as in POV-Ray 3.7, the last light type given wins)");
			l->shadowless = false;
			l->spotlight = true;
			l->cylinder = false;
			if (!was_spot) {
				l->radius_cos = cos(30 * POV_PI / 180);
				l->falloff_cos = cos(45 * POV_PI / 180);
				l->tightness = 0;
			}
			break;
		case KW_CYLINDER:
			/* as POV-Ray: a cylinder light is parallel, and stays so if
			 * `spotlight` follows */
			if (l->shadowless)
				diag_warning(k.t.loc, "`cylinder` after `shadowless` makes this light cast shadows "
				                      "(as in POV-Ray 3.7, the last light type given wins)");
			l->shadowless = false;
			l->cylinder = true;
			l->spotlight = false;
			l->parallel = true;
			l->cyl_radius = 0.75;
			l->cyl_falloff = 1;
			l->tightness = 0;
			break;
		case KW_POINT_AT:
			point_at = k.t.loc;
			point_at_ok = l->spotlight || l->cylinder || l->parallel;
			l->point_at = expr_vector(p);
			break;
		case KW_RADIUS: case KW_FALLOFF: case KW_TIGHTNESS: {
			/* a spotlight's angles are kept as cosines, a cylinder's radii
			 * as they are; which one is decided where the keyword stands */
			if (!l->spotlight && !l->cylinder)
				diag_error(k.t.loc, "radius, falloff and tightness need a spotlight or a cylinder light");
			double v = expr_float(p);
			if (k.t.code == KW_TIGHTNESS)
				l->tightness = v;
			else if (l->spotlight && k.t.code == KW_RADIUS)
				l->radius_cos = cos(v * POV_PI / 180);
			else if (l->spotlight)
				l->falloff_cos = cos(v * POV_PI / 180);
			else if (k.t.code == KW_RADIUS)
				l->cyl_radius = v;
			else
				l->cyl_falloff = v;
			break;
		}
		case KW_FADE_DISTANCE: l->fade_distance = expr_float(p); break;
		case KW_FADE_POWER: l->fade_power = expr_float(p); break;
		case KW_AREA_LIGHT: {
			l->axis1 = expr_vector(p);
			l->axis2 = parse_comma_vector(p);
			parse_optional_comma(p);
			SrcLoc at = tok_peek(p)->t.loc;
			l->n1 = expr_to_int(expr_float(p));
			l->n2 = expr_to_int(parse_comma_float(p));
			if (l->n1 < 1 || l->n2 < 1)
				diag_error(at, "area_light needs at least one light in each direction");
			break;
		}
		case KW_ADAPTIVE: l->adaptive = expr_to_int(expr_float(p)); break;
		case KW_JITTER: l->jitter = parse_flag_value(p); break;
		case KW_CIRCULAR: l->circular = parse_flag_value(p); break;
		case KW_ORIENT: l->orient = parse_flag_value(p); break;
		case KW_AREA_ILLUMINATION:
			l->area_illumination = parse_at_float(p) ? expr_float(p) > 0 : true;
			if (l->n1 == 0)
				diag_warning(k.t.loc, "area_illumination only affects area_light");
			break;
		case KW_MEDIA_INTERACTION: l->media_interaction = parse_flag_value(p); break;
		case KW_MEDIA_ATTENUATION: l->media_attenuation = parse_flag_value(p); break;
		case KW_PROJECTED_THROUGH: parse_projected_through(p, l, &k); break;
		case KW_PHOTONS: parse_light_photons(p, l, &k); break;
		case KW_LOOKS_LIKE: {
			if (l->looks_like)
				diag_error(k.t.loc, "only one looks_like is allowed in a light_source");
			/* As POV-Ray: the object is moved to where the light is now,
			 * then the modifiers inside the braces apply. */
			parse_open_block(p, &k);
			PTok id = tok_next(p);
			if (!parse_starts_object(&id))
				parse_expected(p, &id, "an object in looks_like");
			Object *o = parse_object_item(p, &id);
			if (!o)
				diag_error(id.t.loc, "a light_source cannot look like a light_source");
			Transform at;
			xf_translate(&at, l->location);
			object_transform(p->scene, o, &at);
			parse_object_modifiers(p, o, &k);
			o->no_shadow = true;
			l->looks_like = o;
			break;
		}
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
	if (point_at.file && !point_at_ok && !l->spotlight && !l->parallel)
		diag_error(point_at, "point_at needs a spotlight, a cylinder or a parallel light");
	if (l->orient)
		l->circular = true;
	if (l->circular && l->n1 > 0 && (l->n1 < 2 || l->n2 < 2)) {
		diag_warning(kw->t.loc, "circular area_light needs at least 2 lights in each direction; "
		             "circular dropped");
		l->circular = l->orient = false;
	}
	if (l->orient && l->n1 > 0) {
		if (fabs(v3len(l->axis1) - v3len(l->axis2)) > 1e-10)
			diag_warning(kw->t.loc, "orient area_light: axis vectors should have the same length");
		if (l->n1 != l->n2)
			diag_warning(kw->t.loc, "orient area_light: the two sizes should be equal");
	}
	return l;
}


/* ---- global settings, background ---- */

static void max_trace_level(Parse *p, const PTok *k)
{
	int n = expr_to_int(expr_float(p));
	if (n < 1)
		n = 1;
	if (n > 256) {
		diag_warning(k->t.loc, "max_trace_level %d is too large; set to 256", n);
		n = 256;
	}
	p->scene->settings.max_trace_level = n;
}

/* `max_trace_level` and `max_intersections` outside global_settings, as
 * POV-Ray still takes them (with its warnings). */
static void parse_old_global(Parse *p, const PTok *k)
{
	if (k->t.code == KW_MAX_TRACE_LEVEL) {
		if (p->lang_version >= 3.0 - 1e-9)
			diag_warning(k->t.loc, "'max_trace_level' should be in global_settings { ... }; "
			             "future versions may not take it outside");
		max_trace_level(p, k);
		return;
	}
	expr_float(p);
	if (p->lang_version >= 3.7 - 1e-9)
		diag_warning(k->t.loc, "'max_intersections' is no longer needed and has no effect in "
		             "POV-Ray 3.7 or later");
}

/* global_settings = "global_settings" "{" { global_item } "}" ;
 * global_item = "max_trace_level" float | "adc_bailout" float | "ambient_light" colour
 *     | "assumed_gamma" ( float | "srgb" ) | "charset" IDENT
 *     | ( "noise_generator" | "max_intersections" | "number_of_waves" ) float
 *     | "irid_wavelength" colour | "hf_gray_16" [ float ] | radiosity ; */
static void parse_global_settings(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	Settings *s = &p->scene->settings;
	PTok k;
	while (parse_block_keyword(p, kw, &k)) {
		switch (k.t.code) {
		case KW_MAX_TRACE_LEVEL: max_trace_level(p, &k); break;
		case KW_ADC_BAILOUT: s->adc_bailout = expr_float(p); break;
		case KW_AMBIENT_LIGHT: s->ambient_light = parse_rgb(p); break;
		case KW_ASSUMED_GAMMA:
			if (p->assumed_gamma_seen) {
				diag_warning(k.t.loc, "new instance of assumed_gamma ignored");
				if (!parse_take_kw(p, KW_SRGB))
					expr_float(p);
				break;
			}
			p->assumed_gamma_seen = true;
			s->assumed_gamma_set = true;
			if (parse_take_kw(p, KW_SRGB)) {
				s->assumed_gamma_srgb = true;
				s->assumed_gamma = 1.0;
			} else {
				s->assumed_gamma = expr_float(p);
				s->assumed_gamma_srgb = false;
			}
			break;
		case KW_CHARSET: {
			PTok cs = tok_next(p);
			p->charset_utf8 = cs.t.kind == TK_KEYWORD && cs.t.code == KW_UTF8;
			break;
		}
		case KW_NOISE_GENERATOR: {
			SrcLoc at = tok_peek(p)->t.loc;
			int g = expr_to_int(expr_float(p));
			if (g < 1 || g > 3)
				diag_error(at, "noise_generator must be 1, 2 or 3");
			s->noise_generator = g;
			s->noise_generator_set = true;
			break;
		}
		case KW_NUMBER_OF_WAVES: {
			SrcLoc at = tok_peek(p)->t.loc;
			int n = expr_to_int(expr_float(p));
			if (n < 1)
				diag_error(at, "number_of_waves must be at least 1");
			s->number_of_waves = n;
			break;
		}
		case KW_MAX_INTERSECTIONS:
			expr_float(p);
			break;
		case KW_IRID_WAVELENGTH: s->irid_wavelength = parse_rgb(p); break;
		case KW_HF_GRAY_16:
			/* POV-Ray 3.7 takes it (and an optional float) and ignores it */
			if (parse_at_float(p))
				expr_float(p);
			diag_warning(k.t.loc, "in POV-Ray 3.7 and later 'hf_gray_16' has to be given as an "
			             "option (+FNg, Grayscale_Output=true); it is ignored here");
			break;
		case KW_RADIOSITY:
			parse_radiosity(p, &k);
			break;
		case KW_PHOTONS:
			parse_photons(p, &k);
			break;
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
}

/* background = "background" "{" colour "}" ; */
static void parse_background(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	p->scene->settings.background = expr_colour(p);
	parse_close_block(p, kw);
}

/* ---- declarations ---- */

static void *keep(Parse *p, const void *v, size_t n)
{
	return arena_dup(&p->scene->arena, v, n);
}

/* array = "array" "[" float "]" { "[" float "]" } [ array_init ] ;
 * array_init = "{" ( rvalue | array_init ) { "," ( rvalue | array_init ) } "}" ; */
static void parse_array(Parse *p, Value *out, const PTok *kw)
{
	Array *a = arena_alloc(&p->arena, sizeof *a);
	int total = 1;
	/* raw peeks: `#declare A = array[2]` needs no ';', and a directive
	 * after it must not run before the declaration is done */
	while (tok_raw_is(p, '[')) {
		PTok open = tok_next(p);
		if (a->ndim == 5)
			diag_error(open.t.loc, "arrays have at most 5 dimensions");
		int n = expr_to_int(expr_float(p));
		parse_expect_punct(p, ']', "to close the array size");
		if (n < 1)
			diag_error(open.t.loc, "array size must be at least 1");
		if (n > 50000000 / total)
			diag_error(open.t.loc, "array too large (more than 50000000 elements in all)");
		a->dims[a->ndim++] = n;
		total *= n;
	}
	if (a->ndim == 0)
		diag_error(kw->t.loc, "expected '[' and a size after `array`");
	a->elem = arena_alloc(&p->arena, (size_t)total * sizeof *a->elem);
	if (tok_raw_is(p, '{')) {
		/* Nested braces, one level per dimension. */
		int idx = 0;
		int level = 0;
		int count[5] = {0};
		PTok open = tok_next(p);
		level = 1;
		while (level > 0) {
			if (parse_at_punct(p, '{')) {
				tok_next(p);
				if (level >= a->ndim)
					diag_error(open.t.loc, "too many braces in an array initialiser");
				count[level] = 0;
				level++;
				continue;
			}
			if (parse_at_punct(p, '}')) {
				PTok c = tok_next(p);
				if (count[level - 1] != a->dims[level - 1])
					diag_error(c.t.loc, "array initialiser has %d elements where %d are needed",
					           count[level - 1], a->dims[level - 1]);
				level--;
				if (level > 0) {
					count[level - 1]++;
					if (!parse_at_punct(p, '}'))
						parse_optional_comma(p);
				}
				continue;
			}
			if (level != a->ndim)
				diag_error(tok_peek(p)->t.loc, "expected '{' in a multi-dimensional array initialiser");
			if (idx >= total)
				diag_error(tok_peek(p)->t.loc, "too many elements in the array initialiser");
			parse_rvalue(p, &a->elem[idx++]);
			count[level - 1]++;
			if (!parse_at_punct(p, '}'))
				parse_optional_comma(p);
		}
	}
	memset(out, 0, sizeof *out);
	out->kind = VAL_ARRAY;
	out->ptr = a;
}

static void parse_rvalue_now(Parse *p, Value *out)
{
	memset(out, 0, sizeof *out);
	const PTok *t = tok_peek(p);
	if (t->t.kind == TK_KEYWORD) {
		int code = t->t.code;
		if (parse_find_shape(code) || code == KW_OBJECT || code == KW_UNION || code == KW_MERGE ||
		    code == KW_INTERSECTION || code == KW_DIFFERENCE || code == KW_LIGHT_GROUP) {
			PTok kw = tok_next(p);
			Object *o = parse_object_item(p, &kw);
			out->kind = VAL_OBJECT;
			out->ptr = o;
			return;
		}
		switch (code) {
		case KW_LIGHT_SOURCE: {
			PTok kw = tok_next(p);
			out->kind = VAL_LIGHT;
			out->ptr = parse_light_source(p, &kw);
			return;
		}
		case KW_CAMERA: {
			PTok kw = tok_next(p);
			int nc = p->ncameras;
			CameraSpec saved = p->camera;
			bool set = p->camera_set;
			parse_camera(p, &kw);
			out->kind = VAL_CAMERA;
			out->ptr = keep(p, &p->camera, sizeof p->camera);
			p->ncameras = nc;
			p->camera = saved;
			p->camera_set = set;
			return;
		}
		case KW_MEDIA:
			tok_next(p);
			out->kind = VAL_MEDIA;
			out->ptr = (void *)parse_media(p);
			return;
		case KW_DENSITY: {
			/* a density is a pigment that starts black */
			PTok kw = tok_next(p);
			Pigment *black = scene_new_pigment(p->scene);
			out->kind = VAL_PIGMENT;
			out->ptr = parse_pigment(p, black);
			parse_refuse_uv(out->ptr, NULL, kw.t.loc, "a density");
			return;
		}
		case KW_FOG: {
			PTok kw = tok_next(p);
			out->kind = VAL_FOG;
			out->ptr = parse_fog(p, &kw);
			return;
		}
		case KW_RAINBOW: {
			PTok kw = tok_next(p);
			out->kind = VAL_RAINBOW;
			out->ptr = parse_rainbow_value(p, &kw);
			return;
		}
		case KW_SKY_SPHERE: {
			PTok kw = tok_next(p);
			out->kind = VAL_SKY_SPHERE;
			out->ptr = parse_sky_sphere(p, &kw);
			return;
		}
		case KW_PIGMENT:
			tok_next(p);
			out->kind = VAL_PIGMENT;
			out->ptr = parse_pigment(p, NULL);
			return;
		case KW_FINISH:
			tok_next(p);
			out->kind = VAL_FINISH;
			out->ptr = parse_finish(p, NULL);
			return;
		case KW_NORMAL:
			tok_next(p);
			out->kind = VAL_NORMAL;
			out->ptr = parse_normal(p, NULL);
			return;
		case KW_INTERIOR:
			tok_next(p);
			out->kind = VAL_INTERIOR;
			out->ptr = parse_interior(p, NULL);
			return;
		case KW_TEXTURE: {
			TextureStack *ts = arena_alloc(&p->scene->arena, sizeof *ts);
			tok_next(p);
			parse_texture(p, NULL, ts);
			while (tok_raw_peek(p)->kind == TK_KEYWORD && tok_raw_peek(p)->code == KW_TEXTURE) {
				tok_next(p);
				parse_texture(p, NULL, ts);
			}
			out->kind = VAL_TEXTURE;
			out->ptr = ts;
			return;
		}
		case KW_MATERIAL: {
			tok_next(p);
			Material *m = arena_alloc(&p->scene->arena, sizeof *m);
			parse_material(p, m);
			out->kind = VAL_MATERIAL;
			out->ptr = m;
			return;
		}
		case KW_TEXTURE_MAP:
			tok_next(p);
			out->kind = VAL_TEXTURE_MAP;
			out->ptr = parse_texture_map_list(p, false);
			return;
		case KW_NORMAL_MAP:
			tok_next(p);
			out->kind = VAL_NORMAL_MAP;
			out->ptr = parse_normal_map_list(p, false);
			return;
		case KW_SLOPE_MAP:
			tok_next(p);
			out->kind = VAL_SLOPE_MAP;
			out->ptr = parse_slope_map_list(p);
			return;
		case KW_PIGMENT_MAP:
			tok_next(p);
			out->kind = VAL_PIGMENT_MAP;
			out->ptr = parse_pigment_map(p, false);
			return;
		case KW_COLOR_MAP:
		case KW_COLOUR_MAP:
			tok_next(p);
			out->kind = VAL_COLOUR_MAP;
			out->ptr = parse_colour_map(p);
			return;
		case KW_TRANSFORM: {
			PTok kw = tok_next(p);
			Transform *xf = arena_alloc(&p->scene->arena, sizeof *xf);
			if (tok_peek(p)->t.kind == TK_IDENT) {
				parse_transform_block(p, xf);
			} else {
				parse_open_block(p, &kw);
				parse_transform_block(p, xf);
				parse_close_block(p, &kw);
			}
			out->kind = VAL_TRANSFORM;
			out->ptr = xf;
			return;
		}
		case KW_ARRAY: {
			PTok kw = tok_next(p);
			parse_array(p, out, &kw);
			return;
		}
		case KW_SPLINE: {
			PTok kw = tok_next(p);
			out->kind = VAL_SPLINE;
			out->ptr = (void *)parse_spline(p, &kw);
			return;
		}
		case KW_FUNCTION: {
			PTok kw = tok_next(p);
			char *name = NULL;
			if (p->declare_frame) {
				name = arena_alloc(&p->scene->arena, (size_t)p->declare_name.len + 1);
				memcpy(name, p->declare_name.text, (size_t)p->declare_name.len);
			}
			out->kind = VAL_FUNCTION;
			out->ptr = (void *)fnc_parse(p, &kw, name);
			return;
		}
		}
		if (!kw_supported(code))
			parse_unsupported(p, &t->t);
	}
	if (t->t.kind == TK_IDENT && t->sym) {
		ValKind k = t->sym->val.kind;
		if (k == VAL_LAZY) {
			/* Copied when it stands alone; anything after it means it is
			 * used in an expression, which is a use. */
			PTok id = tok_next(p);
			const Token *n = tok_raw_peek(p);
			bool alone = n->kind == TK_DIRECTIVE || n->kind == TK_EOF ||
			             (n->kind == TK_PUNCT && (n->code == ';' || n->code == ',' || n->code == ')' ||
			                                      n->code == '}'));
			if (!alone)
				parse_ident_value(p, &id, VAL_LAZY);
			*out = id.sym->val;
			return;
		}
		bool call = (k == VAL_FUNCTION || k == VAL_SPLINE) && tok_raw_peek(p)->kind == TK_PUNCT && tok_raw_peek(p)->code == '(';
		if (k != VAL_FLOAT && k != VAL_VECTOR && k != VAL_COLOUR && k != VAL_STRING && k != VAL_ARRAY &&
		    !call) {
			PTok id = tok_next(p);
			*out = id.sym->val;
			return;
		}
		if (k == VAL_ARRAY) {
			/* Elements of one array share a kind in practice: numeric ones
			 * may start an expression (A[1]*2), others are copied. */
			const Array *a = t->sym->val.ptr;
			ValKind ek = a->elem[0].kind;
			/* (a string has no operators: copied too, so that its
			 * #declare needs no ';', as in POV-Ray) */
			bool numeric = ek == VAL_FLOAT || ek == VAL_VECTOR || ek == VAL_COLOUR;
			const Token *after = tok_raw_peek(p);
			bool indexed = after->kind == TK_PUNCT && after->code == '[';
			if (!indexed || !numeric) {
				PTok id = tok_next(p);
				Value *v = indexed ? parse_ident_value(p, &id, ek) : &id.sym->val;
				if (!v)
					parse_expected(p, &id, "a value");
				*out = *v;
				return;
			}
		}
	}
	if (expr_starts_string(p)) {
		out->kind = VAL_STRING;
		out->str = expr_string(p);
		return;
	}
	expr_add(p, out);
}

/* rvalue = object_item | light_source | camera | fog | sky_sphere | pigment | finish | normal | interior
 *        | texture { texture } | material | colour_map | pigment_map | texture_map | normal_map | slope_map | transform | array
 *        | expression ;
 * A value built with something snell lacks is kept unevaluated (lazy). */
static void parse_rvalue_kept(Parse *p, Value *out);

void parse_rvalue(Parse *p, Value *out)
{
	parse_rvalue_kept(p, out);
	/* A value of five components that is kept (declared, passed to a
	 * macro, stored in an array) is a colour to POV-Ray, held in single
	 * precision: <0.1, 0.2, 0.3, 0.4, 0.5> kept and read back has an x of
	 * 0.100000001490 (checked with povray 3.7.0.10; four components stay
	 * double). */
	if (out->kind == VAL_COLOUR || (out->kind == VAL_VECTOR && out->n == 5))
		for (int i = 0; i < 5; i++)
			out->v[i] = (float)out->v[i];
}

static void parse_rvalue_kept(Parse *p, Value *out)
{
	/* Only a #declare's value is kept lazy: a macro argument outside one
	 * is used at once, so what it lacks is reported where it is. */
	if (p->lazy_jmp || !p->declare_frame) {
		parse_rvalue_now(p, out);
		return;
	}
	/* An identifier naming a whole value (not an element) is copied as is. */
	jmp_buf jb;
	TokMark m = dir_mark(p);
	if (p->have_look) {
		/* the value's first token is already read: cannot rewind to it */
		parse_rvalue_now(p, out);
		return;
	}
	const Token *first = tok_raw_peek(p);
	SrcLoc first_loc = first->loc;
	int saved_depth = p->depth;
	bool in_args = p->rvalue_in_args;
	p->lazy_jmp = &jb;
	if (setjmp(jb) == 0) {
		parse_rvalue_now(p, out);
		p->lazy_jmp = NULL;
		return;
	}
	p->lazy_jmp = NULL;
	p->depth = saved_depth;
	int what = p->lazy_kw;
	SrcLoc where = p->lazy_loc;
	if (!dir_rewind(p, m)) {
		Token t = {.kind = TK_KEYWORD, .code = (short)what, .text = kw_name(what),
		           .len = (int)strlen(kw_name(what)), .loc = where};
		parse_unsupported(p, &t);
	}
	Lazy *lz = arena_alloc(&p->arena, sizeof *lz);
	lz->file = m.file;
	lz->start = m.pos;
	dir_skip_value(p, in_args);
	lz->end = p->frames[p->nframes - 1].pos;
	lz->what = what;
	lz->loc = first_loc;
	(void)where;
	memset(out, 0, sizeof *out);
	out->kind = VAL_LAZY;
	out->ptr = lz;
}

/* default = "#default" "{" { texture | pigment | finish | normal } "}" ; */
void parse_default(Parse *p)
{
	PTok kw = {*p->prev, NULL};
	parse_open_block(p, &kw);
	Scene *s = p->scene;
	PTok k;
	while (parse_block_keyword(p, &kw, &k)) {
		Texture *dt = parse_texture_copy(p, s->default_texture);
		switch (k.t.code) {
		case KW_PIGMENT: dt->pigment = parse_pigment(p, dt->pigment); break;
		case KW_FINISH: dt->finish = parse_finish(p, dt->finish); break;
		case KW_NORMAL: dt->normal = parse_normal(p, dt->normal); break;
		case KW_TEXTURE: {
			TextureStack ts = {0};
			parse_texture(p, dt, &ts);
			dt = ts.layers[0];
			if (dt->pattern)
				diag_error(k.t.loc, "the default texture cannot be a patterned texture");
			break;
		}
		default:
			parse_block_error(p, &kw, &k);
		}
		s->default_texture = dt;
	}
	parse_close_block(p, &kw);
}

/* ---- the scene ---- */

/* statement = object_item | camera | background | global_settings | fog
 *     | sky_sphere | old_statement ;
 * old_statement = "default" default | "include" STRING | "version" float [ ";" ]
 *     | "max_trace_level" float | "max_intersections" float ;
 * The old statements are what POV-Ray 3.7 still takes from older scenes:
 * directives without their '#' (it warns for `include`, as for `declare`),
 * and global settings outside global_settings (with its warning). */
static bool parse_statement(Parse *p)
{
	PTok t = tok_next(p);
	if (t.t.kind == TK_KEYWORD) {
		p->statement_seen = p->statement_seen || t.t.code != KW_VERSION;
		switch (t.t.code) {
		case KW_CAMERA: parse_camera(p, &t); return true;
		case KW_BACKGROUND: parse_background(p, &t); return true;
		case KW_GLOBAL_SETTINGS: parse_global_settings(p, &t); return true;
		case KW_DEFAULT: parse_default(p); return true;
		case KW_INCLUDE:
			diag_warning(t.t.loc, "should have '#' before 'include'");
			dir_run(p, &t.t);
			return true;
		case KW_VERSION:
			/* POV-Ray 3.7 reads the rest as the end of the file once
			 * the ';' is there (its Parse_Frame ungets the end-of-file
			 * token its directive code leaves): nothing after it counts */
			dir_run(p, &t.t);
			if (p->version_semicolon) {
				diag_warning(t.t.loc, "'version' without '#' ends the scene here in POV-Ray 3.7: "
				             "nothing after it is read (write '#version')");
				return false;
			}
			return true;
		case KW_MAX_TRACE_LEVEL:
		case KW_MAX_INTERSECTIONS:
			parse_old_global(p, &t);
			return true;
		case KW_FOG: parse_add_fog(p, parse_fog(p, &t)); return true;
		case KW_RAINBOW: parse_rainbow(p, &t); return true;
		case KW_MEDIA: parse_add_media(p, parse_media(p)); return true;
		case KW_SKY_SPHERE: parse_set_sky_sphere(p, parse_sky_sphere(p, &t), t.t.loc); return true;
		}
	}
	if (parse_starts_object(&t)) {
		Object *o = parse_object_item(p, &t);
		if (o)
			scene_add_object(p->scene, o);
		return true;
	}
	parse_expected(p, &t, "an object, camera, light_source or directive");
}

static void predeclare_float(Parse *p, const char *name, double v)
{
	Sym *s = sym_define(&p->syms, p->syms.global, name, (int)strlen(name));
	s->val.kind = VAL_FLOAT;
	s->val.n = 1;
	s->val.v[0] = v;
}

static void apply_declares(Parse *p)
{
	for (int i = 0; i < p->opt->ndeclares; i++) {
		const Declare *d = &p->opt->declares[i];
		Sym *s = sym_define(&p->syms, p->syms.global, d->name, (int)strlen(d->name));
		char *end;
		double v = strtod(d->value, &end);
		if (*end == 0 && end != d->value) {
			s->val.kind = VAL_FLOAT;
			s->val.n = 1;
			s->val.v[0] = v;
		} else {
			s->val.kind = VAL_STRING;
			s->val.str = arena_strdup(&p->arena, d->value);
		}
	}
}

static void finish_settings(Parse *p)
{
	Settings *s = &p->scene->settings;
	/* the version in force at the end decides the render's noise generator */
	dir_version_noise(p);
	s->version_seen = p->version_seen;
	s->version = p->version_seen ? p->lang_version : 3.62;
	SrcLoc none = {NULL, 0, 0};
	if (p->version_from_include)
		diag_warning(p->first_version, "the scene's first #version is this one, in an included file; "
		             "as in POV-Ray it counts for the scene, which the #version in force at its end "
		             "makes a %s scene for gamma (put '#version %g;' first in the scene to say so)",
		             p->lang_version < 3.7 - 1e-9 ? "pre-3.7" : "3.7", p->lang_version);
	if (!s->assumed_gamma_set) {
		if (!p->version_seen || p->lang_version < 3.7 - 1e-9)
			diag_warning(none, "assumed_gamma not specified, so gamma_correction is turned off for "
			             "compatibility with this pre POV-Ray 3.7 scene");
		else
			diag_warning(none, "assumed_gamma not specified in this POV-Ray 3.7 or later scene; "
			             "future versions may require 'assumed_gamma 1.0'");
	}
	if (!p->version_seen)
		diag_warning(none, "this scene did not contain a #version directive; it is read as a "
		             "pre-3.7 scene for gamma (add '#version 3.7;' as the first line)");
}

/* scene = { statement } ; */
Scene *parse_scene(const Options *opt)
{
	Scene *volatile scene = NULL;
	Parse *volatile p = NULL;
	jmp_buf jb;
	jmp_buf *saved = diag_recovery;
	diag_set_quiet(opt->quiet_all);
	diag_stack_mark();
	if (setjmp(jb)) {
		diag_recovery = saved;
		if (p)
			dir_free(p);
		free(p);
		scene_free(scene);
		return NULL;
	}
	diag_recovery = &jb;
	scene = scene_new();
	p = calloc(1, sizeof *p);
	if (!p)
		diag_fatal("out of memory");
	dir_init(p, opt, scene);
	predeclare_float(p, "image_width", opt->width);
	predeclare_float(p, "image_height", opt->height);
	/* the frame's values, as the frame loop computed them (io/anim.c) */
	predeclare_float(p, "clock_delta", opt->frame.clock_delta);
	predeclare_float(p, "frame_number", opt->frame.frame_number);
	predeclare_float(p, "initial_frame", opt->frame.initial_frame);
	predeclare_float(p, "final_frame", opt->frame.final_frame);
	predeclare_float(p, "initial_clock", opt->frame.initial_clock);
	predeclare_float(p, "final_clock", opt->frame.final_clock);
	{
		Sym *s = sym_define(&p->syms, p->syms.global, "input_file_name", 15);
		s->val.kind = VAL_STRING;
		s->val.str = arena_strdup(&p->arena, opt->input_name ? opt->input_name
		                                     : opt->input ? opt->input : "");
	}
	apply_declares(p);
	if (!opt->input)
		diag_fatal("no input file given");
	dir_open_main(p, opt->input);
	/* POV-Ray reads text strings as UTF-8 when the scene file starts with
	 * a byte above 127 (a byte order mark), until a `charset` says else */
	p->charset_utf8 = p->nfiles > 0 && p->files[0]->len > 0 && (unsigned char)p->files[0]->text[0] > 127;
	while (tok_peek(p)->t.kind != TK_EOF && parse_statement(p))
		;
	if (p->camera_set)
		parse_camera_finish(&p->camera, &scene->camera, p->camera_loc);
	if (scene->nobjects == 0)
		diag_warning(p->prev->loc, "no objects in scene");
	finish_settings(p);
	scene_promote_finish_interiors(scene);
	parse_radiosity_finish(p, p->prev->loc);
	/* building the noise tables and wave sources costs ~2M instructions:
	 * only a scene whose pigments need them pays for them */
	if (p->uses_noise)
		pattern_set_globals(scene->settings.noise_generator, scene->settings.number_of_waves);
	diag_recovery = saved;
	dir_free(p);
	free(p);
	return scene;
}
