/* pigment.c: a pigment at a point (pov-semantics §9.3).
 *
 * A solid pigment is its colour. Any other pigment takes the world point
 * through its warps and transforms into pattern space, asks pattern.c for
 * the pattern's value there and looks the value up in its map: a
 * colour_map (or a list pattern's colours) blends the two neighbouring
 * entries in all five channels; a pigment_map (or a list pattern's
 * pigments) evaluates the neighbouring pigments at the pattern-space point,
 * each through its own warps, and blends those. A pattern without a map
 * uses POV-Ray's default map for it. A uv_mapping pigment hands its inner
 * pigment the hit's <u, v, 0> instead of the point; the uv rides along
 * through the maps, so a uv_mapping pigment_map entry finds it too.
 */
#include <math.h>
#include "appearance/image_map.h"
#include "appearance/pigment.h"
/* the per-hit functions are marked hot: the compiler keeps them together
 * (.text.hot), which saves instruction-cache misses in a textured scene */
#if defined(__GNUC__)
#define HOT __attribute__((hot))
#else
#define HOT
#endif
#include "appearance/pattern.h"

static const Colour black = {0, 0, 0, 0, 0};

#define E(v, r, g, b) {v, {r, g, b, 0, 0}, NULL}
static const MapEntry gray_map[] = {E(0, 0, 0, 0), E(1, 1, 1, 1)};
static const MapEntry bozo_map[] = {
	E(0.4, 1, 1, 1), E(0.4, 0, 1, 0), E(0.6, 0, 1, 0),
	E(0.6, 0, 0, 1), E(0.8, 0, 0, 1), E(0.8, 1, 0, 0)};
static const MapEntry wood_map[] = {E(0.6, 0.666, 0.312, 0.2), E(0.6, 0.4, 0.1333, 0.066)};
static const MapEntry mandel_map[] = {
	E(0.001, 0, 0, 0), E(0.001, 0, 1, 1), E(0.012, 1, 1, 0),
	E(0.015, 1, 0, 1), E(0.1, 0, 1, 1)};
static const MapEntry agate_map[] = {
	E(0.0, 1, 1, 1), E(0.5, 0.95, 0.75, 0.5), E(0.5, 0.9, 0.7, 0.5),
	E(0.6, 0.9, 0.7, 0.4), E(0.6, 1, 0.7, 0.4), E(1.0, 0.6, 0.3, 0)};
static const MapEntry radial_map[] = {
	E(0, 0, 1, 1), E(0.333, 1, 1, 0), E(0.666, 1, 0, 1), E(1, 0, 1, 1)};
static const MapEntry marble_map[] = {E(0, 0.9, 0.8, 0.8), E(0.9, 0.9, 0.08, 0.08), E(0.9, 0, 0, 0)};
static const MapEntry brick_map[] = {E(0, 0.5, 0.5, 0.5), E(1, 0.6, 0.15, 0.15)};
static const MapEntry hex_map[] = {E(0, 0, 0, 1), E(1, 0, 1, 0), E(2, 1, 0, 0)};
static const MapEntry cubic_map[] = {
	E(0, 1, 0, 0), E(1, 0, 1, 0), E(1, 0, 0, 1), E(1, 1, 1, 0), E(1, 0, 1, 1), E(2, 1, 0, 1)};
#undef E

/* POV-Ray's Post_Pigment: the map a pattern gets when it has none. (Its
 * default maps for the list patterns really are these, values and all.) */
static const MapEntry *default_map(PatternKind k, int *n)
{
#define M(a) (*n = (int)(sizeof a / sizeof a[0]), a)
	switch (k) {
	case PAT_BOZO: return M(bozo_map);
	case PAT_BRICK: return M(brick_map);
	case PAT_WOOD: return M(wood_map);
	case PAT_MANDEL: return M(mandel_map);
	case PAT_RADIAL: return M(radial_map);
	case PAT_AGATE: return M(agate_map);
	case PAT_MARBLE: return M(marble_map);
	case PAT_HEXAGON: return M(hex_map);
	case PAT_CHECKER: *n = 2; return hex_map;
	case PAT_SQUARE: *n = 4; return cubic_map;
	case PAT_TRIANGULAR: case PAT_CUBIC: return M(cubic_map);
	default: return M(gray_map);
	}
#undef M
}

/* One channel of a colour map's blend as POV-Ray computes it: its colours
 * are floats, so the difference, its product with the (double) fraction and
 * the sum are each rounded to float (eval_pigment of a gradient then prints
 * POV-Ray's digits, checked in tests/include/functions_inc.val). */
static double lerp1(double a, double b, double f)
{
	float d = (float)b - (float)a;
	float m = (float)(f * d);
	return (float)a + m;
}

static Colour lerp(Colour a, Colour b, double f)
{
	Colour c = {lerp1(a.r, b.r, f), lerp1(a.g, b.g, f), lerp1(a.b, b.b, f),
	            lerp1(a.f, b.f, f), lerp1(a.t, b.t, f)};
	return c;
}

static Colour entry_colour(const MapEntry *e, Vec3 tp, const Vec3 *uv)
{
	return e->pigment ? pigment_eval_uv(e->pigment, tp, uv) : e->colour;
}

/* Search_Blend_Map: the first entry at or above v and the one before it */
HOT static Colour lookup(const MapEntry *m, int n, double v, Vec3 tp, const Vec3 *uv)
{
	const MapEntry *prev, *cur;
	if (v >= m[n - 1].value) {
		prev = cur = &m[n - 1];
	} else {
		/* the loop's entry as the length of the run of entries below v,
		 * without a branch on v (which entry v falls in is a toss-up
		 * from hit to hit) */
		int i = 0, run = 1;
		for (int k = 0; k < n - 1; k++) {
			run &= v > m[k].value;
			i += run;
		}
		cur = &m[i];
		prev = i > 0 ? cur - 1 : cur;
	}
	if (v == cur->value)
		prev = cur;
	Colour c = entry_colour(cur, tp, uv);
	if (prev == cur)
		return c;
	Colour pc = entry_colour(prev, tp, uv);
	return lerp(pc, c, (v - prev->value) / (cur->value - prev->value));
}

static Colour average(const Pigment *p, Vec3 tp, const Vec3 *uv)
{
	Colour sum = black;
	float total = 0;
	for (int i = 0; i < p->nmap; i++) {
		float w = (float)p->map[i].value;
		Colour c = entry_colour(&p->map[i], tp, uv);
		sum.r += c.r * w; sum.g += c.g * w; sum.b += c.b * w;
		sum.f += c.f * w; sum.t += c.t * w;
		total += w;
	}
	sum.r /= total; sum.g /= total; sum.b /= total; sum.f /= total; sum.t /= total;
	return sum;
}

Colour pigment_eval(const Pigment *p, Vec3 wp)
{
	return pigment_eval_uv(p, wp, NULL);
}

HOT Colour pigment_eval_uv(const Pigment *p, Vec3 wp, const Vec3 *uv)
{
	if (!p)
		return black;
	if (p->kind == PAT_SOLID)
		return p->colour;
	if (p->kind == PAT_UV)
		return pigment_eval_uv(p->sub, uv ? *uv : v3(wp.x, wp.y, 0), uv);
	Vec3 tp = pattern_warp(p, wp);
	if (p->kind == PAT_IMAGE_MAP)
		return image_map_eval(p->image, tp);
	if (p->kind == PAT_AVERAGE)
		return average(p, tp, uv);
	int n = p->nmap;
	const MapEntry *m = p->map;
	if (!m || n == 0)
		m = default_map(p->kind, &n);
	return lookup(m, n, pattern_eval(p, tp), tp, uv);
}

static bool colour_transmits(Colour c)
{
	return fabs(c.f) > 1e-10 || fabs(c.t) > 1e-10;
}

bool pigment_can_transmit(const Pigment *p)
{
	if (!p)
		return false;
	if (p->kind == PAT_SOLID)
		return colour_transmits(p->colour);
	if (p->kind == PAT_IMAGE_MAP)
		return image_map_can_transmit(p->image);
	if (p->kind == PAT_UV)
		return pigment_can_transmit(p->sub);
	for (int i = 0; i < p->nmap; i++) {
		if (p->map[i].pigment ? pigment_can_transmit(p->map[i].pigment)
		                      : colour_transmits(p->map[i].colour))
			return true;
	}
	return false;
}
