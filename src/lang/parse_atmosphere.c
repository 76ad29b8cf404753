/* parse_atmosphere.c: `fog { }`, `rainbow { }` and `sky_sphere { }` -> the Scene.
 *
 * Each is a block of items in any order, as POV-Ray's Parse_Fog and
 * Parse_Skysphere read them (parstxtr.cpp), starting from a declared one
 * when the block opens with its identifier. A fog is added to the scene's
 * list (all of them apply); the last sky_sphere wins. What POV-Ray derives
 * at the end of the block (the fog's unit up vector) is done here, so the
 * tracer gets final values.
 */
#include "lang/parse_api.h"

#include <math.h>
#include <string.h>

static const double POV_PI = 3.14159265358979323846;

/* fog = "fog" "{" [ IDENT ] { fog_item } "}" ;
 * fog_item = colour | "distance" float | float | "fog_type" float
 *     | "fog_offset" float | "fog_alt" float | "up" vector | "turbulence" vector
 *     | "turb_depth" float | "octaves" float | "omega" float | "lambda" float
 *     | transform_item ;
 * (A bare float is the distance, with POV-Ray's warning; a transform turns
 * the up vector, and a translate is ignored with a warning.) */
Fog *parse_fog(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	Fog *f = arena_alloc(&p->scene->arena, sizeof *f);
	memset(f, 0, sizeof *f);
	f->type = FOG_CONSTANT;
	f->up = v3(0, 1, 0);
	f->octaves = 6;
	f->omega = 0.5;
	f->lambda = 2;
	f->turb_depth = 0.5;
	/* a colour identifier may come first too */
	if (expr_ident_kind(p) == VAL_FOG) {
		Value *v = parse_leading_ident(p, VAL_FOG, "a fog identifier or fog item");
		*f = *(Fog *)v->ptr;
	}
	for (;;) {
		if (expr_starts_colour(p)) {
			f->colour = expr_colour(p);
			continue;
		}
		if (tok_peek(p)->t.kind != TK_KEYWORD && parse_at_float(p)) {
			diag_warning(tok_peek(p)->t.loc, "should use the distance keyword");
			f->distance = expr_float(p);
			continue;
		}
		const PTok *pk = tok_peek(p);
		if (pk->t.kind == TK_KEYWORD && pk->t.code == KW_TRANSLATE) {
			SrcLoc at = pk->t.loc;
			tok_next(p);
			expr_vector(p);
			diag_warning(at, "a fog's up vector cannot be translated; translate ignored");
			continue;
		}
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			f->up = mat_dir(&xf.fwd, f->up);
			continue;
		}
		PTok k;
		if (!parse_block_keyword(p, kw, &k))
			break;
		switch (k.t.code) {
		case KW_DISTANCE: f->distance = expr_float(p); break;
		case KW_FOG_TYPE: {
			int n = (int)expr_float(p);
			if (n < 1 || n > 2)
				diag_warning(k.t.loc, "unknown fog type %d (constant fog used)", n);
			f->type = n == 2 ? FOG_GROUND : FOG_CONSTANT;
			break;
		}
		case KW_FOG_OFFSET: f->offset = expr_float(p); break;
		case KW_FOG_ALT: f->alt = expr_float(p); break;
		case KW_UP: f->up = expr_vector(p); break;
		/* as in POV-Ray, any of these but turb_depth turns turbulence on
		 * (with a zero vector until `turbulence` gives one) */
		case KW_TURBULENCE: f->turb = expr_vector(p); f->turbulent = true; break;
		case KW_TURB_DEPTH: f->turb_depth = expr_float(p); break;
		case KW_OCTAVES: {
			int n = (int)expr_float(p);
			f->octaves = n < 1 ? 1 : n > 10 ? 10 : n;
			f->turbulent = true;
			break;
		}
		case KW_OMEGA: f->omega = expr_float(p); f->turbulent = true; break;
		case KW_LAMBDA: f->lambda = expr_float(p); f->turbulent = true; break;
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
	if (v3len(f->up) == 0)
		diag_error(kw->t.loc, "fog up vector is zero");
	f->up = v3norm(f->up);
	if (f->turbulent)
		p->uses_noise = true;
	return f;
}

/* sky_sphere = "sky_sphere" "{" [ IDENT ] { sky_sphere_item } "}" ;
 * sky_sphere_item = "pigment" pigment_body | "emission" colour | transform_item ; */
SkySphere *parse_sky_sphere(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	SkySphere *s = arena_alloc(&p->scene->arena, sizeof *s);
	memset(s, 0, sizeof *s);
	s->emission = rgb(1, 1, 1);
	xf_identity(&s->xf);
	Value *v = parse_leading_ident(p, VAL_SKY_SPHERE, "a sky_sphere identifier or sky_sphere item");
	if (v)
		*s = *(SkySphere *)v->ptr;
	int cap = s->npigments;
	for (;;) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			xf_compose(&s->xf, &s->xf, &xf);
			s->have_xf = true;
			continue;
		}
		PTok k;
		if (!parse_block_keyword(p, kw, &k))
			break;
		switch (k.t.code) {
		case KW_PIGMENT: {
			const Pigment *pg = parse_pigment(p, NULL);
			parse_refuse_uv(pg, NULL, k.t.loc, "a sky_sphere");
			if (s->npigments == cap) {
				cap = cap ? 2 * cap : 4;
				const Pigment **np = arena_alloc(&p->scene->arena, (size_t)cap * sizeof *np);
				if (s->npigments)
					memcpy(np, s->pigments, (size_t)s->npigments * sizeof *np);
				s->pigments = np;
			}
			s->pigments[s->npigments++] = pg;
			break;
		}
		case KW_EMISSION: s->emission = parse_rgb(p); break;
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
	if (s->npigments == 0)
		diag_error(kw->t.loc, "empty sky_sphere (it needs at least one pigment)");
	return s;
}

/* rainbow = "rainbow" "{" [ IDENT ] { rainbow_item } "}" ;
 * rainbow_item = "angle" float | "width" float | "distance" float | "jitter" float
 *     | "direction" vector | "up" vector | "arc_angle" float | "falloff_angle" float
 *     | colour_map ;
 * What POV-Ray's Parse_Rainbow derives is done here: the angles in radians
 * (arc and falloff halved), the falloff width, unit vectors with up made
 * perpendicular to the direction. A declared rainbow keeps its angle and
 * width in degrees, converted where it is used: `rainbow { R }` draws the
 * bow R declares. (POV-Ray 3.7.0.10 draws no bow from a declared rainbow and
 * aborts when it frees the scene; the warning says so.) */
Rainbow *parse_rainbow_value(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	Rainbow r;
	memset(&r, 0, sizeof r);
	r.distance = 1e7;
	r.arc_angle = r.falloff_angle = 180;   /* POV-Ray's defaults, not converted */
	r.up = v3(0, 1, 0);
	if (expr_ident_kind(p) == VAL_RAINBOW) {
		Value *v = parse_leading_ident(p, VAL_RAINBOW, "a rainbow identifier or rainbow item");
		r = *(const Rainbow *)v->ptr;
		diag_warning(kw->t.loc, "POV-Ray 3.7.0.10 draws no rainbow made from a declared one "
		             "(and aborts at its end); snell draws the declared bow");
	}
	bool have_arc = false, have_falloff = false;
	PTok k;
	while (parse_block_keyword(p, kw, &k)) {
		switch (k.t.code) {
		case KW_ANGLE: r.angle = expr_float(p); break;
		case KW_WIDTH: r.width = expr_float(p); break;
		case KW_DISTANCE: r.distance = expr_float(p); break;
		case KW_JITTER: r.jitter = expr_float(p); break;
		case KW_DIRECTION: r.antisolar = expr_vector(p); break;
		case KW_UP: r.up = expr_vector(p); break;
		case KW_ARC_ANGLE: case KW_FALLOFF_ANGLE: {
			SrcLoc at = tok_peek(p)->t.loc;
			double a = expr_float(p);
			bool arc = k.t.code == KW_ARC_ANGLE;
			if (a < 0 || a > 360)
				diag_error(at, "illegal %s in rainbow (use a value from 0 to 360 degrees)",
				           arc ? "arc angle" : "falloff angle");
			if (arc) {
				r.arc_angle = a * POV_PI / 360;
				have_arc = true;
			} else {
				r.falloff_angle = a * POV_PI / 360;
				have_falloff = true;
			}
			break;
		}
		case KW_COLOR_MAP: case KW_COLOUR_MAP: {
			ColourMap *m = parse_colour_map(p);
			Pigment *pg = scene_new_pigment(p->scene);
			parse_set_pattern_kind(pg, PAT_GRADIENT);
			pg->gradient = v3(1, 0, 0);
			pg->map = m->e;
			pg->nmap = m->n;
			r.pigment = pg;
			break;
		}
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
	if (have_arc && !have_falloff)
		r.falloff_angle = r.arc_angle;
	if (r.arc_angle < r.falloff_angle)
		diag_error(kw->t.loc, "the rainbow's arc angle is smaller than its falloff angle");
	r.falloff_width = r.arc_angle - r.falloff_angle;
	if (fabs(v3dot(r.antisolar, r.antisolar)) < 1e-10)
		diag_error(kw->t.loc, "the rainbow's direction vector is zero");
	if (fabs(v3dot(r.up, r.up)) < 1e-10)
		diag_error(kw->t.loc, "the rainbow's up vector is zero");
	r.antisolar = v3norm(r.antisolar);
	r.up = v3norm(r.up);
	if (fabs(1 - fabs(v3dot(r.up, r.antisolar))) < 1e-10)
		diag_error(kw->t.loc, "the rainbow's up and direction vectors are co-linear");
	r.right = v3cross(r.up, r.antisolar);
	r.up = v3norm(v3cross(r.antisolar, r.right));
	r.right = v3norm(r.right);
	Rainbow *out = arena_alloc(&p->scene->arena, sizeof *out);
	*out = r;
	return out;
}

void parse_rainbow(Parse *p, const PTok *kw)
{
	Rainbow r = *parse_rainbow_value(p, kw);
	r.angle = (r.angle - 0.5 * r.width) * POV_PI / 180;
	r.width *= POV_PI / 180;
	Scene *sc = p->scene;
	Rainbow *nr = arena_alloc(&sc->arena, (size_t)(sc->nrainbows + 1) * sizeof *nr);
	if (sc->nrainbows)
		memcpy(nr, sc->rainbows, (size_t)sc->nrainbows * sizeof *nr);
	nr[sc->nrainbows++] = r;
	sc->rainbows = nr;
}

void parse_add_fog(Parse *p, Fog *f)
{
	Scene *sc = p->scene;
	Fog *nf = arena_alloc(&sc->arena, (size_t)(sc->nfogs + 1) * sizeof *nf);
	if (sc->nfogs)
		memcpy(nf, sc->fogs, (size_t)sc->nfogs * sizeof *nf);
	nf[sc->nfogs] = *f;
	sc->fogs = nf;
	sc->nfogs++;
}

void parse_set_sky_sphere(Parse *p, const SkySphere *s, SrcLoc at)
{
	if (p->scene->sky_sphere)
		diag_warning(at, "only one sky_sphere allowed (the last one is used)");
	p->scene->sky_sphere = s;
}
