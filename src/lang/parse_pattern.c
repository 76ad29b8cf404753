/* parse_pattern.c: pigments, their patterns, warps and maps.
 *
 * A pigment block starts from what it modifies (a declared pigment, the
 * texture's pigment or the scene default) and shares it until the first
 * item that changes something, which takes a shallow copy (pigments are
 * copy-on-write, see parse_texture.c). What a pigment points to, its warp
 * list and map, is never changed in place: a transform or warp makes a new
 * list (pigment_transform, pigment_add_warp), a map is replaced whole.
 *
 * The modifiers follow POV-Ray's Parse_Pattern: a transform or `warp {}`
 * goes in front of the warp list (it applies to everything written before
 * it), while the pigment's own `turbulence`, `octaves`, `omega` and
 * `lambda` set one classic turbulence kept at the end of the list, so it
 * acts in pattern space wherever it is written. List patterns (checker,
 * hexagon, brick, square, triangular, cubic) keep their colours or
 * pigments as map entries 0, 1, 2, ... as POV-Ray's blend lists do.
 */
#include "lang/parse_api.h"
#include "lang/func_compile.h"
#include "appearance/pavement.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_MAP 256

/* POV-Ray keeps these in single precision (SNGL): frequency, phase,
 * poly_wave's exponent, map values, omega, lambda, mortar, agate_turb,
 * control0/1 and repeat's width. Rounding them here as it does keeps the
 * sharp steps of a map where POV-Ray has them. */
static double sngl(double v)
{
	return (double)(float)v;
}

static const Pigment *pigment_items(Parse *p, const Pigment *base, const PTok *kw);

static PTok block_kw(Parse *p)
{
	PTok kw = {*p->prev, NULL};
	return kw;
}

Pigment *parse_pigment_copy(Parse *p, const Pigment *src)
{
	return arena_dup(&p->scene->arena, src, sizeof *src);
}

static Pigment *solid(Parse *p, Colour c)
{
	Pigment *pg = scene_new_pigment(p->scene);
	pg->kind = PAT_SOLID;
	pg->colour = c;
	return pg;
}

/* The df3 file `name` (found as dir_find_file finds it), read whole. */
static const DensityFile *load_df3(Parse *p, const char *name, SrcLoc at)
{
	FILE *f = fopen(dir_find_file(p, name), "rb");
	if (!f)
		diag_error(at, "cannot open density_file '%s': %s", name, strerror(errno));
	unsigned char h[6];
	long len = -1;
	if (fread(h, 1, 6, f) == 6 && fseek(f, 0, SEEK_END) == 0)
		len = ftell(f) - 6;
	int sx = h[0] << 8 | h[1], sy = h[2] << 8 | h[3], sz = h[4] << 8 | h[5];
	long cells = (long)sx * sy * sz;
	int bytes = len < 0 ? 0 : cells * 4 == len ? 4 : cells * 2 == len ? 2 : cells == len ? 1 : 0;
	if (!bytes) {
		fclose(f);
		diag_error(at, "density_file '%s' is not a df3 file (its size does not match %dx%dx%d "
		           "samples of 1, 2 or 4 bytes)", name, sx, sy, sz);
	}
	unsigned char *data = arena_alloc(&p->scene->arena, (size_t)len + 1);
	if (fseek(f, 6, SEEK_SET) != 0 || fread(data, 1, (size_t)len, f) != (size_t)len) {
		fclose(f);
		diag_error(at, "cannot read density_file '%s'", name);
	}
	fclose(f);
	DensityFile *d = arena_alloc(&p->scene->arena, sizeof *d);
	d->sx = sx;
	d->sy = sy;
	d->sz = sz;
	d->bytes = bytes;
	d->data = data;
	return d;
}

/* density_file = "density_file" "df3" string_expr ; (then the block's modifiers,
 * "interpolate" float among them) */
static void parse_density_file(Parse *p, Pigment *pg)
{
	PTok t = tok_next(p);
	if (t.t.kind != TK_KEYWORD || t.t.code != KW_DF3)
		parse_expected(p, &t, "`df3` after density_file");
	SrcLoc at = tok_peek(p)->t.loc;
	char *name = expr_string(p);
	pg->df3 = load_df3(p, name, at);
	pg->df3_interpolate = 0;     /* `interpolate` is a modifier: parse_pattern_modifier */
}

/* colour_map = ( "color_map" | "colour_map" ) "{" ( IDENT | { map_entry } ) "}" ;
 * map_entry = "[" float [","] ( colour | float colour [","] colour ) "]" ; */
ColourMap *parse_colour_map(Parse *p)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	ColourMap *m = arena_alloc(&p->scene->arena, sizeof *m);
	Value *v = parse_leading_ident(p, VAL_COLOUR_MAP, "a colour_map identifier or '['");
	if (v) {
		*m = *(ColourMap *)v->ptr;
		parse_close_block(p, &kw);
		return m;
	}
	int cap = 16;
	m->e = arena_alloc(&p->scene->arena, (size_t)cap * sizeof *m->e);
	while (parse_at_punct(p, '[')) {
		PTok open = tok_next(p);
		if (m->n + 2 > MAX_MAP)
			diag_error(open.t.loc, "a colour_map has at most 256 entries");
		if (m->n + 2 > cap) {
			MapEntry *ne = arena_alloc(&p->scene->arena, (size_t)cap * 2 * sizeof *ne);
			memcpy(ne, m->e, (size_t)m->n * sizeof *ne);
			m->e = ne;
			cap *= 2;
		}
		double v1 = expr_float(p);
		parse_optional_comma(p);
		if (tok_peek(p)->t.kind == TK_NUMBER) {
			/* the old two-value form: [v1, v2 colour c1 colour c2] */
			double v2 = expr_float(p);
			Colour c1 = expr_colour(p);
			parse_optional_comma(p);
			Colour c2 = expr_colour(p);
			m->e[m->n++] = (MapEntry){sngl(v1), c1, NULL};
			m->e[m->n++] = (MapEntry){sngl(v2), c2, NULL};
		} else {
			Colour c = expr_colour(p);
			m->e[m->n++] = (MapEntry){sngl(v1), c, NULL};
		}
		parse_expect_punct(p, ']', "to close a colour_map entry");
	}
	parse_close_block(p, &kw);
	if (m->n == 0)
		diag_error(kw.t.loc, "a colour_map needs at least one entry");
	return m;
}

/* The frame every map block but colour_map shares: at '[' the next entry
 * is opened, its value read into *v (left out, where `value_optional`
 * allows, it is 1) and true returned, with "at most 256 entries" checked
 * against the n entries read so far; at anything else the block is closed
 * (parse_close_block), "needs at least one entry" if n is 0, and false
 * returned. The caller reads the entry's body and its ']'. */
bool parse_map_entry(Parse *p, const PTok *kw, int n, bool value_optional, const char *what, double *v)
{
	if (!parse_at_punct(p, '[')) {
		parse_close_block(p, kw);
		if (n == 0)
			diag_error(kw->t.loc, "a %s needs at least one entry", what);
		return false;
	}
	PTok open = tok_next(p);
	if (n >= MAX_MAP)
		diag_error(open.t.loc, "a %s has at most %d entries", what, MAX_MAP);
	*v = 1.0;
	if (!value_optional || parse_at_float(p)) {
		*v = expr_float(p);
		parse_optional_comma(p);
	}
	return true;
}

/* pigment_map = ( "pigment_map" | "density_map" ) "{" ( IDENT | { "[" float [","] pigment_body "]" } )
 *     "}" ;
 * (for `average` the value may be left out and is 1) */
ColourMap *parse_pigment_map(Parse *p, bool average)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	ColourMap *m = arena_alloc(&p->scene->arena, sizeof *m);
	Value *id = parse_leading_ident(p, VAL_PIGMENT_MAP, "a pigment_map identifier or '['");
	if (id) {
		*m = *(ColourMap *)id->ptr;
		parse_close_block(p, &kw);
		return m;
	}
	MapEntry *e = arena_alloc(&p->scene->arena, MAX_MAP * sizeof *e);
	int n = 0;
	double v;
	while (parse_map_entry(p, &kw, n, average, "pigment_map", &v)) {
		e[n++] = (MapEntry){sngl(v), {0, 0, 0, 0, 0}, pigment_items(p, NULL, &kw)};
		parse_expect_punct(p, ']', "to close a pigment_map entry");
	}
	m->e = e;
	m->n = n;
	return m;
}

static bool starts_list_item(Parse *p)
{
	const PTok *t = tok_peek(p);
	if (expr_starts_colour(p) || t->t.kind == TK_NUMBER)
		return true;
	if (t->t.kind == TK_KEYWORD && t->t.code == KW_PIGMENT)
		return true;
	if (t->t.kind == TK_PUNCT && (t->t.code == '<' || t->t.code == '(' || t->t.code == '-'))
		return true;
	ValKind k = expr_ident_kind(p);
	return k == VAL_COLOUR || k == VAL_VECTOR || k == VAL_FLOAT;
}

/* list = [ list_item { [","] list_item } ] ;
 * list_item = colour | "pigment" pigment_body ;
 * Up to n items, taken as map entries 0 .. n-1; the ones left out keep the
 * pattern's default colours. */
static void parse_list(Parse *p, Pigment *pg, int n, const MapEntry *defaults)
{
	MapEntry *e = arena_alloc(&p->scene->arena, (size_t)n * sizeof *e);
	for (int i = 0; i < n; i++)
		e[i] = (MapEntry){i, defaults[i].colour, NULL};
	/* as POV-Ray's Parse_Blend_List: the first item decides whether the
	 * list holds pigments or colours, and the list ends at the first item
	 * of the other kind */
	bool pigments = parse_at_kw(p, KW_PIGMENT);
	for (int i = 0; i < n && starts_list_item(p) && parse_at_kw(p, KW_PIGMENT) == pigments; i++) {
		if (parse_take_kw(p, KW_PIGMENT))
			e[i].pigment = parse_pigment(p, NULL);
		else
			e[i].colour = expr_colour(p);
		if (i + 1 < n)
			parse_optional_comma(p);
	}
	pg->map = e;
	pg->nmap = n;
	pg->nsub = n;
	pg->frequency = 0;
}

#define C(r, g, b) {0, {r, g, b, 0, 0}, NULL}
static const MapEntry checker_def[] = {C(0, 0, 1), C(0, 1, 0)};
static const MapEntry hexagon_def[] = {C(0, 0, 1), C(0, 1, 0), C(1, 0, 0)};
static const MapEntry brick_def[] = {C(0.5, 0.5, 0.5), C(0.6, 0.15, 0.15)};
static const MapEntry six_def[] = {C(1, 0, 0), C(0, 1, 0), C(0, 0, 1), C(1, 1, 0), C(0, 1, 1), C(1, 0, 1)};
#undef C

static void set_turb_vec(Vec3 *dst, Parse *p)
{
	*dst = expr_vector(p);
}

static int parse_octaves(Parse *p)
{
	int o = expr_to_int(expr_float(p));
	return o < 1 ? 1 : o > 10 ? 10 : o;
}

static Vec3 unit_vector(Parse *p, const PTok *k)
{
	Vec3 v = expr_vector(p);
	if (v3len(v) == 0)
		diag_error(k->t.loc, "`%.*s` needs a nonzero vector", k->t.len, k->t.text);
	return v3norm(v);
}

/* warp = "warp" "{" warp_body "}" ;
 * warp_body = "turbulence" vector { "octaves" float | "omega" float | "lambda" float }
 *           | "repeat" vector { "offset" vector | "flip" vector }
 *           | "black_hole" vector [","] float { "strength" float | "falloff" float
 *             | "inverse" | "repeat" vector | "turbulence" vector }
 *           | ( "cylindrical" | "spherical" | "toroidal" ) { "orientation" vector
 *             | "dist_exp" float | "major_radius" float }
 *           | "planar" [ vector [","] float ] ; */
static void parse_warp(Parse *p, Pigment *pg)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	Warp w = {.octaves = 6, .omega = 0.5, .lambda = 2, .flip = {1, 1, 1},
	          .orientation = {0, 0, 1}, .radius = 1, .strength = 1, .falloff = 2,
	          .major_radius = 1};
	PTok k = tok_next(p);
	if (k.t.kind != TK_KEYWORD)
		parse_expected(p, &k, "a warp type");
	switch (k.t.code) {
	case KW_TURBULENCE:
		w.kind = WARP_TURB;
		set_turb_vec(&w.turb, p);
		for (;;) {
			if (parse_take_kw(p, KW_OCTAVES)) w.octaves = parse_octaves(p);
			else if (parse_take_kw(p, KW_OMEGA)) w.omega = sngl(expr_float(p));
			else if (parse_take_kw(p, KW_LAMBDA)) w.lambda = sngl(expr_float(p));
			else break;
		}
		break;
	case KW_REPEAT: {
		w.kind = WARP_REPEAT;
		Vec3 v = expr_vector(p);
		int n = (v.x != 0) + (v.y != 0) + (v.z != 0);
		if (n == 0)
			diag_error(k.t.loc, "no axis given in repeat");
		if (n > 1)
			diag_error(k.t.loc, "repeat goes along one axis only");
		w.axis = v.x != 0 ? 0 : v.y != 0 ? 1 : 2;
		w.width = sngl(v.x != 0 ? v.x : v.y != 0 ? v.y : v.z);
		for (;;) {
			if (parse_take_kw(p, KW_OFFSET)) {
				w.offset = expr_vector(p);
			} else if (parse_take_kw(p, KW_FLIP)) {
				Vec3 f = expr_vector(p);
				w.flip = v3(f.x != 0 ? -1 : 1, f.y != 0 ? -1 : 1, f.z != 0 ? -1 : 1);
			} else {
				break;
			}
		}
		break;
	}
	case KW_BLACK_HOLE:
		w.kind = WARP_BLACK_HOLE;
		w.centre = expr_vector(p);
		w.radius = parse_comma_float(p);
		for (;;) {
			if (parse_take_kw(p, KW_STRENGTH)) w.strength = expr_float(p);
			else if (parse_take_kw(p, KW_FALLOFF)) w.falloff = expr_float(p);
			else if (parse_take_kw(p, KW_INVERSE)) w.inverse = true;
			else if (parse_take_kw(p, KW_REPEAT)) { w.repeat_vec = expr_vector(p); w.bh_repeat = true; }
			else if (parse_take_kw(p, KW_TURBULENCE)) { w.uncertainty = expr_vector(p); w.uncertain = true; }
			else break;
		}
		if (w.bh_repeat) {
			/* POV-Ray's Check_BH_Parameters, once all is read */
			double *c[3] = {&w.centre.x, &w.centre.y, &w.centre.z};
			double *r[3] = {&w.repeat_vec.x, &w.repeat_vec.y, &w.repeat_vec.z};
			double u[3] = {w.uncertainty.x, w.uncertainty.y, w.uncertainty.z};
			for (int i = 0; i < 3; i++) {
				if (*r[i] <= 0)
					continue;
				if (*c[i] < w.radius)
					*c[i] = w.radius;
				if (*r[i] < *c[i] + w.radius + u[i])
					*r[i] = *c[i] + w.radius + u[i];
				if (*r[i] < 1e-10)
					*r[i] = 0;
			}
		}
		break;
	case KW_CYLINDRICAL:
	case KW_SPHERICAL:
	case KW_TOROIDAL:
		w.kind = k.t.code == KW_CYLINDRICAL ? WARP_CYLINDRICAL
		       : k.t.code == KW_SPHERICAL ? WARP_SPHERICAL : WARP_TOROIDAL;
		for (;;) {
			PTok at = *tok_peek(p);
			if (parse_take_kw(p, KW_ORIENTATION)) w.orientation = unit_vector(p, &at);
			else if (parse_take_kw(p, KW_DIST_EXP)) w.dist_exp = expr_float(p);
			else if (w.kind == WARP_TOROIDAL && parse_take_kw(p, KW_MAJOR_RADIUS))
				w.major_radius = expr_float(p);
			else break;
		}
		break;
	case KW_PLANAR:
		w.kind = WARP_PLANAR;
		if (!parse_at_punct(p, '}')) {
			w.orientation = unit_vector(p, &k);
			w.plane_offset = parse_comma_float(p);
		}
		break;
	case KW_CUBIC:
		diag_error(k.t.loc, "`warp { cubic }` is not supported yet");
	default:
		parse_expected(p, &k, "a warp type");
	}
	parse_close_block(p, &kw);
	pigment_add_warp(p->scene, pg, &w);
}

void parse_set_pattern_kind(Pigment *pg, PatternKind k)
{
	/* a list pattern's entries are not a map for the next pattern */
	if (pg->nsub) {
		pg->map = NULL;
		pg->nmap = 0;
		pg->nsub = 0;
		pg->frequency = 1;
	}
	pg->kind = k;
}

static bool is_list(PatternKind k)
{
	return k == PAT_CHECKER || k == PAT_HEXAGON || k == PAT_BRICK || k == PAT_SQUARE ||
	       k == PAT_TRIANGULAR || k == PAT_CUBIC || k == PAT_OBJECT;
}

/* Does a pigment of this kind need the noise tables? The list patterns
 * and gradient use none. */
static bool kind_uses_noise(PatternKind k)
{
	return k != PAT_CHECKER && k != PAT_HEXAGON && k != PAT_BRICK && k != PAT_SQUARE &&
	       k != PAT_TRIANGULAR && k != PAT_CUBIC && k != PAT_GRADIENT;
}

static bool is_fractal(PatternKind k)
{
	return k == PAT_MANDEL || k == PAT_JULIA || k == PAT_MAGNET1M || k == PAT_MAGNET1J ||
	       k == PAT_MAGNET2M || k == PAT_MAGNET2J;
}

static void fractal_defaults(Pigment *pg)
{
	pg->interior_type = 0;
	pg->exterior_type = 1;
	pg->ifactor = pg->efactor = 1;
	pg->fractal_exponent = 2;
}

/* As POV-Ray's Parse_Pattern, uv_mapping is a pattern: the first item
 * (after an identifier) or none. */
static void uv_first(const PTok *k, bool first, const char *what)
{
	if (!first)
		diag_error(k->t.loc, "`uv_mapping` must be the first item of the %s (after an identifier)", what);
}

static void only_with(const PTok *k, bool ok, const char *what)
{
	if (!ok)
		diag_error(k->t.loc, "`%.*s` can only be used with %s", k->t.len, k->t.text, what);
}

/* object_pattern = "object" "{" bound_clip list "}" ;  (in a pigment)
 * The pattern is 1 inside the one object (which may be textured), 0
 * outside; the caller reads the list its context takes (colours or
 * pigments, normals, textures) and closes the block it returns. */
PTok parse_object_pattern(Parse *p, Pigment *pg, const PTok *k)
{
	parse_set_pattern_kind(pg, PAT_OBJECT);
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	Object **objs;
	if (parse_bound_clip(p, &objs, false) != 1)
		diag_error(k->t.loc, "an object pattern takes exactly one object");
	pg->object = objs[0];
	pg->frequency = 0;
	return kw;
}

/* One direction of slope's block and its optional low and high ends,
 * kept as the low end and the range (POV-Ray's Slope_Mod): equal nonzero
 * ends are a zero range, ignored with a warning. */
static void slope_range(Parse *p, Vec3 *v, double *lo, double *range, const char *what)
{
	SrcLoc at = tok_peek(p)->t.loc;
	*v = expr_vector(p);
	parse_optional_comma(p);
	*lo = parse_at_float(p) ? expr_float(p) : 0;
	parse_optional_comma(p);
	double hi = parse_at_float(p) ? expr_float(p) : 0;
	if (hi != 0 && hi == *lo) {
		diag_warning(at, "zero %s range, ignoring", what);
		*lo = hi = 0;
	}
	*range = hi - *lo;
}

/* slope_pattern = "slope" ( vector | "{" [ "point_at" ] vector [","] [ float ] [","] [ float ]
 *                 [ "altitude" vector [","] [ float ] [","] [ float ] ] "}" ) ;
 * The directions are normalised and weighted by their lengths. */
static void parse_slope(Parse *p, Pigment *pg, const PTok *k)
{
	parse_set_pattern_kind(pg, PAT_SLOPE);
	SlopeSpec *s = arena_alloc(&p->scene->arena, sizeof *s);
	*s = (SlopeSpec){0};
	if (parse_at_punct(p, '{')) {
		PTok kw = block_kw(p);
		parse_open_block(p, &kw);
		s->point_at = parse_take_kw(p, KW_POINT_AT);
		slope_range(p, &s->dir, &s->lo, &s->range, "slope");
		if (parse_at_kw(p, KW_ALTITUDE)) {
			PTok a = tok_next(p);
			if (s->point_at)
				diag_error(a.t.loc, "`altitude` cannot be used with `point_at` in a slope pattern");
			slope_range(p, &s->alt, &s->alt_lo, &s->alt_range, "gradient");
		}
		parse_close_block(p, &kw);
	} else {
		s->dir = expr_vector(p);
	}
	if (s->point_at) {
		s->dir_len = 1;
	} else {
		double dl = v3len(s->dir), al = v3len(s->alt);
		if (dl + al == 0)
			diag_error(k->t.loc, "zero length for both slope and gradient");
		if (dl != 0)
			s->dir = v3norm(s->dir);
		if (al != 0)
			s->alt = v3norm(s->alt);
		s->dir_len = dl / (dl + al);
		s->alt_len = 1 - s->dir_len;
	}
	pg->slope = s;
}

/* A pattern keyword: true if k was one (its arguments are read). */
bool parse_pattern_keyword(Parse *p, Pigment *pg, const PTok *k)
{
	switch (k->t.code) {
	case KW_CHECKER: parse_set_pattern_kind(pg, PAT_CHECKER); parse_list(p, pg, 2, checker_def); return true;
	case KW_HEXAGON: parse_set_pattern_kind(pg, PAT_HEXAGON); parse_list(p, pg, 3, hexagon_def); return true;
	case KW_BRICK:
		if (pg->kind != PAT_BRICK) {
			pg->brick_size = v3(8, 3, 4.5);
			pg->mortar = 0.5;
		}
		parse_set_pattern_kind(pg, PAT_BRICK);
		parse_list(p, pg, 2, brick_def);
		return true;
	case KW_SQUARE: parse_set_pattern_kind(pg, PAT_SQUARE); parse_list(p, pg, 4, six_def); return true;
	case KW_TRIANGULAR: parse_set_pattern_kind(pg, PAT_TRIANGULAR); parse_list(p, pg, 6, six_def); return true;
	case KW_CUBIC: parse_set_pattern_kind(pg, PAT_CUBIC); parse_list(p, pg, 6, six_def); return true;
	case KW_GRADIENT: {
		parse_set_pattern_kind(pg, PAT_GRADIENT);
		Vec3 g = expr_vector(p);
		if (v3len(g) == 0)
			diag_error(k->t.loc, "gradient with a zero vector");
		pg->gradient = v3norm(g);
		return true;
	}
	case KW_AGATE:
		parse_set_pattern_kind(pg, PAT_AGATE);
		pigment_classic_turb(p->scene, pg);
		pg->agate_turb = 1;
		return true;
	case KW_BOZO: parse_set_pattern_kind(pg, PAT_BOZO); return true;
	case KW_SPOTTED: parse_set_pattern_kind(pg, PAT_SPOTTED); return true;
	case KW_BUMPS: parse_set_pattern_kind(pg, PAT_BUMPS); return true;
	case KW_DENTS: parse_set_pattern_kind(pg, PAT_DENTS); return true;
	case KW_GRANITE: parse_set_pattern_kind(pg, PAT_GRANITE); return true;
	case KW_LEOPARD: parse_set_pattern_kind(pg, PAT_LEOPARD); return true;
	case KW_ONION: parse_set_pattern_kind(pg, PAT_ONION); return true;
	case KW_RADIAL: parse_set_pattern_kind(pg, PAT_RADIAL); return true;
	case KW_CELLS: parse_set_pattern_kind(pg, PAT_CELLS); return true;
	case KW_WAVES: parse_set_pattern_kind(pg, PAT_WAVES); return true;
	case KW_RIPPLES: parse_set_pattern_kind(pg, PAT_RIPPLES); return true;
	case KW_WRINKLES: parse_set_pattern_kind(pg, PAT_WRINKLES); return true;
	case KW_PLANAR: parse_set_pattern_kind(pg, PAT_PLANAR); return true;
	case KW_BOXED: parse_set_pattern_kind(pg, PAT_BOXED); return true;
	case KW_SPHERICAL: parse_set_pattern_kind(pg, PAT_SPHERICAL); return true;
	case KW_CYLINDRICAL: parse_set_pattern_kind(pg, PAT_CYLINDRICAL); return true;
	case KW_AVERAGE: parse_set_pattern_kind(pg, PAT_AVERAGE); return true;
	case KW_IMAGE_MAP:
		parse_set_pattern_kind(pg, PAT_IMAGE_MAP);
		pg->frequency = 0;
		parse_image_map(p, pg);
		return true;
	case KW_IMAGE_PATTERN:
		parse_set_pattern_kind(pg, PAT_IMAGE_PATTERN);
		pg->frequency = 0;
		parse_image_pattern(p, pg);
		return true;
	case KW_MARBLE: parse_set_pattern_kind(pg, PAT_MARBLE); pg->wave = WAVE_TRIANGLE; return true;
	case KW_WOOD: parse_set_pattern_kind(pg, PAT_WOOD); pg->wave = WAVE_TRIANGLE; return true;
	case KW_SPIRAL1:
	case KW_SPIRAL2:
		parse_set_pattern_kind(pg, k->t.code == KW_SPIRAL1 ? PAT_SPIRAL1 : PAT_SPIRAL2);
		pg->arms = (short)expr_to_int(expr_float(p));
		pg->wave = WAVE_TRIANGLE;
		return true;
	case KW_QUILTED:
		parse_set_pattern_kind(pg, PAT_QUILTED);
		pg->control0 = pg->control1 = 1;
		pg->frequency = 0;
		return true;
	case KW_CRACKLE:
		parse_set_pattern_kind(pg, PAT_CRACKLE);
		pg->crackle_solid = false;
		pg->crackle_form = v3(-1, 1, 0);
		pg->crackle_metric = 2;
		pg->crackle_offset = 0;
		return true;
	case KW_MANDEL:
		parse_set_pattern_kind(pg, PAT_MANDEL);
		pg->iterations = expr_to_int(expr_float(p));
		fractal_defaults(pg);
		return true;
	case KW_JULIA: {
		parse_set_pattern_kind(pg, PAT_JULIA);
		Vec3 c = expr_vector(p);
		pg->julia_x = c.x;
		pg->julia_y = c.y;
		pg->iterations = expr_to_int(parse_comma_float(p));
		fractal_defaults(pg);
		return true;
	}
	case KW_MAGNET: {
		SrcLoc at = tok_peek(p)->t.loc;
		int type = expr_to_int(expr_float(p));
		PTok t = tok_next(p);
		if (t.t.kind != TK_KEYWORD || (t.t.code != KW_MANDEL && t.t.code != KW_JULIA))
			parse_expected(p, &t, "`mandel` or `julia` after magnet");
		bool julia = t.t.code == KW_JULIA;
		if (type != 1 && type != 2)
			diag_error(at, "magnet-%s pattern types are 1 and 2", julia ? "julia" : "mandel");
		parse_set_pattern_kind(pg, julia ? (type == 1 ? PAT_MAGNET1J : PAT_MAGNET2J)
		                                 : (type == 1 ? PAT_MAGNET1M : PAT_MAGNET2M));
		if (julia) {
			Vec3 c = expr_vector(p);
			pg->julia_x = c.x;
			pg->julia_y = c.y;
			parse_optional_comma(p);
		}
		pg->iterations = expr_to_int(expr_float(p));
		fractal_defaults(pg);
		pg->fractal_exponent = 0;
		return true;
	}
	case KW_DENSITY_FILE:
		parse_set_pattern_kind(pg, PAT_DENSITY_FILE);
		parse_density_file(p, pg);
		return true;
	case KW_FUNCTION: {
		parse_set_pattern_kind(pg, PAT_FUNCTION);
		const FnProg *fn = fnc_parse_xyz(p, k);
		if (fn->nret != 1)
			diag_error(k->t.loc, "a function pattern needs a float function, not one of %d components",
			           fn->nret);
		pg->fn = fn;
		return true;
	}
	case KW_OBJECT: {
		PTok kw = parse_object_pattern(p, pg, k);
		parse_list(p, pg, 2, checker_def);
		parse_close_block(p, &kw);
		return true;
	}
	case KW_PIGMENT_PATTERN: {
		/* a pigment of its own, starting from a fresh (black) one as
		 * POV-Ray's Create_Pigment does, not from #default's */
		parse_set_pattern_kind(pg, PAT_PIGMENT_PATTERN);
		PTok kw = block_kw(p);
		parse_open_block(p, &kw);
		pg->sub = pigment_items(p, scene_new_pigment(p->scene), &kw);
		parse_close_block(p, &kw);
		return true;
	}
	/* POV-Ray patterns snell lacks; some of these words are supported
	 * elsewhere (a `function` is), so the keyword table cannot tell */
	case KW_SLOPE: parse_slope(p, pg, k); return true;
	case KW_AOI: parse_set_pattern_kind(pg, PAT_AOI); return true;
	case KW_TILING: {
		parse_set_pattern_kind(pg, PAT_TILING);
		SrcLoc at = tok_peek(p)->t.loc;
		/* as POV-Ray: the number kept in a byte (257 is 1) */
		int t = (unsigned char)expr_to_int(expr_float(p));
		if (t < 1 || t > 27)
			diag_error(at, "tiling number must be between 1 and 27");
		pg->tiling_type = t;
		return true;
	}
	case KW_PAVEMENT:
		/* POV-Ray's defaults, set anew by each `pavement` */
		parse_set_pattern_kind(pg, PAT_PAVEMENT);
		pg->pave_sides = 3;
		pg->pave_tiles = 1;
		pg->pave_pattern = 1;
		pg->pave_exterior = pg->pave_interior = pg->pave_form = 0;
		return true;
	default:
		return false;
	}
}

/* A pavement parameter: a float kept in a byte, as POV-Ray keeps it (so
 * number_of_sides 260 is 4). */
static unsigned char pave_byte(Parse *p)
{
	return (unsigned char)expr_to_int(expr_float(p));
}

void parse_pattern_end(Parse *p, const Pigment *pg)
{
	if (pg->kind != PAT_PAVEMENT)
		return;
	/* as POV-Ray: checked once the pattern's items are all read, at the
	 * token after them */
	SrcLoc at = tok_peek(p)->t.loc;
	int n = pavement_shapes(pg->pave_sides, pg->pave_tiles);
	if (n < 0)
		diag_error(at, "number_of_sides of pavement must be 3, 4 or 6 (it is %d)", pg->pave_sides);
	if (n == 0)
		diag_error(at, "number_of_tiles of pavement must be between 1 and %d with %d sides (it is %d)",
		           pg->pave_sides == 6 ? 5 : 6, pg->pave_sides, pg->pave_tiles);
	if (pg->pave_pattern < 1 || pg->pave_pattern > n)
		diag_error(at, "pattern of pavement must be between 1 and %d with %d sides and %d tiles (it is %d)",
		           n, pg->pave_sides, pg->pave_tiles, pg->pave_pattern);
}

/* The modifiers pigments and normals share (Parse_Pattern's): true if k
 * was one, its arguments read into own. */
bool parse_pattern_modifier(Parse *p, Pigment *own, const PTok *kp)
{
	PTok k = *kp;
	PatternKind pk = own->kind;
	switch (k.t.code) {
	case KW_INTERPOLATE: {
		if (pk != PAT_DENSITY_FILE)
			return false;
		/* as POV-Ray: the last digit; 0 nearest, 1 trilinear, else tricubic */
		int n = expr_to_int(expr_float(p)) % 10;
		own->df3_interpolate = n < 0 ? 2 : n;
		break;
	}
	case KW_FREQUENCY: own->frequency = sngl(expr_float(p)); break;
	case KW_PHASE: own->phase = sngl(expr_float(p)); break;
	case KW_RAMP_WAVE: own->wave = WAVE_RAMP; break;
	case KW_TRIANGLE_WAVE: own->wave = WAVE_TRIANGLE; break;
	case KW_SINE_WAVE: own->wave = WAVE_SINE; break;
	case KW_SCALLOP_WAVE: own->wave = WAVE_SCALLOP; break;
	case KW_CUBIC_WAVE: own->wave = WAVE_CUBIC; break;
	case KW_POLY_WAVE:
		own->wave = WAVE_POLY;
		if (parse_at_float(p))
			own->exponent = sngl(expr_float(p));
		break;
	case KW_TURBULENCE:
		p->uses_noise = true;
		set_turb_vec(&pigment_classic_turb(p->scene, own)->turb, p);
		break;
	case KW_OCTAVES: {
		int o = parse_octaves(p);
		pigment_classic_turb(p->scene, own)->octaves = o;
		break;
	}
	case KW_OMEGA: { double v = sngl(expr_float(p)); pigment_classic_turb(p->scene, own)->omega = v; break; }
	case KW_LAMBDA: { double v = sngl(expr_float(p)); pigment_classic_turb(p->scene, own)->lambda = v; break; }
	case KW_NOISE_GENERATOR: {
		SrcLoc at = tok_peek(p)->t.loc;
		int g = expr_to_int(expr_float(p));
		if (g < 0 || g > 3)
			diag_error(at, "noise_generator must be 0, 1, 2 or 3");
		own->noise_generator = g;
		break;
	}
	case KW_AGATE_TURB:
		only_with(&k, pk == PAT_AGATE, "agate");
		own->agate_turb = sngl(expr_float(p));
		pigment_classic_turb(p->scene, own);
		break;
	case KW_BRICK_SIZE: only_with(&k, pk == PAT_BRICK, "brick"); own->brick_size = expr_vector(p); break;
	case KW_MORTAR: only_with(&k, pk == PAT_BRICK, "brick"); own->mortar = expr_float(p); break;
	case KW_CONTROL0: only_with(&k, pk == PAT_QUILTED, "quilted"); own->control0 = sngl(expr_float(p)); break;
	case KW_CONTROL1: only_with(&k, pk == PAT_QUILTED, "quilted"); own->control1 = sngl(expr_float(p)); break;
	case KW_FORM:
		only_with(&k, pk == PAT_CRACKLE || pk == PAT_PAVEMENT, "crackle or pavement");
		if (pk == PAT_PAVEMENT)
			own->pave_form = pave_byte(p);
		else
			own->crackle_form = expr_vector(p);
		break;
	case KW_NUMBER_OF_SIDES: only_with(&k, pk == PAT_PAVEMENT, "pavement"); own->pave_sides = pave_byte(p); break;
	case KW_NUMBER_OF_TILES: only_with(&k, pk == PAT_PAVEMENT, "pavement"); own->pave_tiles = pave_byte(p); break;
	case KW_PATTERN: only_with(&k, pk == PAT_PAVEMENT, "pavement"); own->pave_pattern = pave_byte(p); break;
	case KW_METRIC: only_with(&k, pk == PAT_CRACKLE, "crackle"); own->crackle_metric = expr_vector(p).x; break;
	case KW_OFFSET: only_with(&k, pk == PAT_CRACKLE, "crackle"); own->crackle_offset = expr_float(p); break;
	case KW_SOLID: only_with(&k, pk == PAT_CRACKLE, "crackle"); own->crackle_solid = true; break;
	case KW_INTERIOR:
	case KW_EXTERIOR: {
		only_with(&k, is_fractal(pk) || pk == PAT_PAVEMENT, "mandel, julia, magnet or pavement");
		if (pk == PAT_PAVEMENT) {
			/* one number here, no factor */
			if (k.t.code == KW_EXTERIOR)
				own->pave_exterior = pave_byte(p);
			else
				own->pave_interior = pave_byte(p);
			break;
		}
		SrcLoc at = tok_peek(p)->t.loc;
		int type = expr_to_int(expr_float(p));
		double f = parse_comma_float(p);
		bool ext = k.t.code == KW_EXTERIOR;
		if (type < 0 || type > (ext ? 8 : 6))
			diag_error(at, "fractal %s types are 0 to %d", ext ? "exterior" : "interior", ext ? 8 : 6);
		if (ext) { own->exterior_type = type; own->efactor = f; }
		else { own->interior_type = type; own->ifactor = f; }
		break;
	}
	case KW_EXPONENT: {
		only_with(&k, pk == PAT_MANDEL || pk == PAT_JULIA, "mandel or julia");
		SrcLoc at = tok_peek(p)->t.loc;
		int e = expr_to_int(expr_float(p));
		if (e < 2 || e > 33) {
			diag_warning(at, "invalid %s pattern exponent %d: supported exponents are 2 to 33, "
			             "using 2", pk == PAT_MANDEL ? "mandel" : "julia", e);
			e = 2;
		}
		own->fractal_exponent = e;
		break;
	}
	case KW_WARP: p->uses_noise = true; parse_warp(p, own); break;
	default:
		return false;
	}
	return true;
}

static bool pigment_has_uv(const Pigment *pg, int depth);

static bool normal_has_uv(const Normal *n, int depth)
{
	if (!n || depth > 64)
		return false;
	if (n->pat.kind == PAT_UV || pigment_has_uv(&n->pat, depth + 1))
		return true;
	for (int i = 0; i < n->nmap; i++)
		if (normal_has_uv(n->map[i].normal, depth + 1))
			return true;
	return false;
}

static bool pigment_has_uv(const Pigment *pg, int depth)
{
	if (!pg || depth > 64)
		return false;
	if (pg->kind == PAT_UV || pigment_has_uv(pg->sub, depth + 1))
		return true;
	for (int i = 0; i < pg->nmap; i++)
		if (pigment_has_uv(pg->map[i].pigment, depth + 1))
			return true;
	return false;
}

void parse_refuse_uv(const Pigment *pg, const Normal *n, SrcLoc at, const char *where)
{
	if (pigment_has_uv(pg, 0) || normal_has_uv(n, 0))
		diag_error(at, "`uv_mapping` cannot be used in %s (there is no surface to take uv from)", where);
}

/* pigment = "pigment" pigment_body ;
 * pigment_body = "{" pigment_items "}" ;
 * pigment_items = [ IDENT ] "uv_mapping" pigment_items
 *         | [ IDENT | colour ] { pattern | pigment_modifier } ;
 * pattern = "checker" list | "hexagon" list | "brick" list | "square" list
 *         | "triangular" list | "cubic" list | "gradient" vector
 *         | "agate" | "bozo" | "spotted" | "bumps" | "dents" | "granite" | "leopard"
 *         | "onion" | "radial" | "cells" | "waves" | "ripples" | "wrinkles" | "planar"
 *         | "boxed" | "spherical" | "cylindrical" | "average" | "marble" | "wood"
 *         | ( "spiral1" | "spiral2" ) float | "quilted" | "crackle"
 *         | "mandel" float | "julia" vector [","] float | "magnet" float ( "mandel" | "julia" vector [","] ) float
 *         | image_map | "pigment_pattern" pigment_body | "tiling" float | "pavement" ;
 * pigment_modifier = colour_map | pigment_map | "frequency" float | "phase" float
 *         | "ramp_wave" | "triangle_wave" | "sine_wave" | "scallop_wave" | "cubic_wave"
 *         | "poly_wave" [ float ] | "turbulence" vector | "octaves" float | "omega" float
 *         | "lambda" float | "noise_generator" float | "agate_turb" float
 *         | "brick_size" vector | "mortar" float | "control0" float | "control1" float
 *         | "form" vector | "metric" vector | "offset" float | "solid"
 *         | "interior" float [","] float | "exterior" float [","] float | "exponent" float
 *         | "number_of_sides" float | "number_of_tiles" float | "pattern" float
 *         | warp | ( "quick_color" | "quick_colour" ) colour | transform_item ; */
Pigment *parse_pigment(Parse *p, const Pigment *base)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	const Pigment *pg = pigment_items(p, base, &kw);
	parse_close_block(p, &kw);
	return (Pigment *)pg;
}

static const Pigment *pigment_items(Parse *p, const Pigment *base, const PTok *kw)
{
	/* shared until an item changes it; then `own` is our copy */
	const Pigment *pg = base ? base : p->scene->default_texture->pigment;
	Pigment *own = NULL;
#define OWN() (own ? own : (own = parse_pigment_copy(p, pg), pg = own, own))
	const PTok *t = tok_peek(p);
	ValKind ik = expr_ident_kind(p);
	bool first = true;          /* nothing but an identifier read yet */
	if (ik == VAL_PIGMENT) {
		PTok id = tok_next(p);
		pg = parse_ident_value(p, &id, VAL_PIGMENT)->ptr;
		own = NULL;
	} else if (ik == VAL_FLOAT) {
		diag_warning(t->t.loc, "pigment type unspecified or not first item");
		PTok id = tok_next(p);
		parse_expected(p, &id, "a pigment or colour");
	} else if (expr_starts_colour(p) || t->t.kind == TK_NUMBER ||
	           (t->t.kind == TK_PUNCT && t->t.code == '<') || ik == VAL_VECTOR) {
		Colour c = expr_colour(p);
		pg = own = solid(p, c);
		first = false;
	} else if (ik == VAL_LAZY) {
		PTok id = tok_next(p);
		parse_ident_value(p, &id, VAL_PIGMENT);
	}
	for (;; first = false) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			pigment_transform(p->scene, OWN(), &xf);
			continue;
		}
		if (parse_at_punct(p, '}') || parse_at_punct(p, ']'))
			break;
		PTok k = tok_next(p);
		if (k.t.kind != TK_KEYWORD)
			parse_block_error(p, kw, &k);
		if (k.t.code == KW_UV_MAPPING) {
			/* the rest of the block is a pigment of its own (from the
			 * default one), evaluated at the hit's uv; this one's warps
			 * are unused and what follows applies to the inner one */
			uv_first(&k, first, "pigment");
			Pigment *uv = OWN();
			parse_set_pattern_kind(uv, PAT_UV);
			uv->sub = pigment_items(p, NULL, kw);
			p->scene->settings.uses_uv = true;
			continue;
		}
		if (parse_pattern_keyword(p, OWN(), &k)) {
			if (kind_uses_noise(pg->kind))
				p->uses_noise = true;
			continue;
		}
		PatternKind pk = pg->kind;
		switch (k.t.code) {
		case KW_COLOR_MAP:
		case KW_COLOUR_MAP: {
			if (is_list(pk) || pk == PAT_AVERAGE)
				diag_error(k.t.loc, "a colour_map cannot be used with this pattern");
			ColourMap *m = parse_colour_map(p);
			own->map = m->e;
			own->nmap = m->n;
			break;
		}
		case KW_PIGMENT_MAP:
		case KW_DENSITY_MAP:    /* a density's: its entries are densities */
			if (is_list(pk))
				diag_error(k.t.loc, "a %s cannot be used with this pattern", kw_name(k.t.code));
		{
			ColourMap *m = parse_pigment_map(p, pk == PAT_AVERAGE);
			own->map = m->e;
			own->nmap = m->n;
			break;
		}
		case KW_QUICK_COLOR:
		case KW_QUICK_COLOUR: expr_colour(p); break;
		case KW_BUMP_SIZE: case KW_ACCURACY: case KW_FACETS: case KW_SLOPE_MAP: case KW_NORMAL_MAP:
		case KW_NO_BUMP_SCALE: case KW_COORDS:
			diag_error(k.t.loc, "`%s` can only be used in a normal", kw_name(k.t.code));
		default:
			if (!parse_pattern_modifier(p, own, &k))
				parse_block_error(p, kw, &k);
		}
	}
#undef OWN
	parse_pattern_end(p, pg);
	if (pg->kind == PAT_AVERAGE && pg->nmap == 0)
		diag_error(kw->t.loc, "an average pigment needs a pigment_map");
	return pg;
}

/* ---- POV-Ray 1's loose pigment items ----
 * Below #version 3.0 POV-Ray reads a texture its old way
 * (Parse_Vers1_Texture), in which these pigment items may stand in the
 * texture itself: a pattern sets only the pigment's kind (marble and wood
 * keep the pigment's wave, where a pigment block makes it a triangle
 * wave), and a colour_map on a pattern that takes none is a warning. */
bool parse_old_pigment_item(Parse *p, Pigment *pg, const PTok *k)
{
	switch (k->t.code) {
	case KW_AGATE: case KW_BOZO: case KW_GRANITE: case KW_LEOPARD: case KW_MARBLE: case KW_MANDEL:
	case KW_ONION: case KW_SPOTTED: case KW_WOOD: case KW_GRADIENT: case KW_CHECKER:
	case KW_HEXAGON: case KW_SQUARE: case KW_TRIANGULAR: case KW_IMAGE_MAP: {
		int wave = pg->wave;
		parse_pattern_keyword(p, pg, k);
		if (k->t.code == KW_MARBLE || k->t.code == KW_WOOD)
			pg->wave = wave;
		if (kind_uses_noise(pg->kind))
			p->uses_noise = true;
		return true;
	}
	case KW_TURBULENCE: case KW_OCTAVES: case KW_OMEGA: case KW_LAMBDA:
		p->uses_noise = true;
		return parse_pattern_modifier(p, pg, k);
	case KW_COLOR_MAP: case KW_COLOUR_MAP: {
		PatternKind pk = pg->kind;
		bool takes = !is_list(pk) && pk != PAT_SOLID && pk != PAT_IMAGE_MAP;
		if (!takes && p->lang_version >= 1.5 - 1e-9)
			diag_warning(k->t.loc, "cannot use a colour map with this pigment type");
		ColourMap *m = parse_colour_map(p);
		if (takes) {
			pg->map = m->e;
			pg->nmap = m->n;
		}
		return true;
	}
	case KW_QUICK_COLOR: case KW_QUICK_COLOUR:
		expr_colour(p);
		return true;
	}
	return false;
}

/* ---- normals ---------------------------------------------------------- */

Normal *parse_new_normal(Parse *p)
{
	Normal *n = arena_alloc(&p->scene->arena, sizeof *n);
	n->pat = *scene_new_pigment(p->scene);
	n->amount = 0.5;
	n->delta = sngl(0.02);
	n->facets_size = 0.1;
	n->facets_metric = 2;
	return n;
}

Normal *parse_normal_copy(Parse *p, const Normal *src)
{
	return arena_dup(&p->scene->arena, src, sizeof *src);
}

static const Normal *normal_items(Parse *p, const Normal *base, const PTok *kw);

/* normal_map = "normal_map" "{" ( IDENT | { "[" float [","] normal_items "]" } ) "}" ;
 * (for `average` the value may be left out and is 1) */
MapList *parse_normal_map_list(Parse *p, bool average)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	MapList *m = arena_alloc(&p->scene->arena, sizeof *m);
	Value *id = parse_leading_ident(p, VAL_NORMAL_MAP, "a normal_map identifier or '['");
	if (id) {
		*m = *(MapList *)id->ptr;
		parse_close_block(p, &kw);
		return m;
	}
	NormalEntry *e = arena_alloc(&p->scene->arena, MAX_MAP * sizeof *e);
	int cnt = 0;
	double v;
	while (parse_map_entry(p, &kw, cnt, average, "normal_map", &v)) {
		const Normal *sub = normal_items(p, p->scene->default_texture->normal, &kw);
		e[cnt++] = (NormalEntry){sngl(v), sub, 0, 0};
		parse_expect_punct(p, ']', "to close a normal_map entry");
	}
	m->e = e;
	m->n = cnt;
	return m;
}

static void parse_normal_map(Parse *p, Normal *n)
{
	MapList *m = parse_normal_map_list(p, n->pat.kind == PAT_AVERAGE);
	n->map = m->e;
	n->nmap = m->n;
}

/* slope_map = "slope_map" "{" ( IDENT | { "[" float [","] vector "]" } ) "}" ; */
MapList *parse_slope_map_list(Parse *p)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	MapList *m = arena_alloc(&p->scene->arena, sizeof *m);
	Value *id = parse_leading_ident(p, VAL_SLOPE_MAP, "a slope_map identifier or '['");
	if (id) {
		*m = *(MapList *)id->ptr;
		parse_close_block(p, &kw);
		return m;
	}
	NormalEntry *e = arena_alloc(&p->scene->arena, MAX_MAP * sizeof *e);
	int cnt = 0;
	double v;
	while (parse_map_entry(p, &kw, cnt, false, "slope_map", &v)) {
		Vec3 ps = expr_vector(p);
		e[cnt++] = (NormalEntry){sngl(v), NULL, ps.x, ps.y};
		parse_expect_punct(p, ']', "to close a slope_map entry");
	}
	m->e = e;
	m->n = cnt;
	return m;
}

static void parse_slope_map(Parse *p, Normal *n)
{
	MapList *m = parse_slope_map_list(p);
	n->slope = m->e;
	n->nslope = m->n;
}

/* normal_list = [ "normal" normal_body { [","] "normal" normal_body } ] ;
 * Up to count normals, map entries 0 .. count-1; the ones left out are the
 * default texture's normal (none: the surface as it is). None at all: the
 * pattern's slope, as for any other pattern. */
static void parse_normal_list(Parse *p, Normal *n, int count)
{
	n->map = NULL;
	n->nmap = 0;
	n->pat.frequency = 0;
	if (!parse_at_kw(p, KW_NORMAL))
		return;
	NormalEntry *e = arena_alloc(&p->scene->arena, (size_t)count * sizeof *e);
	for (int i = 0; i < count; i++)
		e[i] = (NormalEntry){i, p->scene->default_texture->normal, 0, 0};
	for (int i = 0; i < count && parse_take_kw(p, KW_NORMAL); i++) {
		e[i].normal = parse_normal(p, p->scene->default_texture->normal);
		parse_optional_comma(p);
	}
	n->map = e;
	n->nmap = count;
}

/* A pattern keyword in a normal: true if k was one. */
static bool normal_pattern(Parse *p, Normal *n, const PTok *k)
{
	Pigment *pg = &n->pat;
	int count = 0;
	switch (k->t.code) {
	case KW_CHECKER: count = 2; parse_set_pattern_kind(pg, PAT_CHECKER); break;
	case KW_HEXAGON: count = 3; parse_set_pattern_kind(pg, PAT_HEXAGON); break;
	case KW_SQUARE: count = 4; parse_set_pattern_kind(pg, PAT_SQUARE); break;
	case KW_TRIANGULAR: count = 6; parse_set_pattern_kind(pg, PAT_TRIANGULAR); break;
	case KW_CUBIC: count = 6; parse_set_pattern_kind(pg, PAT_CUBIC); break;
	case KW_BRICK:
		if (pg->kind != PAT_BRICK) {
			pg->brick_size = v3(8, 3, 4.5);
			pg->mortar = 0.5;
		}
		count = 2;
		parse_set_pattern_kind(pg, PAT_BRICK);
		break;
	case KW_OBJECT: {
		PTok kw = parse_object_pattern(p, pg, k);
		parse_normal_list(p, n, 2);
		parse_close_block(p, &kw);
		return true;
	}
	case KW_FACETS:
		parse_set_pattern_kind(pg, PAT_FACETS);
		n->facets_size = 0.1;
		n->facets_coords = 0;
		n->facets_metric = 2;
		return true;
	case KW_IMAGE_MAP:
		diag_error(k->t.loc, "`image_map` can only be used in a pigment");
	case KW_BUMP_MAP:
		parse_set_pattern_kind(pg, PAT_BUMP_MAP);
		pg->frequency = 0;
		parse_bump_map(p, n);
		return true;
	default:
		return parse_pattern_keyword(p, pg, k);
	}
	parse_normal_list(p, n, count);
	return true;
}

/* POV-Ray 1's loose normal items (see parse_old_pigment_item): a bump
 * pattern and its amount, a bump_map, and frequency and phase, which
 * belong to the normal there (a warning from version 1.5 unless it is
 * ripples or waves). */
bool parse_old_normal_item(Parse *p, Normal *n, const PTok *k)
{
	switch (k->t.code) {
	case KW_BUMPS: case KW_DENTS: case KW_RIPPLES: case KW_WAVES: case KW_WRINKLES:
		parse_pattern_keyword(p, &n->pat, k);
		n->amount = sngl(expr_float(p));
		break;
	case KW_BUMP_MAP:
		normal_pattern(p, n, k);
		break;
	case KW_FREQUENCY:
	case KW_PHASE: {
		PatternKind pk = n->pat.kind;
		if (pk != PAT_RIPPLES && pk != PAT_WAVES && p->lang_version >= 1.5 - 1e-9)
			diag_warning(k->t.loc, "cannot use %s with this normal", kw_name(k->t.code));
		parse_pattern_modifier(p, &n->pat, k);
		break;
	}
	default:
		return false;
	}
	p->uses_noise = true;
	return true;
}

/* The amount after the pattern: `bumps 0.5`, `bumps, 0.5`. */
static void normal_amount(Parse *p, Normal *n)
{
	parse_optional_comma(p);
	if (parse_at_float(p))
		n->amount = sngl(expr_float(p));
}

/* normal = "normal" normal_body ;
 * normal_body = "{" normal_items "}" ;
 * normal_items = [ IDENT [ [","] float ] ]
 *         ( "uv_mapping" normal_items | { normal_pattern [ [","] float ] | normal_modifier } ) ;
 * normal_pattern = pattern | "facets" | bump_map | "checker" normal_list | "hexagon" normal_list
 *         | "brick" normal_list | "square" normal_list | "triangular" normal_list
 *         | "cubic" normal_list ;
 * normal_modifier = "bump_size" float | "accuracy" float | "no_bump_scale" [ float ]
 *         | normal_map | slope_map | "coords" float | "size" float | pigment_modifier ;
 * (image_map, colour_map, pigment_map and quick_color are errors in a normal) */
Normal *parse_normal(Parse *p, const Normal *base)
{
	PTok kw = block_kw(p);
	parse_open_block(p, &kw);
	const Normal *n = normal_items(p, base, &kw);
	parse_close_block(p, &kw);
	return (Normal *)n;
}

static const Normal *normal_items(Parse *p, const Normal *base, const PTok *kw)
{
	/* shared until an item changes it; then `own` is our copy */
	const Normal *n = base;
	Normal *own = NULL;
#define OWN() (own ? own : (own = n ? parse_normal_copy(p, n) : parse_new_normal(p), n = own, own))
	p->uses_noise = true;      /* the bump patterns and wave sources need the tables */
	ValKind ik = expr_ident_kind(p);
	if (ik == VAL_NORMAL) {
		PTok id = tok_next(p);
		n = parse_ident_value(p, &id, VAL_NORMAL)->ptr;
		own = NULL;
		if (parse_at_punct(p, ',') || parse_at_float(p))
			normal_amount(p, OWN());
	} else if (ik == VAL_LAZY) {
		PTok id = tok_next(p);
		parse_ident_value(p, &id, VAL_NORMAL);
	}
	for (bool first = true;; first = false) {
		Transform xf;
		if (parse_transform_item(p, &xf)) {
			normal_transform(p->scene, OWN(), &xf);
			continue;
		}
		if (parse_at_punct(p, '}') || parse_at_punct(p, ']'))
			break;
		PTok k = tok_next(p);
		if (k.t.kind != TK_KEYWORD)
			parse_block_error(p, kw, &k);
		if (k.t.code == KW_UV_MAPPING) {
			/* as in a pigment: the rest is a normal of its own, at the uv */
			uv_first(&k, first, "normal");
			Normal *uv = OWN();
			parse_set_pattern_kind(&uv->pat, PAT_UV);
			NormalEntry *e = arena_alloc(&p->scene->arena, sizeof *e);
			*e = (NormalEntry){0, normal_items(p, p->scene->default_texture->normal, kw), 0, 0};
			uv->map = e;
			uv->nmap = 1;
			p->scene->settings.uses_uv = true;
			continue;
		}
		if (normal_pattern(p, OWN(), &k)) {
			normal_amount(p, own);
			continue;
		}
		PatternKind pk = n->pat.kind;
		switch (k.t.code) {
		case KW_BUMP_SIZE: own->amount = sngl(expr_float(p)); break;
		case KW_ACCURACY: own->delta = sngl(expr_float(p)); break;
		case KW_NO_BUMP_SCALE: own->no_bump_scale = parse_flag_value(p); break;
		case KW_SLOPE_MAP:
			if (is_list(pk) || pk == PAT_AVERAGE || pk == PAT_SOLID)
				diag_error(k.t.loc, "a slope_map cannot be used with this normal type");
			parse_slope_map(p, own);
			break;
		case KW_NORMAL_MAP:
			if (is_list(pk) || pk == PAT_FACETS || pk == PAT_SOLID)
				diag_error(k.t.loc, "a normal_map cannot be used with this normal type");
			parse_normal_map(p, own);
			break;
		case KW_COORDS: only_with(&k, pk == PAT_FACETS, "facets"); own->facets_coords = expr_float(p); break;
		case KW_SIZE: only_with(&k, pk == PAT_FACETS, "facets"); own->facets_size = expr_float(p); break;
		case KW_METRIC:
			if (pk == PAT_FACETS) {
				own->facets_metric = expr_vector(p).x;
				break;
			}
			/* fall through */
		default:
			if (k.t.code == KW_COLOR_MAP || k.t.code == KW_COLOUR_MAP || k.t.code == KW_PIGMENT_MAP ||
			    k.t.code == KW_QUICK_COLOR || k.t.code == KW_QUICK_COLOUR)
				diag_error(k.t.loc, "`%s` can only be used in a pigment", kw_name(k.t.code));
			if (!parse_pattern_modifier(p, &own->pat, &k))
				parse_block_error(p, kw, &k);
		}
	}
#undef OWN
	if (n)
		parse_pattern_end(p, &n->pat);
	if (n && n->pat.kind == PAT_AVERAGE && n->nmap == 0)
		diag_error(kw->t.loc, "an average normal needs a normal_map");
	if (!n) {
		/* `normal { }`: nothing given, nothing to share */
		n = parse_new_normal(p);
	}
	return n;
}
