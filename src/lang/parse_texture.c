/* parse_texture.c: finish, interior, texture and material blocks (pigments
 * are parse_pattern.c's).
 *
 * Pigments, finishes and textures are copy-on-write: a block starts from
 * what it modifies (a declared value, the object's current texture or the
 * scene default) and shares it until the first item that changes something,
 * which takes a shallow copy of its own first. So `texture { Ball }` costs
 * nothing per object, and a declared pigment or finish is never changed by
 * a later use. What a pigment points to (sub-pigments, colour map,
 * transform) is never changed in place either (pigment_transform makes new
 * ones), which is what makes the shallow copies safe. The
 * storage rules of pov-semantics §3.1 and §3.4 (albedo forms, 1/roughness,
 * reflection min/max, caustics × 45) are applied here, once, so the tracer
 * reads final numbers.
 */
#include "lang/parse_api.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static PTok block_kw(Parse *p)
{
	PTok kw = {p->prev, NULL};
	return kw;
}

/* Shallow copies: the copy may be changed; what it points to is shared. */
Texture *parse_texture_copy(Parse *p, const Texture *src)
{
	return arena_dup(&p->scene->arena, src, sizeof *src);
}

/* reflection = "reflection" ( colour | "{" colour ["," colour] { reflection_item } "}" ) ;
 * reflection_item = "fresnel" [bool] | "falloff" float | "exponent" float | "metallic" [float] ; */
static void parse_reflection(Parse *p, Finish *f)
{
	PTok kw = block_kw(p);
	f->refl_fresnel = false;
	if (!parse_at_punct(p, '{')) {
		RGB c = parse_rgb(p);
		f->refl_min = f->refl_max = c;
		f->refl_falloff = 1;
		return;
	}
	parse_open_block(p, &kw);
	RGB a = parse_rgb(p), b = a;
	bool two = false;
	if (parse_take_punct(p, ',')) {
		b = parse_rgb(p);
		two = true;
	}
	PTok k;
	while (parse_block_keyword(p, &kw, &k)) {
		switch (k.t.code) {
		case KW_FRESNEL: {
			SrcLoc at = tok_peek(p)->t.loc;
			double v = parse_at_float(p) ? expr_float(p) : 1;
			if (v != 0 && v != 1)
				diag_error(at, "fresnel takes on/off (1 or 0)");
			f->refl_fresnel = v != 0;
			break;
		}
		case KW_FALLOFF: f->refl_falloff = expr_float(p); break;
		case KW_EXPONENT: {
			double e = expr_float(p);
			if (e == 0)
				diag_error(k.t.loc, "reflection exponent must not be zero");
			f->refl_exponent_inv = 1 / e;
			break;
		}
		case KW_METALLIC: f->refl_metallic = parse_at_float(p) ? expr_float(p) : 1; break;
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
	if (two) {
		f->refl_min = a;
		f->refl_max = b;
	} else if (f->refl_fresnel) {
		f->refl_min = rgb(0, 0, 0);
		f->refl_max = a;
	} else {
		f->refl_min = f->refl_max = a;
	}
}

/* finish = "finish" finish_body ;
 * finish_body = "{" [ IDENT ] { finish_item } "}" ;
 * finish_item = "ambient" colour | "emission" colour | "diffuse" ["albedo"] float ["," float]
 *             | "brilliance" float | "phong" ["albedo"] float | "phong_size" float
 *             | "specular" ["albedo"] float | "roughness" float | "metallic" [float]
 *             | reflection | "reflection_exponent" float | "conserve_energy" [bool] ; */
Finish *parse_finish(Parse *p, const Finish *base)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	/* shared until the first item, which takes a copy */
	const Finish *from = base ? base : p->scene->default_texture->finish;
	Value *v = parse_leading_ident(p, VAL_FINISH, "a finish identifier or finish item");
	if (v)
		from = v->ptr;
	Finish *f = NULL;
	bool diffuse_albedo = false, phong_albedo = false, specular_albedo = false;
	double roughness = -1;
	PTok k;
	while (parse_block_keyword(p, &kw, &k)) {
		if (!f)
			f = arena_dup(&p->scene->arena, from, sizeof *from);
		switch (k.t.code) {
		case KW_AMBIENT: f->ambient = parse_rgb(p); break;
		case KW_EMISSION: f->emission = parse_rgb(p); break;
		case KW_DIFFUSE:
			diffuse_albedo = parse_take_kw(p, KW_ALBEDO);
			f->diffuse = expr_float(p);
			if (parse_take_punct(p, ','))
				f->diffuse_back = expr_float(p);
			break;
		case KW_BRILLIANCE: f->brilliance = expr_float(p); break;
		case KW_PHONG:
			phong_albedo = parse_take_kw(p, KW_ALBEDO);
			f->phong = expr_float(p);
			break;
		case KW_PHONG_SIZE: f->phong_size = expr_float(p); break;
		case KW_SPECULAR:
			specular_albedo = parse_take_kw(p, KW_ALBEDO);
			f->specular = expr_float(p);
			break;
		case KW_ROUGHNESS:
			roughness = expr_float(p);
			if (roughness == 0) {
				diag_warning(k.t.loc, "zero roughness used");
				f->roughness_exp = 0;
			} else {
				f->roughness_exp = 1 / roughness;
			}
			break;
		case KW_METALLIC: f->metallic = parse_at_float(p) ? expr_float(p) : 1; break;
		case KW_REFLECTION: parse_reflection(p, f); break;
		case KW_REFLECTION_EXPONENT: {
			double e = expr_float(p);
			if (e == 0)
				diag_error(k.t.loc, "reflection_exponent must not be zero");
			f->refl_exponent_inv = 1 / e;
			break;
		}
		case KW_CONSERVE_ENERGY: f->conserve_energy = parse_flag_value(p); break;
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
	if (!f)
		return (Finish *)from;
	if (diffuse_albedo)
		f->diffuse *= (f->brilliance + 1) / 2;
	if (phong_albedo)
		f->phong *= (f->phong_size + 1) / 2;
	if (specular_albedo) {
		double r = f->roughness_exp;
		f->specular *= (r + 2) / (4 * (2 - pow(2, -r / 2)));
	}
	return f;
}

/* interior = "interior" interior_body ;
 * interior_body = "{" [ IDENT ] { interior_item } "}" ;
 * interior_item = "ior" float | "fade_distance" float | "fade_power" float
 *               | ("fade_color" | "fade_colour") colour | "caustics" float ; */
Interior *parse_interior(Parse *p, const Interior *base)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	Interior *in = base ? arena_dup(&p->scene->arena, base, sizeof *base) : scene_new_interior(p->scene);
	Value *v = parse_leading_ident(p, VAL_INTERIOR, "an interior identifier or interior item");
	if (v)
		*in = *(Interior *)v->ptr;
	PTok k;
	while (parse_block_keyword(p, &kw, &k)) {
		switch (k.t.code) {
		case KW_IOR: in->ior = expr_float(p); break;
		case KW_FADE_DISTANCE: in->fade_distance = expr_float(p); break;
		case KW_FADE_POWER: in->fade_power = expr_float(p); break;
		case KW_FADE_COLOR:
		case KW_FADE_COLOUR: in->fade_colour = parse_rgb(p); break;
		case KW_CAUSTICS: in->caustics = expr_float(p) * 45; break;
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
	return in;
}

static void push_top(Parse *p, TextureStack *ts, Texture *t)
{
	Texture **l = arena_alloc(&p->scene->arena, (size_t)(ts->nlayers + 1) * sizeof *l);
	l[0] = t;
	for (int i = 0; i < ts->nlayers; i++)
		l[i + 1] = ts->layers[i];
	ts->layers = l;
	ts->nlayers++;
}

/* texture = "texture" texture_body ;
 * texture_body = "{" [ IDENT ] { "pigment" pigment_body | "normal" normal_body | "finish" finish_body
 *              | "no_bump_scale" [bool] | transform_item } "}" ;
 * The parsed layer goes on top of *layered (a layered identifier pushes
 * all of its layers). */
/* A layer whose pigment and normal are about to be transformed in place: a
 * copy of it with copies of them (the shared ones stay as they were). */
static Texture *own_pigment(Parse *p, const Texture *tx)
{
	Texture *c = parse_texture_copy(p, tx);
	if (c->pigment)
		c->pigment = parse_pigment_copy(p, c->pigment);
	if (c->normal)
		c->normal = parse_normal_copy(p, c->normal);
	return c;
}

void parse_texture_normal(Parse *p, Texture *tx, const PTok *kw)
{
	const Normal *base = tx->normal ? tx->normal : p->scene->default_texture->normal;
	Normal *n = parse_normal(p, base);
	if (n->pat.kind == PAT_SOLID)
		diag_error(kw->t.loc, "no normal type given (a normal needs a pattern)");
	tx->normal = n;
}

/* The words that begin a pattern in a pigment (supported or not). */
static bool is_pattern(int code)
{
	switch (code) {
	case KW_AGATE: case KW_AOI: case KW_AVERAGE: case KW_BOXED: case KW_BOZO: case KW_BRICK:
	case KW_BUMPS: case KW_CELLS: case KW_CHECKER: case KW_CRACKLE: case KW_CYLINDRICAL:
	case KW_DENSITY_FILE: case KW_DENTS: case KW_FACETS: case KW_FUNCTION: case KW_GRADIENT:
	case KW_GRANITE: case KW_HEXAGON: case KW_IMAGE_PATTERN: case KW_JULIA: case KW_LEOPARD:
	case KW_MAGNET: case KW_MANDEL: case KW_MARBLE: case KW_OBJECT: case KW_ONION:
	case KW_PAVEMENT: case KW_PIGMENT_PATTERN: case KW_PLANAR: case KW_QUILTED: case KW_RADIAL:
	case KW_RIPPLES: case KW_SPHERICAL: case KW_SPIRAL1: case KW_SPIRAL2: case KW_SPOTTED:
	case KW_SQUARE: case KW_TILING: case KW_TRIANGULAR: case KW_WAVES: case KW_WOOD:
	case KW_WRINKLES:
		return true;
	}
	return false;
}

Texture *parse_texture(Parse *p, const Texture *base, TextureStack *layered)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	/* shared until an item changes it; then tx is our copy */
	const Texture *shared = base ? base : p->scene->default_texture;
	Texture *tx = NULL;
	TextureStack ident_layers = {0};
	Value *v = parse_leading_ident(p, VAL_TEXTURE, "a texture identifier or texture item");
	if (v) {
		const TextureStack *src = v->ptr;
		for (int i = src->nlayers - 1; i >= 1; i--)
			push_top(p, &ident_layers, src->layers[i]);
		shared = src->layers[0];
	}
	for (;;) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			if (!tx)
				tx = parse_texture_copy(p, shared);
			if (tx->pigment)
				tx->pigment = parse_pigment_copy(p, tx->pigment);
			pigment_transform(p->scene, tx->pigment, &xf);
			if (tx->normal) {
				tx->normal = parse_normal_copy(p, tx->normal);
				normal_transform(p->scene, tx->normal, &xf);
			}
			for (int i = 0; i < ident_layers.nlayers; i++) {
				ident_layers.layers[i] = own_pigment(p, ident_layers.layers[i]);
				pigment_transform(p->scene, ident_layers.layers[i]->pigment, &xf);
				normal_transform(p->scene, ident_layers.layers[i]->normal, &xf);
			}
			continue;
		}
		PTok k;
		if (!parse_block_keyword(p, &kw, &k))
			break;
		switch (k.t.code) {
		case KW_PIGMENT:
			if (!tx)
				tx = parse_texture_copy(p, shared);
			tx->pigment = parse_pigment(p, tx->pigment);
			break;
		case KW_FINISH:
			if (!tx)
				tx = parse_texture_copy(p, shared);
			tx->finish = parse_finish(p, tx->finish);
			break;
		case KW_NORMAL:
			if (!tx)
				tx = parse_texture_copy(p, shared);
			parse_texture_normal(p, tx, &k);
			break;
		case KW_NO_BUMP_SCALE: {
			if (!tx)
				tx = parse_texture_copy(p, shared);
			bool on = parse_flag_value(p);
			if (tx->normal) {
				tx->normal = parse_normal_copy(p, tx->normal);
				tx->normal->no_bump_scale = on;
			}
			break;
		}
		default:
			if (is_pattern(k.t.code)) {
				/* texture { gradient x texture_map {...} }, checker
				 * with two textures, ...: say so, not "expected '}'" */
				char what[96];
				snprintf(what, sizeof what, "a patterned texture (`%s` in texture { })", kw_name(k.t.code));
				parse_unsupported_as(p, &k.t, KW_TEXTURE_MAP, what);
			}
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
	Texture *result = tx ? tx : (Texture *)shared;
	if (layered) {
		for (int i = ident_layers.nlayers - 1; i >= 0; i--)
			push_top(p, layered, ident_layers.layers[i]);
		push_top(p, layered, result);
	}
	return result;
}

/* material = "material" material_body ;
 * material_body = "{" [ IDENT ] { "texture" texture_body | "interior" interior_body | transform_item } "}" ; */
void parse_material(Parse *p, Material *m)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	Value *v = parse_leading_ident(p, VAL_MATERIAL, "a material identifier or material item");
	if (v)
		*m = *(Material *)v->ptr;
	for (;;) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			/* the layer array may be a declared material's: a new one */
			Texture **l = arena_alloc(&p->scene->arena, (size_t)(m->tex.nlayers ? m->tex.nlayers : 1) * sizeof *l);
			for (int i = 0; i < m->tex.nlayers; i++) {
				l[i] = own_pigment(p, m->tex.layers[i]);
				pigment_transform(p->scene, l[i]->pigment, &xf);
				normal_transform(p->scene, l[i]->normal, &xf);
			}
			m->tex.layers = l;
			continue;
		}
		PTok k;
		if (!parse_block_keyword(p, &kw, &k))
			break;
		switch (k.t.code) {
		case KW_TEXTURE: {
			TextureStack ts = m->tex;
			parse_texture(p, NULL, &ts);
			m->tex = ts;
			break;
		}
		case KW_INTERIOR: m->interior = parse_interior(p, m->interior); break;
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
}
