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
#include "appearance/image_map.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static PTok block_kw(Parse *p)
{
	PTok kw = {*p->prev, NULL};
	return kw;
}

/* Shallow copies: the copy may be changed; what it points to is shared. */
Texture *parse_texture_copy(Parse *p, const Texture *src)
{
	return arena_dup(&p->scene->arena, src, sizeof *src);
}

/* reflection = "reflection" ( colour | "{" colour [","] [ colour ] { reflection_item } "}" ) ;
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
	/* as POV-Ray: an optional comma, then a second colour if anything but
	 * the block's end or one of its keywords follows */
	parse_take_punct(p, ',');
	const PTok *nt = tok_peek(p);
	bool option = nt->t.kind == TK_KEYWORD &&
	              (nt->t.code == KW_FRESNEL || nt->t.code == KW_FALLOFF ||
	               nt->t.code == KW_EXPONENT || nt->t.code == KW_METALLIC);
	if (!option && !(nt->t.kind == TK_PUNCT && nt->t.code == '}')) {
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

/* irid = "irid" "{" float { "thickness" float | "turbulence" vector } "}" ;
 * (turbulence is read as a vector, as POV-Ray does, and only x is used) */
static void parse_irid(Parse *p, Finish *f)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	f->irid = expr_float(p);
	PTok k;
	while (parse_block_keyword(p, &kw, &k)) {
		switch (k.t.code) {
		case KW_THICKNESS: f->irid_thickness = expr_float(p); break;
		case KW_TURBULENCE:
			p->uses_noise = true;
			f->irid_turb = expr_vector(p).x;
			break;
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
}

/* The pre-3.1 interior items a finish may hold (k just read: "ior",
 * "caustics" or "refraction"), with POV-Ray's warning; it moves them to
 * the object's interior after the parse (scene_promote_finish_interiors). */
static void finish_interior_item(Parse *p, Finish *f, const PTok *k)
{
	float v = (float)expr_float(p);
	switch (k->t.code) {
	case KW_IOR:
		f->ior = v;
		f->has_ior = true;
		diag_warning(k->t.loc, "`ior` belongs in interior { }: it is moved to the object's "
		             "interior, as POV-Ray does");
		break;
	case KW_CAUSTICS:
		f->caustics = v;
		f->has_caustics = true;
		diag_warning(k->t.loc, "`caustics` belongs in interior { }: it is moved to the "
		             "object's interior, as POV-Ray does, without the interior's "
		             "factor of 45");
		break;
	default:
		f->refraction = v;
		f->has_refraction = true;
		diag_warning(k->t.loc, "`refraction` is not needed to turn refraction on; to "
		             "attenuate, use fade_distance and fade_power in interior { }");
	}
}

/* finish = "finish" finish_body ;
 * finish_body = "{" [ IDENT ] { finish_item } "}" ;
 * finish_item = "ambient" colour | "emission" colour | "diffuse" ["albedo"] float ["," float]
 *             | "brilliance" float | "phong" ["albedo"] float | "phong_size" float
 *             | "specular" ["albedo"] float | "roughness" float | "metallic" [float]
 *             | reflection | "reflection_exponent" float | "conserve_energy" [bool]
 *             | "crand" float | irid | "ior" float | "caustics" float | "refraction" float ; */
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
		case KW_IOR: case KW_CAUSTICS: case KW_REFRACTION: finish_interior_item(p, f, &k); break;
		case KW_CRAND: f->crand = expr_float(p); break;
		case KW_IRID: parse_irid(p, f); break;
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
 *               | ("fade_color" | "fade_colour") colour | "caustics" float
 *               | "dispersion" float | "dispersion_samples" float | "refraction" float
 *               | media ; */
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
		case KW_IOR:
			in->ior = expr_float(p);
			in->ior_given = true;
			break;
		case KW_DISPERSION: in->dispersion = expr_float(p); break;
		case KW_DISPERSION_SAMPLES: {
			SrcLoc at = tok_peek(p)->t.loc;
			in->disp_samples = (int)expr_float(p);
			if (in->disp_samples < 2)
				diag_error(at, "dispersion samples minimum is 2");
			break;
		}
		case KW_FADE_DISTANCE: in->fade_distance = expr_float(p); break;
		case KW_FADE_POWER: in->fade_power = expr_float(p); break;
		case KW_FADE_COLOR:
		case KW_FADE_COLOUR: in->fade_colour = parse_rgb(p); break;
		case KW_CAUSTICS: in->caustics = expr_float(p) * 45; break;
		case KW_REFRACTION:
			/* pre-3.1; a plain texture's finish sets it again (to 1 unless
			 * it says otherwise), so it counts under patterned ones only */
			in->old_refract = expr_float(p);
			diag_warning(k.t.loc, "`refraction` is not needed to turn refraction on; to "
			             "attenuate, use fade_distance and fade_power");
			break;
		case KW_MEDIA: parse_interior_add_media(p, in, parse_media(p)); break;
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
	case KW_RIPPLES: case KW_SLOPE: case KW_SPHERICAL: case KW_SPIRAL1: case KW_SPIRAL2: case KW_SPOTTED:
	case KW_SQUARE: case KW_TILING: case KW_TRIANGULAR: case KW_WAVES: case KW_WOOD:
	case KW_WRINKLES:
		return true;
	}
	return false;
}

/* Moves one layer (the caller's own copy) by xf: its pigment and normal,
 * or a patterned texture's pattern only (its entries see the point it
 * makes, as POV-Ray's Transform_Textures has it). */
static void transform_layer(Parse *p, Texture *tx, const Transform *xf)
{
	if (tx->pattern) {
		tx->pattern = parse_pigment_copy(p, tx->pattern);
		pigment_transform(p->scene, tx->pattern, xf);
		return;
	}
	if (tx->pigment)
		tx->pigment = parse_pigment_copy(p, tx->pigment);
	pigment_transform(p->scene, tx->pigment, xf);
	if (tx->normal) {
		tx->normal = parse_normal_copy(p, tx->normal);
		normal_transform(p->scene, tx->normal, xf);
	}
}

static const TextureStack *default_stack(Parse *p)
{
	TextureStack *ts = arena_alloc(&p->scene->arena, sizeof *ts);
	push_top(p, ts, p->scene->default_texture);
	return ts;
}

static Texture *texture_items(Parse *p, const Texture *base, TextureStack *layered, const PTok *kw);

/* texture_list = [ "texture" texture_body { [","] "texture" texture_body } ] ;
 * Up to count textures, entries 0 .. count-1; the ones left out are the
 * default texture. */
static void parse_texture_list(Parse *p, Texture *tx, int count)
{
	TexMapEntry *e = arena_alloc(&p->scene->arena, (size_t)count * sizeof *e);
	for (int i = 0; i < count; i++)
		e[i] = (TexMapEntry){i, NULL};
	int i = 0;
	for (; i < count && parse_take_kw(p, KW_TEXTURE); i++) {
		TextureStack *ts = arena_alloc(&p->scene->arena, sizeof *ts);
		parse_texture(p, NULL, ts);
		e[i].tex = ts;
		parse_optional_comma(p);
	}
	for (; i < count; i++)
		e[i].tex = default_stack(p);
	tx->tmap = e;
	tx->ntmap = count;
	tx->pattern->frequency = 0;
}

/* texture_map = "texture_map" "{" ( IDENT | { "[" float [","] texture_items "]" } ) "}" ;
 * (for `average` the value may be left out and is 1) */
MapList *parse_texture_map_list(Parse *p, bool average)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	MapList *m = arena_alloc(&p->scene->arena, sizeof *m);
	Value *id = parse_leading_ident(p, VAL_TEXTURE_MAP, "a texture_map identifier or '['");
	if (id) {
		*m = *(MapList *)id->ptr;
		parse_close_block(p, &kw);
		return m;
	}
	TexMapEntry *e = arena_alloc(&p->scene->arena, 256 * sizeof *e);
	int n = 0;
	double v;
	while (parse_map_entry(p, &kw, n, average, "texture_map", &v)) {
		TextureStack *ts = arena_alloc(&p->scene->arena, sizeof *ts);
		texture_items(p, NULL, ts, &kw);
		e[n++] = (TexMapEntry){(double)(float)v, ts};
		parse_expect_punct(p, ']', "to close a texture_map entry");
	}
	m->e = e;
	m->n = n;
	return m;
}

static void parse_texture_map(Parse *p, Texture *tx)
{
	MapList *m = parse_texture_map_list(p, tx->pattern->kind == PAT_AVERAGE);
	tx->tmap = m->e;
	tx->ntmap = m->n;
}

/* material_map = "material_map" "{" image_file { map_modifier }
 *         "texture" texture_body { "texture" texture_body } "}" ;
 * The texture the image's palette index (or red times 255) picks, as a
 * patterned texture whose entries sit at 0, 1, 2, ... */
static Texture *parse_material_map(Parse *p, const PTok *k)
{
	Texture *tx = arena_alloc(&p->scene->arena, sizeof *tx);
	tx->pattern = scene_new_pigment(p->scene);
	Pigment *pg = tx->pattern;
	parse_set_pattern_kind(pg, PAT_MATERIAL_MAP);
	pg->frequency = 0;
	parse_open_block(p, k);
	parse_material_image(p, pg, k);
	TexMapEntry *e = arena_alloc(&p->scene->arena, 256 * sizeof *e);
	int n = 0;
	while (parse_at_kw(p, KW_TEXTURE)) {
		PTok t = tok_next(p);
		if (n >= 256)
			diag_error(t.t.loc, "a material_map has at most 256 textures");
		TextureStack *ts = arena_alloc(&p->scene->arena, sizeof *ts);
		parse_texture(p, NULL, ts);
		e[n] = (TexMapEntry){n, ts};
		n++;
	}
	if (n == 0)
		parse_expected(p, tok_peek(p), "a texture in the material_map");
	parse_close_block(p, k);
	tx->tmap = e;
	tx->ntmap = n;
	((ImageMap *)pg->image)->nmats = n;
	return tx;
}

/* patterned_texture = texture_pattern { pigment_modifier | texture_map } ;
 * texture_pattern = pattern | "checker" texture_list | "hexagon" texture_list
 *         | "brick" texture_list | "square" texture_list | "triangular" texture_list
 *         | "cubic" texture_list ;
 * (colour_map, pigment_map and image_map are errors here; a pattern other
 * than a list needs a texture_map) */
static Texture *parse_patterned_texture(Parse *p, const PTok *k, const PTok *kw)
{
	Texture *tx = arena_alloc(&p->scene->arena, sizeof *tx);
	tx->pattern = scene_new_pigment(p->scene);
	Pigment *pg = tx->pattern;
	int count = 0;
	switch (k->t.code) {
	case KW_CHECKER: count = 2; parse_set_pattern_kind(pg, PAT_CHECKER); break;
	case KW_HEXAGON: count = 3; parse_set_pattern_kind(pg, PAT_HEXAGON); break;
	case KW_SQUARE: count = 4; parse_set_pattern_kind(pg, PAT_SQUARE); break;
	case KW_TRIANGULAR: count = 6; parse_set_pattern_kind(pg, PAT_TRIANGULAR); break;
	case KW_CUBIC: count = 6; parse_set_pattern_kind(pg, PAT_CUBIC); break;
	case KW_BRICK:
		pg->brick_size = v3(8, 3, 4.5);
		pg->mortar = 0.5;
		count = 2;
		parse_set_pattern_kind(pg, PAT_BRICK);
		break;
	case KW_IMAGE_MAP:
		diag_error(k->t.loc, "`image_map` can only be used in a pigment");
	case KW_OBJECT: {
		PTok ob = parse_object_pattern(p, pg, k);
		parse_texture_list(p, tx, 2);
		parse_close_block(p, &ob);
		count = 2;
		break;
	}
	default:
		if (!parse_pattern_keyword(p, pg, k))
			parse_block_error(p, kw, k);
	}
	p->uses_noise = true;
	if (count && !tx->tmap)
		parse_texture_list(p, tx, count);
	for (;;) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			pigment_transform(p->scene, tx->pattern, &xf);
			continue;
		}
		if (parse_at_punct(p, '}') || parse_at_punct(p, ']'))
			break;
		PTok m = tok_next(p);
		if (m.t.kind != TK_KEYWORD)
			parse_block_error(p, kw, &m);
		if (m.t.code == KW_TEXTURE_MAP) {
			if (count)
				diag_error(m.t.loc, "a texture_map cannot be used with this pattern");
			parse_texture_map(p, tx);
			continue;
		}
		if (m.t.code == KW_COLOR_MAP || m.t.code == KW_COLOUR_MAP || m.t.code == KW_PIGMENT_MAP ||
		    m.t.code == KW_NORMAL_MAP || m.t.code == KW_SLOPE_MAP)
			diag_error(m.t.loc, "`%s` cannot be used in a patterned texture", kw_name(m.t.code));
		if (!parse_pattern_modifier(p, pg, &m))
			parse_block_error(p, kw, &m);
	}
	parse_pattern_end(p, pg);
	if (!tx->tmap)
		diag_error(k->t.loc, "a patterned texture needs a texture_map");
	return tx;
}

/* tiles = "tiles" "{" { "texture" texture_body } "tile2" { "texture" texture_body } "}" ;
 * The old checker of two (possibly layered) textures: POV-Ray's Parse_Tiles
 * makes it a checker texture whose entry 1 is the first tile. */
static Texture *parse_tiles(Parse *p, const PTok *k)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	Texture *tx = arena_alloc(&p->scene->arena, sizeof *tx);
	tx->pattern = scene_new_pigment(p->scene);
	parse_set_pattern_kind(tx->pattern, PAT_CHECKER);
	tx->pattern->frequency = 0;
	TextureStack *tile[2];
	for (int i = 0; i < 2; i++)
		tile[i] = arena_alloc(&p->scene->arena, sizeof *tile[i]);
	while (parse_take_kw(p, KW_TEXTURE))
		parse_texture(p, NULL, tile[1]);
	PTok t2 = tok_next(p);
	if (t2.t.kind != TK_KEYWORD || t2.t.code != KW_TILE2)
		parse_expected(p, &t2, "`tile2`");
	while (parse_take_kw(p, KW_TEXTURE))
		parse_texture(p, NULL, tile[0]);
	parse_close_block(p, &kw);
	if (!tile[1]->nlayers)
		diag_error(k->t.loc, "first texture missing from tiles");
	if (!tile[0]->nlayers)
		diag_error(k->t.loc, "second texture missing from tiles (a texture after tile2; "
		           "POV-Ray crashes without one)");
	TexMapEntry *e = arena_alloc(&p->scene->arena, 2 * sizeof *e);
	e[0] = (TexMapEntry){0, tile[0]};
	e[1] = (TexMapEntry){1, tile[1]};
	tx->tmap = e;
	tx->ntmap = 2;
	p->uses_noise = true;
	return tx;
}

/* uv_texture = "uv_mapping" texture_items ;
 * The rest of the block is a texture of its own, shaded at the hit's uv
 * (POV-Ray's UV_MAP_PATTERN texture): a patterned texture whose one entry
 * it is. */
static Texture *parse_uv_texture(Parse *p, const PTok *kw)
{
	Texture *tx = arena_alloc(&p->scene->arena, sizeof *tx);
	tx->pattern = scene_new_pigment(p->scene);
	parse_set_pattern_kind(tx->pattern, PAT_UV);
	TextureStack *ts = arena_alloc(&p->scene->arena, sizeof *ts);
	texture_items(p, NULL, ts, kw);
	TexMapEntry *e = arena_alloc(&p->scene->arena, sizeof *e);
	*e = (TexMapEntry){0, ts};
	tx->tmap = e;
	tx->ntmap = 1;
	p->scene->settings.uses_uv = true;
	return tx;
}

/* ---- POV-Ray 1's texture ----
 * Below #version 3.0 POV-Ray reads a texture its old way (Parse_Vers1_Texture):
 * finish, pigment and normal items may stand in the texture itself, outside
 * their blocks, a bare float there is the finish's crand, and colour
 * identifiers and colours make the pigment plain. Each item changes the
 * layer's own copy of its pigment, normal or finish. */

static bool old_texture(const Parse *p)
{
	return p->lang_version < 3.0 - 1e-9;
}

/* What the loose items of one texture have made their own. */
typedef struct {
	Texture **txp;                 /* the layer, once changed (else NULL) */
	const Texture *shared;         /* what it was copied from */
	Finish *fin;                   /* the layer's finish, once ours */
	Pigment *pg;                   /* its pigment */
	Normal *nm;                    /* its normal */
} OldTex;

static Texture *old_layer(Parse *p, OldTex *o)
{
	if (!*o->txp)
		*o->txp = parse_texture_copy(p, o->shared);
	return *o->txp;
}

/* The layer's finish, pigment and normal to be changed: copies, made the
 * layer's own the first time (and again after a block replaced them). */
static Finish *old_finish(Parse *p, OldTex *o)
{
	Texture *tx = old_layer(p, o);
	if (!o->fin || tx->finish != o->fin) {
		const Finish *from = tx->finish ? tx->finish : p->scene->default_texture->finish;
		o->fin = tx->finish = arena_dup(&p->scene->arena, from, sizeof *from);
	}
	return o->fin;
}

static Pigment *old_pigment(Parse *p, OldTex *o)
{
	Texture *tx = old_layer(p, o);
	if (!o->pg || tx->pigment != o->pg) {
		const Pigment *from = tx->pigment ? tx->pigment : p->scene->default_texture->pigment;
		o->pg = tx->pigment = parse_pigment_copy(p, from);
	}
	return o->pg;
}

/* POV-Ray's ADD_TNORMAL: the layer's normal, else a copy of #default's,
 * else a new one. */
static Normal *old_normal(Parse *p, OldTex *o)
{
	Texture *tx = old_layer(p, o);
	if (!o->nm || tx->normal != o->nm) {
		const Normal *from = tx->normal ? tx->normal : p->scene->default_texture->normal;
		o->nm = tx->normal = from ? parse_normal_copy(p, from) : parse_new_normal(p);
	}
	return o->nm;
}

/* POV-Ray's warning below version 1.5 for an item outside its block. */
static void old_warn(const Parse *p, const PTok *k, const char *block)
{
	if (p->lang_version < 1.5 - 1e-9)
		diag_warning(k->t.loc, "found '%s' that should be in '%s' statement", kw_name(k->t.code), block);
}

/* A bare float: the crand, with POV-Ray's warning above version 1.5. */
static void old_crand(Parse *p, OldTex *o)
{
	SrcLoc at = tok_peek(p)->t.loc;
	double c = expr_float(p);
	old_finish(p, o)->crand = c;
	if (p->lang_version > 1.5 + 1e-9)
		diag_warning(at, "should use crand keyword in finish statement");
}

/* A colour (keyword or identifier): the pigment becomes that plain colour. */
static void old_colour(Parse *p, OldTex *o)
{
	const PTok *t = tok_peek(p);
	if (t->t.kind == TK_KEYWORD)
		old_warn(p, t, "pigment");
	Colour c = expr_colour(p);
	Pigment *pg = old_pigment(p, o);
	pg->kind = PAT_SOLID;
	pg->colour = c;
}

static bool old_pigment_word(int code)
{
	switch (code) {
	case KW_AGATE: case KW_BOZO: case KW_GRANITE: case KW_LEOPARD: case KW_MARBLE: case KW_MANDEL:
	case KW_ONION: case KW_SPOTTED: case KW_WOOD: case KW_GRADIENT: case KW_CHECKER: case KW_HEXAGON:
	case KW_SQUARE: case KW_TRIANGULAR: case KW_IMAGE_MAP: case KW_COLOR_MAP: case KW_COLOUR_MAP:
	case KW_QUICK_COLOR: case KW_QUICK_COLOUR:
		return true;
	}
	return false;
}

/* old_texture_item = "ambient" float | "brilliance" float | "diffuse" float
 *         | "reflection" float | "phong" float | "phong_size" float | "specular" float
 *         | "roughness" float | "metallic" | "crand" float | "ior" float | "refraction" float
 *         | old_pigment_item | old_normal_item ;
 * old_pigment_item = ( "agate" | "bozo" | "granite" | "leopard" | "marble" | "onion"
 *         | "spotted" | "wood" ) | "mandel" float | "gradient" vector
 *         | ( "checker" | "hexagon" | "square" | "triangular" ) { colour } | image_map
 *         | ( "turbulence" vector | "octaves" float | "omega" float | "lambda" float )
 *         | colour_map | "quick_color" colour ;
 * old_normal_item = ( "bumps" | "dents" | "ripples" | "waves" | "wrinkles" ) float
 *         | bump_map | "frequency" float | "phase" float ;
 * One item of POV-Ray 1's texture (k just read): true if it was one, and
 * its value set in the layer. Below version 1.5 POV-Ray warns that it
 * belongs in a block. */
static bool old_texture_item(Parse *p, OldTex *o, const PTok *k)
{
	int code = k->t.code;
	if (old_pigment_word(code)) {
		old_warn(p, k, "pigment");
		return parse_old_pigment_item(p, old_pigment(p, o), k);
	}
	/* (no warning for these: they were pigment modifiers there too) */
	if (code == KW_TURBULENCE || code == KW_OCTAVES || code == KW_OMEGA || code == KW_LAMBDA)
		return parse_old_pigment_item(p, old_pigment(p, o), k);
	switch (code) {
	case KW_BUMPS: case KW_DENTS: case KW_RIPPLES: case KW_WAVES: case KW_WRINKLES: case KW_BUMP_MAP:
	case KW_FREQUENCY: case KW_PHASE:
		old_warn(p, k, "normal");
		return parse_old_normal_item(p, old_normal(p, o), k);
	case KW_IOR:
	case KW_REFRACTION:
		old_warn(p, k, "interior");
		finish_interior_item(p, old_finish(p, o), k);
		return true;
	case KW_AMBIENT: case KW_BRILLIANCE: case KW_DIFFUSE: case KW_REFLECTION: case KW_PHONG:
	case KW_PHONG_SIZE: case KW_SPECULAR: case KW_ROUGHNESS: case KW_METALLIC: case KW_CRAND:
		break;
	default:
		return false;
	}
	old_warn(p, k, "finish");
	/* POV-Ray 1's items: plain floats, metallic without one */
	double v = code == KW_METALLIC ? 1 : expr_float(p);
	Finish *f = old_finish(p, o);
	switch (code) {
	case KW_AMBIENT: f->ambient = rgb(v, v, v); break;
	case KW_BRILLIANCE: f->brilliance = v; break;
	case KW_DIFFUSE: f->diffuse = v; break;
	case KW_REFLECTION:
		f->refl_min = f->refl_max = rgb(v, v, v);
		f->refl_falloff = 1;
		break;
	case KW_PHONG: f->phong = v; break;
	case KW_PHONG_SIZE: f->phong_size = v; break;
	case KW_SPECULAR: f->specular = v; break;
	case KW_ROUGHNESS:
		if (v == 0)
			diag_warning(k->t.loc, "zero roughness used");
		else
			f->roughness_exp = 1 / v;
		break;
	case KW_METALLIC: f->metallic = 1; break;
	default: f->crand = v; break;
	}
	return true;
}

/* texture = "texture" texture_body ;
 * texture_body = "{" texture_items "}" ; */
Texture *parse_texture(Parse *p, const Texture *base, TextureStack *layered)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	Texture *t = texture_items(p, base, layered, &kw);
	parse_close_block(p, &kw);
	return t;
}

/* texture_items = [ IDENT ] { IDENT } { "pigment" pigment_body | "normal" normal_body
 *         | "finish" finish_body | "no_bump_scale" [bool] | transform_item
 *         | old_texture_item | colour | float }
 *         | ( patterned_texture | tiles | material_map ) { transform_item } | uv_texture ;
 * The first identifier is a texture's; those after it (or first) a
 * pigment's, a normal's or a finish's, which replace the layer's own, as
 * POV-Ray allows over a plain texture ("texture { PIGMENT_ID }"). The
 * old items, colours and floats are POV-Ray 1's, below #version 3.0.
 * The parsed layer goes on top of *layered (a layered identifier pushes
 * all of its layers). */
static Texture *texture_items(Parse *p, const Texture *base, TextureStack *layered, const PTok *kwp)
{
	PTok kw = *kwp;
	/* shared until an item changes it; then tx is our copy */
	const Texture *shared = base ? base : p->scene->default_texture;
	Texture *tx = NULL;
	TextureStack ident_layers = {0};
	ValKind ik = expr_ident_kind(p);
	Value *v = NULL;
	if (ik != VAL_PIGMENT && ik != VAL_NORMAL && ik != VAL_FINISH && !(old_texture(p) && ik == VAL_COLOUR))
		v = parse_leading_ident(p, VAL_TEXTURE, "a texture identifier or texture item");
	if (v) {
		const TextureStack *src = v->ptr;
		for (int i = src->nlayers - 1; i >= 1; i--)
			push_top(p, &ident_layers, src->layers[i]);
		shared = src->layers[0];
	}
	while (!shared->pattern && ((ik = expr_ident_kind(p)) == VAL_PIGMENT || ik == VAL_NORMAL ||
	                            ik == VAL_FINISH)) {
		PTok id = tok_next(p);
		void *what = parse_ident_value(p, &id, ik)->ptr;
		if (!tx)
			tx = parse_texture_copy(p, shared);
		if (ik == VAL_PIGMENT)
			tx->pigment = what;
		else if (ik == VAL_NORMAL)
			tx->normal = what;
		else
			tx->finish = what;
	}
	OldTex loose = {&tx, shared, NULL, NULL, NULL};
	for (;;) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			if (!tx)
				tx = parse_texture_copy(p, shared);
			transform_layer(p, tx, &xf);
			for (int i = 0; i < ident_layers.nlayers; i++) {
				ident_layers.layers[i] = parse_texture_copy(p, ident_layers.layers[i]);
				transform_layer(p, ident_layers.layers[i], &xf);
			}
			continue;
		}
		if (parse_at_punct(p, ']'))
			break;
		bool old = old_texture(p) && !(shared->pattern || (tx && tx->pattern));
		if (old && parse_at_float(p)) {
			old_crand(p, &loose);
			continue;
		}
		if (old && expr_starts_colour(p)) {
			old_colour(p, &loose);
			continue;
		}
		PTok k;
		if (!parse_block_keyword(p, &kw, &k))
			break;
		if (old && old_texture_item(p, &loose, &k))
			continue;
		if ((shared->pattern || (tx && tx->pattern)) &&
		    (k.t.code == KW_PIGMENT || k.t.code == KW_NORMAL || k.t.code == KW_FINISH))
			parse_block_error(p, &kw, &k);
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
			if (k.t.code == KW_TILES && !tx && !v) {
				tx = parse_tiles(p, &k);
				break;
			}
			if (k.t.code == KW_MATERIAL_MAP && !tx && !v) {
				tx = parse_material_map(p, &k);
				break;
			}
			if (k.t.code == KW_UV_MAPPING && !tx && !v) {
				tx = parse_uv_texture(p, &kw);
				break;
			}
			if (is_pattern(k.t.code) && !tx && !v) {
				/* texture { gradient x texture_map {...} }, checker with
				 * two textures, ...: a patterned texture */
				tx = parse_patterned_texture(p, &k, &kw);
				break;
			}
			parse_block_error(p, &kw, &k);
		}
	}
	Texture *result = tx ? tx : (Texture *)shared;
	if (layered) {
		TextureStack mine = ident_layers;
		push_top(p, &mine, result);
		parse_check_layering(layered, &mine, kw.t.loc);
		for (int i = ident_layers.nlayers - 1; i >= 0; i--)
			push_top(p, layered, ident_layers.layers[i]);
		push_top(p, layered, result);
	}
	return result;
}

void parse_check_layering(const TextureStack *below, const TextureStack *above, SrcLoc at)
{
	if (!below->nlayers || !above->nlayers)
		return;
	if (below->layers[0]->pattern)
		diag_error(at, "cannot layer over a patterned texture");
	for (int i = 0; i < above->nlayers; i++)
		if (above->layers[i]->pattern)
			diag_error(at, "cannot layer a patterned texture over another texture");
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
				l[i] = parse_texture_copy(p, m->tex.layers[i]);
				transform_layer(p, l[i], &xf);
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
