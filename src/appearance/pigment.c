/* pigment.c: pigment patterns (pov-semantics §9.3, §9.4).
 *
 * A pigment maps a point to a five-channel colour. The point is taken into
 * pattern space by the pigment's own transform (which already includes the
 * transforms of the object it is attached to); list patterns (checker,
 * hexagon, brick) pick one of their sub-pigments, each evaluated again at
 * the world point with its own transform, and gradient runs its value
 * through POV-Ray's frequency/phase step and then a colour map. A missing
 * sub-pigment falls back to the pattern's default colour.
 */
#include <math.h>
#include "appearance/image_map.h"
#include "appearance/pigment.h"

#define EPS 1e-10

static const Colour black = {0, 0, 0, 0, 0};

static Colour solid(double r, double g, double b)
{
	Colour c = {r, g, b, 0, 0};
	return c;
}

static double frac(double a)
{
	return a - floor(a);
}

/* Parity of the cell: fmod keeps it exact at any coordinate (beyond 2^53
 * every double is an even integer), where a conversion to an integer type
 * would overflow far from the origin. */
static int odd(double a)
{
	return fabs(fmod(floor(a + EPS), 2.0)) == 1.0;
}

static int checker(Vec3 p)
{
	return odd(p.x) ^ odd(p.y) ^ odd(p.z);
}

/* Tiling of the x-z plane with unit-side hexagons, three colours (0, 1, 2). */
static int hexagon(Vec3 p)
{
	const double root3x3 = 5.196152424;     /* 3 sqrt 3 */
	double x = fabs(p.x);
	double z = p.z >= 0 ? p.z : root3x3 - fabs(p.z);
	if (!isfinite(x) || !isfinite(z))
		return 0;
	double xs = fmod(x / 0.5, 6.0);
	double zs = fmod(z / 0.866025404, 6.0);
	if (xs < 0) xs += 6;
	if (zs < 0) zs += 6;
	int xm = (int)floor(xs), zm = (int)floor(zs);
	if (xm > 5) xm = 5;
	if (zm > 5) zm = 5;
	if (xm == 0 || xm == 5) {
		if (zm == 0 || zm == 5) return 0;
		if (zm == 1 || zm == 2) return 1;
		return 2;
	}
	if (xm == 2 || xm == 3) {
		if (zm == 0 || zm == 1) return 2;
		if (zm == 2 || zm == 3) return 0;
		return 1;
	}
	/* xm 1 or 4: the cell is split by a diagonal */
	double xl = xs - xm, zl = zs - zm;
	if ((xm + zm) & 1)
		xl = 1 - xl;
	if (xl == 0)
		xl = 0.0001;
	if (zl / xl < 1) {
		if (zm == 0 || zm == 3) return 0;
		if (zm == 2 || zm == 5) return 1;
		return 2;
	}
	if (zm == 0 || zm == 3) return 2;
	if (zm == 2 || zm == 5) return 0;
	return 1;
}

/* 0 = mortar, 1 = brick */
static int brick(const Pigment *pg, Vec3 p)
{
	double m = pg->mortar - 2 * EPS;
	double w = pg->brick_size.x, h = pg->brick_size.y, d = pg->brick_size.z;
	double x = p.x + EPS + m, y = p.y + EPS + m, z = p.z + EPS + m;
	if (frac(y / h) <= m / h)
		return 0;
	double row = frac(y / (2 * h));
	if (frac(x / w) <= m / w && row <= 0.5) return 0;
	if (frac(x / w + 0.5) <= m / w && row > 0.5) return 0;
	if (frac(z / d) <= m / d && row > 0.5) return 0;
	if (frac(z / d + 0.5) <= m / d && row <= 0.5) return 0;
	return 1;
}

static Colour lerp(Colour a, Colour b, double f)
{
	Colour c = {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f,
	            a.f + (b.f - a.f) * f, a.t + (b.t - a.t) * f};
	return c;
}

static Colour colour_map(const Pigment *p, double v)
{
	if (!p->map || p->nmap == 0) {
		double g = v < 0 ? 0 : v > 1 ? 1 : v;
		return solid(g, g, g);
	}
	const MapEntry *m = p->map;
	int n = p->nmap;
	if (v <= m[0].value)
		return m[0].colour;
	if (v >= m[n - 1].value)
		return m[n - 1].colour;
	for (int i = 1; i < n; i++)
		if (v < m[i].value) {
			double span = m[i].value - m[i - 1].value;
			double f = span > 0 ? (v - m[i - 1].value) / span : 1;
			return lerp(m[i - 1].colour, m[i].colour, f);
		}
	return m[n - 1].colour;
}

static Colour sub(const Pigment *p, int i, Vec3 wp, Colour fallback)
{
	return (i < 3 && p->sub[i]) ? pigment_eval(p->sub[i], wp) : fallback;
}

Colour pigment_eval(const Pigment *p, Vec3 wp)
{
	if (!p)
		return black;
	if (p->kind == PAT_SOLID)
		return p->colour;
	Vec3 q = p->xf ? mat_point(&p->xf->inv, wp) : wp;
	switch (p->kind) {
	case PAT_CHECKER:
		return checker(q) ? sub(p, 1, wp, solid(0, 1, 0)) : sub(p, 0, wp, solid(0, 0, 1));
	case PAT_HEXAGON: {
		static const Colour def[3] = {{0, 0, 1, 0, 0}, {0, 1, 0, 0, 0}, {1, 0, 0, 0, 0}};
		int k = hexagon(q);
		return sub(p, k, wp, def[k]);
	}
	case PAT_BRICK:
		return brick(p, q) ? sub(p, 1, wp, solid(0.6, 0.15, 0.15))
		                   : sub(p, 0, wp, solid(0.5, 0.5, 0.5));
	case PAT_GRADIENT: {
		double v = v3dot(q, p->gradient);
		if (v > 1)
			v = fmod(v, 1.0);
		/* POV-Ray's frequency step wraps with 1.00001, so 1.0 stays 1.0 */
		v = fmod(v * p->frequency + p->phase, 1.00001);
		if (v < 0)
			v -= floor(v);
		return colour_map(p, v);
	}
	case PAT_IMAGE_MAP:
		return image_map_eval(p->image, q);
	default:
		return p->colour;
	}
}

static bool colour_transmits(Colour c)
{
	return c.f != 0 || c.t != 0;
}

bool pigment_can_transmit(const Pigment *p)
{
	if (!p)
		return false;
	switch (p->kind) {
	case PAT_SOLID:
		return colour_transmits(p->colour);
	case PAT_GRADIENT:
		for (int i = 0; i < p->nmap; i++)
			if (colour_transmits(p->map[i].colour))
				return true;
		return false;
	case PAT_IMAGE_MAP:
		return image_map_can_transmit(p->image);
	default:
		for (int i = 0; i < 3; i++)
			if (p->sub[i] && pigment_can_transmit(p->sub[i]))
				return true;
		return false;
	}
}
