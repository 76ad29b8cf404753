/* pattern.c: POV-Ray 3.7's patterns, warps and wave shapes.
 *
 * A pattern turns a point into a number, usually in [0,1], in three steps
 * (pov-semantics §9.3): the point goes through the pigment's warps and
 * transforms, outermost first, into pattern space (pattern_warp); the
 * pattern function gives a raw value; frequency, phase and the wave type
 * shape it (pattern_eval). The colour map lookup is pigment.c's.
 *
 * Each pattern is written from POV-Ray's definition, keeping the order of
 * its arithmetic where the picture depends on the last bit (noise-based
 * patterns feed colour maps with sharp steps). A pigment's own turbulence
 * is its innermost warp; marble, wood, agate and the spirals also read it
 * to add turbulence to their value instead of (marble, wood) or besides
 * displacing the point, as POV-Ray does. Everything here is a pure
 * function of the point and the pigment, except slope and aoi, which also
 * read the hit the tracer is shading (its normal, point and ray: see
 * pattern_hit_enter), as POV-Ray's read its Intersection and Ray.
 */
#include <math.h>
#include <stdlib.h>
#include <stdint.h>
#include <pthread.h>
#include "appearance/pattern.h"
/* the per-hit functions are marked hot: the compiler keeps them together
 * (.text.hot), which saves instruction-cache misses in a textured scene */
#if defined(__GNUC__)
#define HOT __attribute__((hot))
#else
#define HOT
#endif
#include "appearance/noise.h"
#include "appearance/image_map.h"
#include "appearance/pavement.h"
#include "geometry/function.h"
#include "appearance/pigment.h"

#define EPS 1e-10
#define PI 3.1415926535897932384626
#define MAX_WAVES 1000

static int default_noise = 2;
static int nwaves = 10;
static Vec3 wave_src[MAX_WAVES];
static double wave_freq[MAX_WAVES];

void pattern_set_globals(int noise_generator, int number_of_waves)
{
	noise_init();
	default_noise = noise_generator >= 1 && noise_generator <= 3 ? noise_generator : 2;
	if (number_of_waves < 1)
		number_of_waves = 1;
	if (number_of_waves > MAX_WAVES)
		number_of_waves = MAX_WAVES;
	nwaves = number_of_waves;
	/* POV-Ray's Initialize_Waves: sources from the vector noise along x,
	 * frequencies from its linear congruential sequence */
	unsigned s = (unsigned)-560851967;
	for (int i = 0; i < nwaves; i++) {
		wave_src[i] = v3norm(noise_vec(v3((double)i, 0, 0)));
		s = s * 1812433253u + 12345u;
		wave_freq[i] = (double)((int)(s >> 16) & 0x7FFF) * 0.000030518509476 + 0.01;
	}
}

int pattern_waves(const Vec3 **sources, const double **frequencies)
{
	*sources = wave_src;
	*frequencies = wave_freq;
	return nwaves;
}

int pattern_noise_generator(const Pigment *p)
{
	return p && p->noise_generator ? p->noise_generator : default_noise;
}

static int gen(const Pigment *p)
{
	return p->noise_generator ? p->noise_generator : default_noise;
}

/* ---- warps ------------------------------------------------------------ */

/* The mapping warps put their (u, v, distance) either as (x, y, z) or, for
 * another orientation, rotated the way POV-Ray's warps do. */
static Vec3 orient(Vec3 o, double x, double y, double z)
{
	if (o.x == 0.0 && o.y == 0.0 && o.z == 1.0)
		return v3(x, y, z);
	return v3(o.x * z + o.y * x + o.z * x,
	          o.x * y + o.y * -z + o.z * y,
	          o.x * -x + o.y * y + o.z * z);
}

/* angle of (x, z) from +x, in turns [0,1) */
static double turns(double x, double z, double len)
{
	double theta;
	if (z == 0.0)
		theta = x > 0 ? 0.0 : PI;
	else {
		theta = acos(x / len);
		if (z < 0.0)
			theta = 2 * PI - theta;
	}
	return theta;
}

static Vec3 warp_planar(const Warp *w, Vec3 p)
{
	return orient(w->orientation, p.x, p.y, w->plane_offset);
}

static Vec3 warp_cylindrical(const Warp *w, Vec3 p)
{
	double len = sqrt(p.x * p.x + p.z * p.z);
	if (len == 0.0)
		return p;
	double theta = turns(p.x, p.z, len) / (2 * PI);
	if (w->dist_exp == 1.0)
		theta *= len;
	else if (w->dist_exp != 0.0)
		theta *= pow(len, w->dist_exp);
	return orient(w->orientation, theta, p.y, len);
}

static Vec3 warp_spherical(const Warp *w, Vec3 p)
{
	double dist = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
	if (dist == 0.0)
		return p;
	double x = p.x / dist, y = p.y / dist, z = p.z / dist;
	double phi = 0.5 + asin(y) / PI;
	double len = sqrt(x * x + z * z), theta = 0;
	if (len != 0.0)
		theta = turns(x, z, len) / (2 * PI);
	if (w->dist_exp == 1.0) {
		theta *= dist;
		phi *= dist;
	} else if (w->dist_exp != 0.0) {
		theta *= pow(dist, w->dist_exp);
		phi *= pow(dist, w->dist_exp);
	}
	return orient(w->orientation, theta, phi, dist);
}

static Vec3 warp_toroidal(const Warp *w, Vec3 p)
{
	double x = p.x, y = p.y, z = p.z;
	double len = sqrt(x * x + z * z);
	if (len == 0.0)
		return p;
	double theta = 0.0 - turns(x, z, len);
	x = len - w->major_radius;
	len = sqrt(x * x + y * y);
	double phi = acos(-x / len);
	if (y > 0.0)
		phi = 2 * PI - phi;
	theta /= -(2 * PI);
	phi /= 2 * PI;
	if (w->dist_exp == 1.0) {
		theta *= len;
		phi *= len;
	} else if (w->dist_exp != 0.0) {
		theta *= pow(len, w->dist_exp);
		phi *= pow(len, w->dist_exp);
	}
	return orient(w->orientation, theta, phi, len);
}

static double comp(Vec3 v, int i)
{
	return i == 0 ? v.x : i == 1 ? v.y : v.z;
}

static void set_comp(Vec3 *v, int i, double a)
{
	if (i == 0) v->x = a;
	else if (i == 1) v->y = a;
	else v->z = a;
}

static Vec3 warp_repeat(const Warp *w, Vec3 p)
{
	/* POV-Ray keeps the block number in single precision */
	float blk = (float)floor(comp(p, w->axis) / w->width);
	Vec3 r = p;
	set_comp(&r, w->axis, comp(p, w->axis) - blk * w->width);
	if ((int)blk & 1) {
		r = v3(r.x * w->flip.x, r.y * w->flip.y, r.z * w->flip.z);
		if (comp(w->flip, w->axis) < 0)
			set_comp(&r, w->axis, w->width + comp(r, w->axis));
	}
	return v3(r.x + blk * w->offset.x, r.y + blk * w->offset.y, r.z + blk * w->offset.z);
}

static int block(double a, double rep)
{
	return rep >= EPS ? (int)floor(a / rep) : 0;
}

static Vec3 warp_black_hole(const Warp *w, Vec3 p)
{
	Vec3 c = w->centre;
	if (w->bh_repeat) {
		int bx = block(p.x, w->repeat_vec.x), by = block(p.y, w->repeat_vec.y),
		    bz = block(p.z, w->repeat_vec.z);
		if (w->uncertain) {
			int seed = noise_hash3(bx, by, bz);
			c.x += noise_rand((size_t)seed) * w->uncertainty.x;
			c.y += noise_rand((size_t)seed + 1) * w->uncertainty.y;
			c.z += noise_rand((size_t)seed + 2) * w->uncertainty.z;
		}
		c.x += w->repeat_vec.x * bx;
		c.y += w->repeat_vec.y * by;
		c.z += w->repeat_vec.z * bz;
	}
	Vec3 d = v3sub(p, c);
	double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
	if (len >= w->radius)
		return p;
	len = (w->radius - len) / w->radius;
	double s = pow(len, w->falloff) * w->strength;
	if (s > 1.0)
		s = 1.0;
	d = v3scale(d, w->inverse ? -s : s);
	return v3add(p, d);
}

static Vec3 warp_turb(const Warp *w, Vec3 p)
{
	/* agate's turbulence holds only octaves, omega and lambda */
	if (w->turb.x == 0 && w->turb.y == 0 && w->turb.z == 0)
		return p;
	Vec3 t = noise_turb_vec(p, w->octaves, w->omega, w->lambda);
	return v3(p.x + t.x * w->turb.x, p.y + t.y * w->turb.y, p.z + t.z * w->turb.z);
}

/* pattern_warp from warp `from` on: every warp kind (the inline part in
 * pattern.h has done the transforms before it) */
Vec3 pattern_warp_rest(const Pigment *p, int from, Vec3 q)
{
	for (int i = from; i < p->nwarps; i++) {
		const Warp *w = &p->warps[i];
		switch (w->kind) {
		case WARP_TRANSFORM: q = mat_point(&w->xf->inv, q); break;
		case WARP_CLASSIC_TURB:
			/* marble and wood add their turbulence to the value instead */
			if (p->kind == PAT_MARBLE || p->kind == PAT_WOOD)
				break;
			q = warp_turb(w, q);
			break;
		case WARP_TURB: q = warp_turb(w, q); break;
		case WARP_REPEAT: q = warp_repeat(w, q); break;
		case WARP_BLACK_HOLE: q = warp_black_hole(w, q); break;
		case WARP_PLANAR: q = warp_planar(w, q); break;
		case WARP_CYLINDRICAL: q = warp_cylindrical(w, q); break;
		case WARP_SPHERICAL: q = warp_spherical(w, q); break;
		case WARP_TOROIDAL: q = warp_toroidal(w, q); break;
		case WARP_CUBIC: break;
		}
	}
	return v3(pattern_clamp(q.x), pattern_clamp(q.y), pattern_clamp(q.z));
}

/* ---- patterns --------------------------------------------------------- */

/* the classic turbulence, when it is the innermost warp */
static const Warp *classic(const Pigment *p)
{
	if (p->nwarps && p->warps[p->nwarps - 1].kind == WARP_CLASSIC_TURB)
		return &p->warps[p->nwarps - 1];
	return NULL;
}

static double turb_value(const Pigment *p, Vec3 q)
{
	const Warp *t = classic(p);
	return t ? t->turb.x * noise_turb(q, t->octaves, t->omega, t->lambda, gen(p)) : 0.0;
}

/* POV-Ray's density clip: 1 - r inside [0,1], 1 below, 0 above */
static double clip_density(double r)
{
	return r < 0.0 ? 1.0 : r > 1.0 ? 0.0 : 1.0 - r;
}

/* floor(a) as an int the way POV-Ray converts it (x86: INT_MIN out of range) */
static int ifloor(double a)
{
	double f = floor(a);
	if (!(f > -2147483649.0 && f < 2147483648.0))
		return (int)0x80000000u;
	return (int)f;
}

static double agate(const Pigment *p, Vec3 q)
{
	const Warp *t = classic(p);
	double turb = p->agate_turb * (t ? noise_turb(q, t->octaves, t->omega, t->lambda, gen(p))
	                                 : noise_turb(q, 6, 0.5, 2, gen(p)));
	double v = 0.5 * (noise_cycloidal(1.3 * turb + 1.1 * q.z) + 1.0);
	if (v < 0.0)
		return 0.0;
	v = v < 1.0 ? v : 1.0;
	return pow(v, 0.77);
}

static double frac_pos(double a)
{
	/* a - (int)a, wrapped into [0,1) as POV-Ray's brick does */
	double f = a - (double)(long long)a;
	return f < 0.0 ? f + 1.0 : f;
}

static double brick(const Pigment *p, Vec3 q)
{
	/* POV-Ray stores the mortar less 2e-10 in single precision */
	double m = (double)(float)(p->mortar - EPS * 2.0);
	double fudge = EPS + m;
	double x = q.x + fudge, y = q.y + fudge, z = q.z + fudge;
	double w = p->brick_size.x, h = p->brick_size.y, d = p->brick_size.z;
	if (frac_pos(y / h) <= m / h)
		return 0.0;
	double row = frac_pos((y / h) * 0.5);
	if (frac_pos(x / w) <= m / w && row <= 0.5) return 0.0;
	if (frac_pos(x / w + 0.5) <= m / w && row > 0.5) return 0.0;
	if (frac_pos(z / d) <= m / d && row > 0.5) return 0.0;
	if (frac_pos(z / d + 0.5) <= m / d && row <= 0.5) return 0.0;
	return 1.0;
}

static double checker(Vec3 q)
{
	/* the parity of a sum of floors, exact far from the origin too */
	double s = floor(q.x + EPS) + floor(q.y + EPS) + floor(q.z + EPS);
	return fabs(fmod(s, 2.0)) == 1.0 ? 1.0 : 0.0;
}

static double hexagon(Vec3 q)
{
	double x = fabs(q.x);
	double z = q.z < 0.0 ? 5.196152424 - fabs(q.z) : q.z;
	if (!isfinite(x) || !isfinite(z))
		return 0;
	double xs = x / 0.5, zs = z / 0.866025404;
	xs -= floor(xs / 6.0) * 6.0;
	zs -= floor(zs / 6.0) * 6.0;
	int xm = (int)floor(xs) % 6, zm = (int)floor(zs) % 6;
	switch (xm) {
	case 0: case 5:
		return zm == 0 || zm == 5 ? 0 : zm <= 2 ? 1 : 2;
	case 2: case 3:
		return zm <= 1 ? 2 : zm <= 3 ? 0 : 1;
	default: {
		double xl = xs - xm, zl = zs - zm;
		if ((xm + zm) % 2 == 1)
			xl = 1.0 - xl;
		if (xl == 0.0)
			xl = 0.0001;
		if (zl / xl < 1.0)
			return zm == 0 || zm == 3 ? 0 : zm == 2 || zm == 5 ? 1 : 2;
		return zm == 0 || zm == 3 ? 2 : zm == 2 || zm == 5 ? 0 : 1;
	}
	}
}

static double square(Vec3 q)
{
	int x = ifloor(q.x) & 1, z = ifloor(q.z) & 1;
	return x ? (z ? 2.0 : 3.0) : (z ? 1.0 : 0.0);
}

static double cubic(Vec3 q)
{
	double x = q.x, y = q.y, z = q.z, ax = fabs(x), ay = fabs(y), az = fabs(z);
	if (x >= 0 && x >= ay && x >= az) return 0.0;
	if (y >= 0 && y >= ax && y >= az) return 1.0;
	if (z >= 0 && z >= ax && z >= ay) return 2.0;
	if (x < 0 && x <= -ay && x <= -az) return 3.0;
	if (y < 0 && y <= -ax && y <= -az) return 4.0;
	return 5.0;
}

static double triangular(Vec3 q)
{
	const double r3 = 1.7320508075688772935274463415059, r3_2 = 0.86602540378443864676372317075294;
	double xs = q.x - 3.0 * floor(q.x / 3.0);
	double zs = q.z - r3 * floor(q.z / r3);
	int a = (int)floor(xs);
	xs -= a;
	int b = zs < r3_2 ? 0 : 1;
	if (b)
		zs = r3 - zs;
	double k = 1.0 - xs, v = 1.0;
	if (xs != 0.0 && k != 0.0) {
		int c = (zs / xs < r3 ? 1 : 0) + (zs / k < r3 ? 2 : 0);
		v = c == 3 ? 0.0 : c == 2 ? 1.0 : 3.0;
	}
	int mask = (int)v;
	v = (mask & 1) ? fmod(v + 2.0 * a, 6.0) : fmod(6.0 + v - 2.0 * a, 6.0);
	if (b)
		v = 5.0 - v;
	return v;
}

static double cells(Vec3 q)
{
	int h = noise_hash3(ifloor(q.x + EPS), ifloor(q.y + EPS), ifloor(q.z + EPS));
	double v = noise_rand((size_t)h);
	return v < 1.0 ? v : 1.0;
}

/* crackle: the 81 cells within a "knight move" of the point's cell */
static double crackle_dist(const Pigment *p, Vec3 d)
{
	double m = p->crackle_metric;
	if (m == 2)
		return d.x * d.x + d.y * d.y + d.z * d.z;
	if (m == 1)
		return fabs(d.x) + fabs(d.y) + fabs(d.z);
	return pow(fabs(d.x), m) + pow(fabs(d.y), m) + pow(fabs(d.z), m);
}

static double crackle(const Pigment *p, Vec3 q)
{
	int fx = ifloor(q.x - EPS), fy = ifloor(q.y - EPS), fz = ifloor(q.z - EPS);
	Vec3 pts[81];
	int n = 0;
	for (int ax = -2; ax <= 2; ax++)
		for (int ay = -2; ay <= 2; ay++)
			for (int az = -2; az <= 2; az++) {
				if ((abs(ax) == 2) + (abs(ay) == 2) + (abs(az) == 2) > 1)
					continue;
				int cx = fx + ax, cy = fy + ay, cz = fz + az;
				size_t seed = (size_t)noise_hash3(cx, cy, cz);
				pts[n++] = v3(cx + noise_rand(seed), cy + noise_rand(seed + 1),
				              cz + noise_rand(seed + 2));
			}
	/* the three nearest, kept sorted: m1 <= m2 <= m3 */
	double m1 = crackle_dist(p, v3sub(pts[0], q));
	double m2 = crackle_dist(p, v3sub(pts[1], q));
	double m3 = crackle_dist(p, v3sub(pts[2], q)), t;
	int best = 0;
	if (m2 < m1) { t = m1; m1 = m2; m2 = t; best = 1; }
	if (m3 < m1) { t = m1; m1 = m3; m3 = t; best = 2; }
	if (m3 < m2) { t = m2; m2 = m3; m3 = t; }
	for (int i = 3; i < 81; i++) {
		double s = crackle_dist(p, v3sub(pts[i], q));
		if (s < m1) {
			m3 = m2;
			m2 = m1;
			m1 = s;
			best = i;
		} else if (s < m2) {
			m3 = m2;
			m2 = s;
		} else if (s < m3) {
			m3 = s;
		}
	}
	double metric = p->crackle_metric, off = p->crackle_offset;
	if (off != 0) {
		double o = metric == 2 ? off * off : metric == 1 ? off : pow(off, metric);
		m1 += o;
		m2 += o;
		m3 += o;
	}
	Vec3 f = p->crackle_form;
	if (p->crackle_solid)
		t = noise(pts[best], gen(p));
	else if (metric == 2)
		t = f.x * sqrt(m1) + f.y * sqrt(m2) + f.z * sqrt(m3);
	else if (metric == 1)
		t = f.x * m1 + f.y * m2 + f.z * m3;
	else
		t = f.x * pow(m1, 1.0 / metric) + f.y * pow(m2, 1.0 / metric) + f.z * pow(m3, 1.0 / metric);
	return t > 1.0 ? 1.0 : t < 0.0 ? 0.0 : t;
}

static double granite(const Pigment *p, Vec3 q)
{
	int g = gen(p);
	double sum = 0.0, freq = 1.0, n[6];
	Vec3 t1 = v3scale(q, 4.0), t2[6];
	for (int i = 0; i < 6; freq *= 2.0, i++)
		t2[i] = v3scale(t1, freq);
	/* the six noises are independent: several at a time */
	noise_many(t2, 6, g, n);
	/* t / 2^i as t * 2^-i: the same value, without the divisions */
	double inv = 1.0;
	for (int i = 0; i < 6; inv *= 0.5, i++) {
		double t;
		if (g == 1) {
			t = fabs(0.5 - n[i]);
		} else {
			t = fabs(1.0 - 2.0 * n[i]);
			if (t > 0.5)
				t = 0.5;
		}
		sum += t * inv;
	}
	return sum;
}

static double leopard(Vec3 q)
{
	double v = (sin(q.x) + sin(q.y) + sin(q.z)) / 3.0;
	return v * v;
}

double pattern_quilt_cubic(double t, double p1, double p2)
{
	double it = 1 - t, it2 = it * it, t2 = t * t, t3 = t * t2;
	return (t3 + 3.0 * t * it2 * p1 + 3.0 * t2 * it * p2) * 1.154700538;
}

/* POV-Ray's FLOOR: floor mirrored so that -0.5 gives -1 */
double pattern_floor(double a)
{
	return a >= 0.0 ? floor(a) : (0.0 - floor(0.0 - a) - 1.0);
}

static double quilted(const Pigment *p, Vec3 q)
{
	Vec3 v = v3(q.x - pattern_floor(q.x) - 0.5, q.y - pattern_floor(q.y) - 0.5, q.z - pattern_floor(q.z) - 0.5);
	double t = sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
	t = pattern_quilt_cubic(t, p->control0, p->control1);
	v = v3scale(v, t);
	return (fabs(v.x) + fabs(v.y) + fabs(v.z)) / 3.0;
}

static double radial(Vec3 q)
{
	if (fabs(q.x) < 0.001 && fabs(q.z) < 0.001)
		return 0.25;
	return 0.25 + (atan2(q.x, q.z) + PI) / (2 * PI);
}

static double ripples(const Pigment *p, Vec3 q)
{
	double sum = 0.0;
	for (int i = 0; i < nwaves; i++) {
		Vec3 d = v3sub(q, wave_src[i]);
		double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
		if (len == 0.0)
			len = 1.0;
		sum += noise_cycloidal(len * p->frequency + p->phase);
	}
	return 0.5 * (1.0 + sum / (double)nwaves);
}

static double waves(const Pigment *p, Vec3 q)
{
	double sum = 0.0;
	for (int i = 0; i < nwaves; i++) {
		Vec3 d = v3sub(q, wave_src[i]);
		double len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
		if (len == 0.0)
			len = 1.0;
		sum += noise_cycloidal(len * p->frequency * wave_freq[i] + p->phase) / wave_freq[i];
	}
	return 0.2 * (2.5 + sum / (double)nwaves);
}

static double spiral_angle(double x, double y, double rad)
{
	if (rad == 0.0)
		return 0.0;
	return x < 0.0 ? 3.0 * (PI / 2) - asin(y / rad) : (PI / 2) + asin(y / rad);
}

static double spiral1(const Pigment *p, Vec3 q)
{
	double turb = turb_value(p, q);
	double rad = sqrt(q.x * q.x + q.y * q.y);
	double phi = spiral_angle(q.x, q.y, rad);
	return q.z + rad + (double)p->arms * phi / (2 * PI) + turb;
}

static double spiral2(const Pigment *p, Vec3 q)
{
	double turb = turb_value(p, q);
	double rad = sqrt(q.x * q.x + q.y * q.y);
	double phi = spiral_angle(q.x, q.y, rad);
	turb = noise_triangle(q.z + rad + (double)p->arms * phi / (2 * PI) + turb);
	return noise_triangle(rad) + turb;
}

static double wood(const Pigment *p, Vec3 q)
{
	const Warp *t = classic(p);
	double px = 0, py = 0;
	if (t) {
		Vec3 wt = noise_turb_vec(q, t->octaves, t->omega, t->lambda);
		px = noise_cycloidal((q.x + wt.x) * t->turb.x);
		py = noise_cycloidal((q.y + wt.y) * t->turb.y);
	}
	px += q.x;
	py += q.y;
	return sqrt(px * px + py * py);
}

static double wrinkles(const Pigment *p, Vec3 q)
{
	int g = gen(p);
	double lambda = 2.0, omega = 0.5, v, n[10];
	Vec3 t[10];
	t[0] = q;
	for (int i = 1; i < 10; i++) {
		t[i] = v3scale(q, lambda);
		lambda *= 2.0;
	}
	/* the ten noises are independent: several at a time */
	noise_many(t, 10, g, n);
	for (int i = 0; i < 10; i++) {
		if (g > 1) {
			n[i] = n[i] * 2.0 - 0.5;
			n[i] = n[i] < 0 ? 0 : n[i] > 1 ? 1 : n[i];
		}
	}
	v = n[0];
	for (int i = 1; i < 10; i++) {
		v += omega * n[i];
		omega *= 0.5;
	}
	return v / 2.0;
}

/* fractals: the colour of an escaping or of a captured orbit */
static double fractal_exterior(const Pigment *p, int iters, double a, double b)
{
	double f = p->efactor;
	switch (p->exterior_type) {
	case 0: return f;
	case 1: return (double)iters / (double)p->iterations;
	case 2: return a * f;
	case 3: return b * f;
	case 4: return a * a * f;
	case 5: return b * b * f;
	case 6: return sqrt(a * a + b * b) * f;
	case 7: return (double)(iters % (unsigned)f) / f;
	case 8: return (double)(iters % (unsigned)(1 + f)) / f;
	}
	return 0;
}

static double fractal_interior(const Pigment *p, double a, double b, double mindist2)
{
	double f = p->ifactor;
	switch (p->interior_type) {
	case 0: return f;
	case 1: return sqrt(mindist2) * f;
	case 2: return a * f;
	case 3: return b * f;
	case 4: return a * a * f;
	case 5: return b * b * f;
	case 6: return a * a + b * b * f;   /* sic: POV-Ray's precedence */
	}
	return 0;
}

/* The signed binomial coefficients of (a + bi)^n, n up to 33: entry k of
 * row n is C(n, k) times the sign i^k contributes (negative when bit 1 of
 * k is set), so the real part sums the even k and the imaginary part the
 * odd k (POV-Ray's BinomialCoefficients). */
#define FRACTAL_MAX_EXPONENT 33
static int binomial[FRACTAL_MAX_EXPONENT + 1][FRACTAL_MAX_EXPONENT + 1];
static pthread_once_t binomial_once = PTHREAD_ONCE_INIT;

static void binomial_init(void)
{
	for (int n = 0; n <= FRACTAL_MAX_EXPONENT; n++) {
		binomial[n][0] = binomial[n][n] = 1;
		for (int k = 1; k < n; k++)
			binomial[n][k] = binomial[n - 1][k - 1] + binomial[n - 1][k];
	}
	for (int n = 1; n <= FRACTAL_MAX_EXPONENT; n++)
		for (int k = 1; k <= n; k++)
			if (k & 2)
				binomial[n][k] = -binomial[n][k];
}

/* mandel and julia: z <- z^n + c, for n = 2 (the classic), 3, 4 in closed
 * form and 5..33 by the binomial sum, each as POV-Ray writes it (the
 * rounding decides the picture near the set's edge). */
static double mandel_julia(const Pigment *p, Vec3 q, bool julia)
{
	double a = q.x, b = q.y, a2 = a * a, b2 = b * b;
	double cr = julia ? p->julia_x : q.x, ci = julia ? p->julia_y : q.y;
	double mindist2 = a2 + b2;
	int n = p->fractal_exponent;
	const int *bc = NULL;
	if (n > 4) {
		pthread_once(&binomial_once, binomial_init);
		bc = binomial[n];
	}
	for (int col = 0; col < p->iterations; col++) {
		if (n == 3) {
			b = 3.0 * a2 * b - b2 * b + ci;
			a = a2 * a - 3.0 * a * b2 + cr;
		} else if (n == 4) {
			b = 4.0 * (a2 * a * b - a * b2 * b) + ci;
			a = a2 * a2 - 6.0 * a2 * b2 + b2 * b2 + cr;
		} else if (bc) {
			double na = pow(a, n);
			for (int k = 2; k <= n; k += 2)
				na += bc[k] * pow(a, n - k) * pow(b, k);
			double nb = 0;
			for (int k = 1; k <= n; k += 2)
				nb += bc[k] * pow(a, n - k) * pow(b, k);
			a = na + cr;
			b = nb + ci;
		} else {
			b = 2.0 * a * b + ci;
			a = a2 - b2 + cr;
		}
		a2 = a * a;
		b2 = b * b;
		double d2 = a2 + b2;
		if (d2 < mindist2)
			mindist2 = d2;
		if (d2 > 4.0)
			return fractal_exterior(p, col, a, b);
	}
	return fractal_interior(p, a, b, mindist2);
}

/* The magnet fractals: z <- ((z^2 + c - 1) / (2z + c - 2))^2 (type 1) or
 * ((z^3 + 3(c-1)z + (c-1)(c-2)) / (3z^2 + 3(c-2)z + (c-1)(c-2) + 1))^2
 * (type 2); the mandel forms start at z = 0 with c the point, the julia
 * forms at z = the point with a fixed c. */
static double magnet(const Pigment *p, Vec3 q, int type, bool julia)
{
	double cr = julia ? p->julia_x : q.x, ci = julia ? p->julia_y : q.y;
	double a = 0, b = 0, a2 = 0, b2 = 0, mindist2 = 10000;
	if (julia) {
		a = q.x;
		b = q.y;
		a2 = a * a;
		b2 = b * b;
		mindist2 = a2 + b2;
	}
	double c1r = cr - 1, c2r = cr - 2;
	double c1c2r = c1r * c2r - ci * ci, c1c2i = (c1r + c2r) * ci;
	for (int col = 0; col < p->iterations; col++) {
		double t1r, t1i, t2r, t2i;
		if (type == 1) {
			t1r = a2 - b2 + cr - 1;
			t1i = 2 * a * b + ci;
			t2r = 2 * a + cr - 2;
			t2i = 2 * b + ci;
		} else {
			t1r = a2 * a - 3 * a * b2 + 3 * (a * c1r - b * ci) + c1c2r;
			t1i = 3 * a2 * b - b2 * b + 3 * (a * ci + b * c1r) + c1c2i;
			t2r = 3 * (a2 - b2) + 3 * (a * c2r - b * ci) + c1c2r + 1;
			t2i = 6 * a * b + 3 * (a * ci + b * c2r) + c1c2i;
		}
		double t = t2r * t2r + t2i * t2i;
		a = (t1r * t2r + t1i * t2i) / t;
		b = (t1i * t2r - t1r * t2i) / t;
		b2 = b * b;
		b = 2 * a * b;
		a = a * a - b2;
		a2 = a * a;
		b2 = b * b;
		double d2 = a2 + b2;
		if (d2 < mindist2)
			mindist2 = d2;
		t1r = a - 1;
		if (d2 > 10000.0 || t1r * t1r + b2 < 1 / 10000.0)
			return fractal_exterior(p, col, a, b);
	}
	return fractal_interior(p, a, b, mindist2);
}

/* One sample of a df3 grid, scaled to [0,1]. */
static double df3_at(const DensityFile *d, int x, int y, int z)
{
	size_t i = ((size_t)z * (size_t)d->sy + (size_t)y) * (size_t)d->sx + (size_t)x;
	const unsigned char *b = d->data + i * (size_t)d->bytes;
	switch (d->bytes) {
	case 4: return (double)((uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3]) /
	               4294967295.0;
	case 2: return (double)((unsigned)b[0] << 8 | b[1]) / 65535.0;
	default: return b[0] / 255.0;
	}
}

/* The cubic through four samples at t in [0,1] between the middle two, in
 * single precision as POV-Ray computes it. */
static float cubic4(float t, float fa, float fb, float fc, float fd)
{
	float b = (fc - fa) * 0.5f, d = (fd - fb) * 0.5f;
	float e = 2.0f * (fb - fc) + b + d, f = -3.0f * (fb - fc) - 2.0f * b - d;
	return ((e * t + f) * t + b) * t + fb;
}

/* A neighbour index: POV-Ray's unsigned arithmetic wraps i = -1 to
 * 2^64 - 1 before the modulo (which is n - 1 for a power-of-two n). */
static int wrap_index(long i, int n)
{
	return (int)((uint64_t)(int64_t)i % (uint64_t)n);
}

static double density_tricubic(const DensityFile *d, double xx, double yy, double zz)
{
	int x1 = (int)xx, y1 = (int)yy, z1 = (int)zz;
	xx -= floor(xx);
	yy -= floor(yy);
	zz -= floor(zz);
	int k[4];
	for (int i = 0; i < 4; i++)
		k[i] = wrap_index((long)z1 + i - 1, d->sz);
	float m[4][4];
	for (int i = 0; i < 4; i++) {
		int ii = wrap_index((long)x1 + i - 1, d->sx);
		for (int j = 0; j < 4; j++) {
			int jj = wrap_index((long)y1 + j - 1, d->sy);
			m[i][j] = cubic4((float)zz, (float)df3_at(d, ii, jj, k[0]), (float)df3_at(d, ii, jj, k[1]),
			                 (float)df3_at(d, ii, jj, k[2]), (float)df3_at(d, ii, jj, k[3]));
		}
	}
	for (int i = 0; i < 4; i++)
		m[0][i] = cubic4((float)yy, m[i][0], m[i][1], m[i][2], m[i][3]);
	return cubic4((float)xx, m[0][0], m[0][1], m[0][2], m[0][3]);
}

/* POV-Ray's density_file pattern: 0 outside [0,1)^3; inside, the nearest
 * sample, the trilinear blend of the eight around or the tricubic one of
 * the 64 around (wrapping at the faces, as POV-Ray does); never below 0. */
static double density_file(const Pigment *p, Vec3 q)
{
	const DensityFile *d = p->df3;
	if (!d || !d->sx || !d->sy || !d->sz)
		return 0.0;
	if (!(q.x >= 0 && q.x < 1 && q.y >= 0 && q.y < 1 && q.z >= 0 && q.z < 1))
		return 0.0;
	double xx = q.x * d->sx, yy = q.y * d->sy, zz = q.z * d->sz;
	int x1 = (int)xx, y1 = (int)yy, z1 = (int)zz;
	if (p->df3_interpolate >= 2) {
		double v = density_tricubic(d, xx, yy, zz);
		return v < 0 ? 0 : v;
	}
	if (p->df3_interpolate == 0) {
		if (x1 >= d->sx || y1 >= d->sy || z1 >= d->sz)
			return 0.0;
		return df3_at(d, x1, y1, z1);
	}
	int x2 = (x1 + 1) % d->sx, y2 = (y1 + 1) % d->sy, z2 = (z1 + 1) % d->sz;
	xx -= floor(xx);
	yy -= floor(yy);
	zz -= floor(zz);
	double xi = 1 - xx, yi = 1 - yy;
	double f111 = df3_at(d, x1, y1, z1), f112 = df3_at(d, x2, y1, z1);
	double f121 = df3_at(d, x1, y2, z1), f122 = df3_at(d, x2, y2, z1);
	double f211 = df3_at(d, x1, y1, z2), f212 = df3_at(d, x2, y1, z2);
	double f221 = df3_at(d, x1, y2, z2), f222 = df3_at(d, x2, y2, z2);
	return ((f111 * xi + f112 * xx) * yi + (f121 * xi + f122 * xx) * yy) * (1 - zz) +
	       ((f211 * xi + f212 * xx) * yi + (f221 * xi + f222 * xx) * yy) * zz;
}

static _Thread_local PatternHit *cur_hit;

PatternHit *pattern_hit_enter(PatternHit *h)
{
	PatternHit *prev = cur_hit;
	cur_hit = h;
	return prev;
}

void pattern_hit_leave(PatternHit *prev)
{
	cur_hit = prev;
}

void pattern_hit_normal(Vec3 n)
{
	if (cur_hit)
		cur_hit->normal = n;
}

/* A value wrapped into [0,1), 1 itself kept just below the top rather than
 * wrapped to the bottom of the map. */
static double slope_wrap(double v)
{
	if (v >= 1.0 && v - 1.0 < EPS)
		return v - EPS;
	return v < 0.0 ? 1.0 + fmod(v, 1.0) : fmod(v, 1.0);
}

/* slope_pattern: the arcsine of the normal's component along the slope
 * direction (or towards the point_at point) scaled to [0,1], through the
 * optional low/high range, mixed by weight with the point's altitude
 * along its own direction (through its range) and wrapped into [0,1). */
static double slope(const Pigment *p, Vec3 q)
{
	const SlopeSpec *s = p->slope;
	const PatternHit *h = cur_hit;
	if (!h)
		return 0.0;
	double a;
	if (s->point_at)
		a = v3dot(h->normal, v3norm(v3sub(s->dir, h->p)));
	else
		a = v3dot(h->normal, s->dir);
	a = a > 1.0 ? 1.0 : a < -1.0 ? -1.0 : a;
	a = asin(a) / PI * 2;
	a = (a + 1.0) * 0.5;
	if (s->range != 0.0)
		a = (a - s->lo) / s->range;
	if (s->alt_len == 0.0) {
		if (a == 1.0)
			return a - EPS;
		return a < 0.0 ? 1.0 + fmod(a, 1.0) : fmod(a, 1.0);
	}
	double b = v3dot(q, s->alt);
	if (s->alt_range != 0.0)
		b = (b - s->alt_lo) / s->alt_range;
	return slope_wrap(s->dir_len * a + s->alt_len * b);
}

/* aoi_pattern: the angle between the normal and the ray, over pi. */
static double aoi(void)
{
	const PatternHit *h = cur_hit;
	if (!h)
		return 0.0;
	double c = v3dot(v3norm(h->normal), v3norm(h->dir));
	c = c > 1.0 ? 1.0 : c < -1.0 ? -1.0 : c;
	return acos(c) / PI;
}

/* ---- tiling: POV-Ray 3.7's tilings of the x-z plane ----
 *
 * Each tiling folds the point by the tiling's symmetries (translations,
 * mirrors) into one fundamental piece, where the value is the distance to
 * the tile's edge scaled to 0 at the edge and 1 at the centre (1 - that,
 * as POV-Ray has it: 0 at the centre), each kind of tile in its own band
 * of the value. */

#define SQRT3 1.7320508075688772935
#define SQRT3_2 0.86602540378443864676
#define SQRT2 1.4142135623730950488
#define SQRT2_2 0.70710678118654752440

static double tiling_square(Vec3 q)
{
	double x = fabs(q.x), z = fabs(q.z);
	x = 2 * fabs(x - floor(x) - 0.5);
	z = 2 * fabs(z - floor(z) - 0.5);
	return fmax(x, z);
}

static double tiling_hexagon(Vec3 q)
{
	double x = q.x + 0.5, z = q.z;
	x -= 3.0 * floor(x / 3.0);
	z -= SQRT3 * floor(z / SQRT3);
	/* the cell [0,3) x [0,sqrt3): fold it onto [0,1.5] x [0,sqrt3/2] */
	if (z > SQRT3_2)
		z = SQRT3 - z;
	if (x > 1.5) {
		x -= 1.5;
		z = SQRT3_2 - z;
	}
	/* the lower left corner belongs to the neighbouring hexagon */
	if (SQRT3 * x + z < SQRT3_2) {
		x = 0.5 - x;
		z = SQRT3_2 - z;
	}
	if (x > 1.0)
		x = 2.0 - x;
	double a = fmax(1.0 - z / SQRT3_2, 1.0 - (SQRT3 * x + z - SQRT3_2) / SQRT3);
	return fmax(0.0, fmin(1.0, a));
}

static double tiling_triangle(Vec3 q)
{
	double x = q.x - floor(q.x), z = q.z - SQRT3 * floor(q.z / SQRT3);
	int up = 0;         /* 1 for the triangles pointing the other way */
	if (z > SQRT3_2) {
		z = SQRT3 - z;
		up = 1 - up;
	}
	if (x > 0.5)
		x = 1.0 - x;
	if (x == 0.0) {
		z = SQRT3_2 - z;
		x = 0.5;
	} else if (z / x > SQRT3) {
		z = SQRT3_2 - z;
		x = 0.5 - x;
		up = 1 - up;
	}
	double d1 = 1.0 - z * 2 * SQRT3, d2 = 1.0 - (SQRT3 * x - z) * SQRT3;
	return up / 2.0 + 0.5 * fmax(d1, d2);
}

/* The lozenge's fundamental piece, shared with the rhombus tiling. */
static double lozenge_piece(double x, double z)
{
	if (2.0 * z > SQRT3_2) {
		z = SQRT3_2 - z;
		x = 1.5 - x;
	}
	if (x > 0.75)
		x -= 1.0;
	if (x != 0.0 && z / x > SQRT3) {
		z = SQRT3_2 - z;
		x = 0.5 - x;
	}
	double d1 = 1.0 - z * 4.0 * SQRT3 / 3.0, d2 = 1.0 - fabs(SQRT3 * x - z) * SQRT3 * 2.0 / 3.0;
	return fmax(d1, d2);
}

static double tiling_lozenge(Vec3 q)
{
	double x = q.x - floor(q.x), z = q.z - SQRT3 * floor(q.z / SQRT3);
	if (z > SQRT3_2) {
		z -= SQRT3_2;
		x += 0.5;
	}
	return lozenge_piece(x, z);
}

static double tiling_rhombus(Vec3 q)
{
	double x = q.x + 0.5, z = q.z;
	int band = 0;       /* which of the three rhombus orientations */
	x -= 3.0 * floor(x / 3.0);
	z -= SQRT3 * floor(z / SQRT3);
	if (z > SQRT3_2) {
		z = SQRT3 - z;
		band = 2 - band;
	}
	if (x > 1.5) {
		x -= 1.5;
		z = SQRT3_2 - z;
		band = 2 - band;
	}
	if (x < 0.5) {
		x = 1.0 - x;
		band = 2 - band;
	}
	x -= 0.5;
	if (x == 0.0 || z / x > SQRT3) {
		/* the steep rhombus, turned by 60 degrees onto the flat one */
		double rx = x / 2.0 + z * SQRT3_2, rz = z / 2.0 - x * SQRT3_2;
		x = rx;
		z = rz;
		band = 1;
	}
	double a = lozenge_piece(x, z) / 3.0 + band / 3.0;
	return fmax(0.0, fmin(1.0, a));
}

/* Rectangles of 2x1 in a 4x4 cell: each of its 16 unit squares names the
 * rectangle it belongs to (the offset to that rectangle's corner) and
 * whether it lies along x (1) or z (0). */
static double tiling_rectangle(Vec3 q)
{
	static const signed char dx[16] = {0, -2, -2, -3, 0, -1, -3, -3, 0, -1, -2, -4, -1, -1, -2, -3};
	static const signed char dz[16] = {-1, 0, 0, 0, -1, -2, -1, -1, -2, -2, -3, -2, -3, -3, -3, -4};
	static const unsigned char along_z[16] = {1, 0, 0, 1, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1};
	double x = q.x - 4.0 * floor(q.x / 4.0), z = q.z - 4.0 * floor(q.z / 4.0);
	int k = (int)x + (int)z * 4;
	x += dx[k];
	z += dz[k];
	double delta = along_z[k];
	if (delta == 1.0) {
		x = 2 * fabs(x - 0.5);
		z = 2 * (fmax(fabs(z), 0.5) - 0.5);
	} else {
		x = 2 * (fmax(fabs(x), 0.5) - 0.5);
		z = 2 * fabs(z - 0.5);
	}
	return fabs(fmax(x, z) / 2.0 + delta / 2);
}

static double tiling_octa_square(Vec3 q)
{
	const double cell = SQRT2 + 1.0;
	double z = fabs(q.z - cell * floor(q.z / cell) - (SQRT2_2 + 0.5));
	double x = fabs(q.x - cell * floor(q.x / cell) - (SQRT2_2 + 0.5));
	if (z > x) {
		double t = x;
		x = z;
		z = t;
	}
	if (x + z < SQRT2_2)
		return (x + z) / SQRT2;        /* the small square */
	double d1 = 1.0 - z, d2 = (SQRT2 + SQRT2_2 - (x + z)) / SQRT2;
	/* the octagons keep just above 0.5, clear of the squares' band */
	return fmax(0.500000000001, fmax(d1, d2));
}

static double tiling_square_triangle(Vec3 q)
{
	double x = q.x - floor(q.x), z = q.z - (2.0 + SQRT3) * floor(q.z / (SQRT3 + 2.0));
	/* a row of squares, then a row of triangles, the next pair shifted by 1/2 */
	if (z > SQRT3_2 + 1.0) {
		z -= SQRT3_2 + 1.0;
		x += x > 0.5 ? -0.5 : 0.5;
	}
	if (x > 0.5)
		x = 1.0 - x;
	z -= 1.0;
	if (z > 0.0) {
		int flip = 0;
		if (x == 0.0) {
			z = SQRT3_2 - z;
			x = 0.5;
			flip = 1;
		} else if (z / x > SQRT3) {
			z = SQRT3_2 - z;
			x = 0.5 - x;
			flip = 1;
		}
		double d1 = 1.0 - 2 * z * SQRT3, d2 = 1.0 - (SQRT3 * x - z) * SQRT3;
		return (flip + fmax(d1, d2)) / 3.0;
	}
	if (z < -0.5)
		z = -1.0 - z;
	if (x > 0.5)
		x = 1.0 - x;
	double d1 = fmin(2 + 2 * SQRT3 * fabs(x), 3.0), d2 = fmin(2 + 2 * SQRT3 * fabs(z), 3.0);
	/* the squares' band, [2/3, 1), kept just below 1 at their edges */
	return (5.0000001 - fmin(d1, d2)) / 3.0;
}

static double tiling_hexa_triangle(Vec3 q)
{
	double x = q.x + 0.5, z = q.z;
	int flip = 0;
	x -= 2.0 * floor(x / 2.0);
	z -= 2.0 * SQRT3 * floor(z / (SQRT3 * 2.0));
	if (z > SQRT3) {
		z -= SQRT3;
		x += x < 1.0 ? 1.0 : -1.0;
	}
	if (z > SQRT3_2) {
		z = SQRT3 - z;
		flip = 1;
	}
	if (x > 1.0)
		x = 2.0 - x;
	/* [0,1] x [0,sqrt3/2]: a triangle in the lower left, a hexagon's
	 * centre in the upper right */
	if (SQRT3 * x + z < SQRT3_2) {
		double d1 = 1.0 - z * 2 * SQRT3, d2 = 1.0 + ((SQRT3 * x + z) - SQRT3_2) * SQRT3;
		return (flip + fmax(d1, d2)) / 3.0;
	}
	double d1 = 2 + 2 * (z * SQRT3), d2 = 2 + 2 * (SQRT3 * x + z - SQRT3_2) * SQRT3_2;
	return fmax(5.0 - fmin(d1, d2), 2.0000001) / 3.0;
}

static double tiling_square_offset(Vec3 q)
{
	double z = q.z - 2.0 * floor(q.z / 2.0), x = q.x;
	if (z > 1.0) {
		x += 0.5;
		z -= 1.0;
	}
	x -= floor(x);
	return fmax(2 * fabs(x - 0.5), 2 * fabs(z - 0.5));
}

/* A unit square and the four 2x1 rectangles around it, in a 3x3 cell:
 * the rectangle along x (band 2), along z (band 1) or the square (0). */
static double square_rectangle_cell(double x, double z)
{
	double band = 2.0;
	switch ((int)x + (int)z * 3) {
	case 0: case 3: z -= 1.0; break;
	case 1: case 2: x -= 2.0; band = 1.0; break;
	case 4: x -= 1.0; z -= 1.0; band = 0.0; break;
	case 5: case 8: x -= 2.0; z -= 2.0; break;
	case 6: case 7: x -= 1.0; z -= 2.0; band = 1.0; break;
	}
	if (band == 1.0) {
		x = 2.0 * (fmax(fabs(x), 0.5) - 0.5);
		z = 2.0 * fabs(z - 0.5);
	} else if (band == 2.0) {
		x = 2.0 * fabs(x - 0.5);
		z = 2.0 * (fmax(fabs(z), 0.5) - 0.5);
	} else {
		x = 2.0 * fabs(x - 0.5);
		z = 2.0 * fabs(z - 0.5);
	}
	return (fmax(x, z) + band) / 3.0;
}

static double tiling_square_rectangle(Vec3 q)
{
	return square_rectangle_cell(q.x - 3.0 * floor(q.x / 3.0), q.z - 3.0 * floor(q.z / 3.0));
}

/* The same cell mirrored about the middle of a 6x6 one: the rectangles
 * turn around the squares both ways. */
static double tiling_rectangle_square(Vec3 q)
{
	double x = fabs(q.x - 6.0 * floor(q.x / 6.0) - 3.0), z = fabs(q.z - 6.0 * floor(q.z / 6.0) - 3.0);
	return square_rectangle_cell(x, z);
}

/* Squares of two sizes turned by 45 degrees inside a 4x4 cell (in units of
 * 1/sqrt2), the cell folded to its quarter [0,2]^2: which of the four unit
 * squares of the quarter the point is in, and the value of the tiles there
 * without their band (the caller's). Types 13 and 14 differ in the bands. */
static int square_internal_piece(double x, double z, double *v, bool *along_x)
{
	int k = (int)x + (int)z * 2;
	*along_x = false;
	switch (k) {
	case 0:
		*v = fmax(2.0 * fmax(x - 0.5, 0.0), 2.0 * fmax(z - 0.5, 0.0));
		break;
	case 1:
		*along_x = true;
		*v = fabs(1.5 - x) * 2.0;
		if (z > 0.5)
			*v = fmax(*v, 1.0 - SQRT2 * fabs(x - z));
		break;
	case 2:
		*v = fabs(1.5 - z) * 2.0;
		if (x > 0.5)
			*v = fmax(*v, 1.0 - SQRT2 * fabs(x - z));
		break;
	case 3:
		*along_x = x > z;
		*v = fmax(*along_x ? fabs(1.5 - x) * 2.0 : fabs(1.5 - z) * 2.0, 1.0 - SQRT2 * fabs(x - z));
		break;
	default:
		return -1;      /* a fold's edge exactly on the cell's border */
	}
	return k;
}

static double tiling_square_internal(Vec3 q)
{
	double x = q.x * SQRT2, z = q.z * SQRT2, v;
	bool along_x;
	x = fabs(x - 4.0 * floor(x / 4.0) - 2.0);
	z = fabs(z - 4.0 * floor(z / 4.0) - 2.0);
	int k = square_internal_piece(x, z, &v, &along_x);
	if (k < 0)
		return 0.0;
	if (k == 0)
		return v / 3.0;
	return ((along_x ? 2.0 : 1.0) + v) / 3.0;
}

/* The same squares, the four rectangles around each in bands of their own
 * by the quarter they lie in. */
static double tiling_square_internal_5(Vec3 q)
{
	double x = q.x * SQRT2, z = q.z * SQRT2, v;
	bool along_x;
	x = x - 4.0 * floor(x / 4.0) - 2.0;
	z = z - 4.0 * floor(z / 4.0) - 2.0;
	int mx = x < 0 ? 1 : 0, mz = z < 0 ? 2 : 3;
	int k = square_internal_piece(fabs(x), fabs(z), &v, &along_x);
	if (k < 0)
		return 0.0;
	if (k == 0)
		return (4.000001 + v) / 5.0;
	return (v + (along_x ? mx : mz)) / 5.0;
}

/* Unit squares and 2x2 squares in a 5x5 cell: each unit square of the cell
 * names the offset to its tile's corner, and whether the tile is small. */
static double tiling_square_double(Vec3 q)
{
	static const signed char dx[25] = {0, -2, -2, -4, -4, -1, -1, -2, -4, -4, -1, -1, -3,
	                                   -3, -4, 0, -1, -3, -3, -5, 0, -2, -2, -3, -5};
	static const signed char dz[25] = {0, 0, 0, -1, -1, -2, -2, -1, -1, -1, -2, -2, -3,
	                                   -3, -2, -4, -3, -3, -3, -4, -4, -5, -5, -4, -4};
	static const unsigned char small[25] = {1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0,
	                                        0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0};
	double x = q.x - 5.0 * floor(q.x / 5.0), z = q.z - 5.0 * floor(q.z / 5.0);
	int k = (int)x + (int)z * 5;
	double band = 0.50000001;
	if (k >= 0 && k < 25) {
		x += dx[k];
		z += dz[k];
		if (small[k])
			band = 0.0;
	}
	if (band != 0.0) {
		x = 2 * (fmax(fabs(x), 0.5) - 0.5);
		z = 2 * (fmax(fabs(z), 0.5) - 0.5);
	} else {
		x = 2 * fabs(x - 0.5);
		z = 2 * fabs(z - 0.5);
	}
	return fabs(fmax(x, z) / 2.0 + band);
}

/* Hexagons, squares and triangles (types 16 and 17): the cell folded onto
 * [0, 1+sqrt3/2]^2, with a hexagon's centre in the top right and a square
 * and a triangle below, the lower left turned by 60 degrees onto them.
 * Type 17 (six) gives each orientation of each tile its own band, from
 * the mirrors and the turn the fold made. */
static double tiling_hexa_square_triangle(Vec3 q, bool six)
{
	const double w = 3.0 + SQRT3, h = 2.0 * (1.0 + SQRT3);
	double x = q.x + 0.5, z = q.z;
	int mx = 0, mz = 0, turned = 0;
	x -= w * floor(x / w);
	z -= h * floor(z / ((SQRT3 + 1.0) * 2.0));
	if (x > SQRT3_2 + 1.5) {
		x -= SQRT3_2 + 1.5;
		z += z < SQRT3 + 1.0 ? SQRT3_2 + 0.5 : -1 * (SQRT3_2 + 0.5);
	}
	if (z > SQRT3 + 1.0)
		z -= SQRT3 + 1.0;
	if (z > 0.5 + SQRT3_2) {
		z = SQRT3 + 1.0 - z;
		mz = 1 - mz;
	}
	if (x > 1.0 + SQRT3_2) {
		x = SQRT3 + 2.0 - x;
		mx = 1 - mx;
	}
	if (SQRT3 * x + z < SQRT3_2 + 2.0 && x < 0.5 + SQRT3_2) {
		z -= 0.5 + SQRT3_2;
		x -= 1.0 + SQRT3_2;
		double rx = x / 2.0 - z * SQRT3_2, rz = z / 2.0 + x * SQRT3_2;
		z = rz + (0.5 + SQRT3_2);
		x = rx + (1.0 + SQRT3_2);
		turned = 1 - turned;
		if (z < 0)
			z *= -1;
		if (x > 1.0 + SQRT3_2) {
			x = SQRT3 + 2.0 - x;
			mx = 1 - mx;
			mz = 1 - mz;
		}
	}
	if (!(SQRT3 * x + z < SQRT3_2 + 2.0) && !(z < 0.5)) {
		z = fabs(z - 0.5);
		x = fabs(x - SQRT3_2);
		double d = fmin(2 * z * SQRT3, (SQRT3 * x + z) * SQRT3 - 1.5);
		return six ? fmax(6.0 - d, 5.000001) / 6.0 : fmax(3.0 - d, 2.0000001) / 3.0;
	}
	if (!(z < 0.5))
		return 0.0;
	if (x > SQRT3_2 + 0.5) {
		x -= SQRT3_2 + 0.5;
		z -= 0.5;
		double m = fmax(fmax(1.0 + z * 2 * SQRT3, 0.0), fmax(1.0 - x * 2 * SQRT3, 0.0));
		return six ? (m + turned * (1.000001 + ((mx + mz) % 2))) / 6.0 : m / 3.0;
	}
	x = fabs(x - (SQRT3_2 + 0.5));
	double m = fmax(2.0 - x * 2.0 * SQRT3, (SQRT3 * z + x) * SQRT3 + 0.5);
	return six ? (((turned + mx) % 2 ? 2.0 : 3.0) + m) / 6.0 : m / 3.0;
}

/* Pairs of 2x1 rectangles side by side, the pairs turned in turn, in a
 * 4x4 cell (as tiling_rectangle). */
static double tiling_rectangle_pair(Vec3 q)
{
	static const signed char dx[16] = {0, -1, -3, -3, 0, -1, -3, -3, -1, -1, -2, -3, -1, -1, -2, -3};
	static const signed char dz[16] = {-1, -1, 0, 0, -1, -1, -1, -1, -2, -2, -3, -3, -3, -3, -3, -3};
	static const unsigned char along_z[16] = {1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 1};
	double x = q.x - 4.0 * floor(q.x / 4.0), z = q.z - 4.0 * floor(q.z / 4.0);
	int k = (int)x + (int)z * 4;
	double delta = 1.0;
	if (k >= 0 && k < 16) {
		x += dx[k];
		z += dz[k];
		delta = along_z[k];
	}
	if (delta == 1.0) {
		x = 2 * fabs(x - 0.5);
		z = 2 * (fmax(fabs(z), 0.5) - 0.5);
	} else {
		x = 2 * (fmax(fabs(x), 0.5) - 0.5);
		z = 2 * fabs(z - 0.5);
	}
	return fabs((fmax(x, z) + delta) / 2.0);
}

/* Hexagons ringed by triangles, the rows sheared by half a unit every three
 * rows of triangles, to the right (types 19) or to the left (20); the cell
 * is 7 wide, and three moves bring every point into its first part. */
static double tiling_hexa_tri(Vec3 q, bool left)
{
	double x = q.x, z = q.z;
	int rows = (int)(z / SQRT3_2);
	rows /= 3;
	if (z < 0)
		rows -= 1;
	x += (left ? -rows : rows) / 2.0;
	z -= 3 * SQRT3_2 * floor(z / (3 * SQRT3_2));
	x += 7.0;
	x -= 7.0 * floor(x / 7.0);
	if (!left) {
		if (x > 4.5 && z > SQRT3) {
			x -= 4.5;
			z -= SQRT3_2;
		}
		if (x > 5.0 && z < SQRT3_2) {
			x -= 5;
			z += SQRT3;
		}
		if (x > 2.5 && z < SQRT3) {
			x -= 2.5;
			z += SQRT3_2;
		}
	} else {
		if (x > 2.0 && z < SQRT3_2) {
			x -= 2.0;
			z += SQRT3;
		}
		if (x > 4.5 && z < SQRT3) {
			x -= 4.5;
			z += SQRT3_2;
		}
		if (x > 2.5 && z > SQRT3) {
			x -= 2.5;
			z -= SQRT3_2;
		}
	}
	int flip = 0;
	int row = (int)(z / SQRT3_2);
	if (row == 2) {
		row = 1;
		z = 2 * SQRT3 - z;
		flip = 1 - flip;
	}
	if (!row || x > 2.0 || z + SQRT3 * x < SQRT3 || SQRT3 * x - z > SQRT3) {
		/* a triangle */
		x -= 1.0 * floor(x / 1.0);
		z -= SQRT3 * floor(z / SQRT3);
		if (z > SQRT3_2) {
			z = SQRT3 - z;
			flip = 1 - flip;
		}
		if (x > 0.5)
			x = 1.0 - x;
		if (x == 0.0) {
			z = SQRT3_2 - z;
			x = 0.5;
			flip = 1 - flip;
		} else if (z / x > SQRT3) {
			z = SQRT3_2 - z;
			x = 0.5 - x;
			flip = 1 - flip;
		}
		double d1 = 1.0 - z * 2 * SQRT3, d2 = 1.0 - (SQRT3 * x - z) * SQRT3;
		return (flip + fmax(d1, d2)) / 3.0;
	}
	z -= SQRT3_2;
	if (x > 1.0)
		x = 2.0 - x;
	double d1 = 2 + 2 * (z * SQRT3), d2 = 2 + 2 * (SQRT3 * x + z - SQRT3_2) * SQRT3_2;
	return fmax(5.0 - fmin(d1, d2), 2.000001) / 3.0;
}

/* Squares and triangles meeting five at a corner (snub square), six bands:
 * four for the triangles by orientation, two for the squares. The cell is
 * folded onto its quarter, then turned onto one eighth. */
static double tiling_square_tri(Vec3 q)
{
	const double cell = 1.0 + SQRT3, half = 0.5 + SQRT3_2;
	double x = q.x - cell * floor(q.x / cell), z = q.z - cell * floor(q.z / cell);
	int delta = 0, gamma = 0, beta = 0;
	if (z > half) {
		z = 1.0 + SQRT3 - z;
		delta = 1 - delta;
	}
	if (x > half) {
		x = 1.0 + SQRT3 - x;
		delta = 1 - delta;
		beta = 1;
	}
	int xflop = 2.0 * x + (SQRT3 - 1.0) * 2.0 * z / (SQRT3 + 1.0) > SQRT3 ? 1 : 0;
	int zflop = 2.0 * z * SQRT3 + (SQRT3 - 3.0) * 2.0 * x / (SQRT3 + 1.0) > SQRT3 ? 1 : 0;
	double t;
	switch (xflop + 2 * zflop) {
	case 0:
		gamma = 2 * beta;
		break;
	case 1:         /* a quarter turn clockwise */
		gamma = beta ? 1 + 2 * delta : 3 - 2 * delta;
		t = x;
		x = z;
		z = SQRT3_2 + 0.5 - t;
		break;
	case 2:         /* and the other way */
		gamma = beta ? 3 - 2 * delta : 1 + 2 * delta;
		t = z;
		z = x;
		x = SQRT3_2 + 0.5 - t;
		break;
	case 3:         /* a half turn */
		gamma = beta ? 0 : 2;
		x = SQRT3_2 + 0.5 - x;
		z = SQRT3_2 + 0.5 - z;
		break;
	}
	if (x == 0.0)
		z = 0.0;
	double e = z * 2 * SQRT3 - SQRT3 + x * 2;
	if (e < 0) {
		double d = fmin(-1.5 / SQRT3 * e, 2.0 * x * SQRT3);
		return (gamma + 1.0 - d) / 6.0;
	}
	e = fmin(e * (1.5 / SQRT3), 1.0);
	if (delta)
		return fmin(fmax((-e + 6.0) / 6.0, 5.000001 / 6.0), 1.0);
	return fmax(fmin((-e + 5.0) / 6.0, 5.0 / 6.0), 4.000001 / 6.0);
}

/* Dodecagons and triangles: the cell folded onto a piece bounded by a
 * mirror line, the part beyond it turned back by 120 degrees. */
static double tiling_dodeca_tri(Vec3 q)
{
	const double w = 2.0 + SQRT3, h = 3.0 + 2.0 * SQRT3;
	double x = q.x - w * floor(q.x / w), z = q.z - h * floor(q.z / h);
	int toggle = 0;
	if (z > SQRT3 + 1.5) {
		z -= SQRT3 + 1.5;
		x += (x < 1.0 + SQRT3_2 ? 1.0 : -1.0) * (1.0 + SQRT3_2);
	}
	if (x > 1.0 + SQRT3_2)
		x = 2.0 + SQRT3 - x;
	if (z > 1.0 + SQRT3_2) {
		z = 2.0 + SQRT3 - z;
		toggle = 1 - toggle;
	}
	double d2 = x - SQRT3_2 - 0.5 + z * SQRT3;
	if (d2 < 0.0) {
		double tx = x, tz = z;
		x = (1.0 + SQRT3) / 4.0 + 0.5 * tx - SQRT3_2 * tz;
		z = (3.0 + SQRT3) / 4.0 - SQRT3_2 * tx - 0.5 * tz;
		d2 *= -1.0;
	}
	double d1 = z * 3.0, d3 = (z - SQRT3_2 - 0.5 + x * SQRT3) * SQRT3, d4 = x * 3.0;
	d2 *= SQRT3;
	if (d3 < 0.0)
		return (fmax(d3, -1.0) + 1 + toggle) / 3.0;      /* a triangle */
	double d = fmin(fmin(fmin(fmin(d1, d2), d3), d4), 1.0);
	return (3.0000001 - d) / 3.0;
}

/* Dodecagons, hexagons and squares (types 23, 3 bands, and 24, 5 bands:
 * the squares by their two orientations). */
static double tiling_dodeca_hex(Vec3 q, bool five)
{
	const double w = 3.0 + SQRT3, h = 3.0 + 3.0 * SQRT3;
	double x = q.x - w * floor(q.x / w), z = q.z - h * floor(q.z / h);
	int mx = 0, mz = 0;
	if (z > 1.5 * SQRT3 + 1.5) {
		z -= 1.5 * SQRT3 + 1.5;
		x += (x < 1.5 + SQRT3_2 ? 1.0 : -1.0) * (1.5 + SQRT3_2);
	}
	if (x > 1.5 + SQRT3_2) {
		x = 3.0 + SQRT3 - x;
		mx = 1 - mx;
	}
	if (z > 1.0 + SQRT3) {
		z = 2.0 + 2.0 * SQRT3 - z;
		mz = 1 - mz;
	}
	if (x - SQRT3_2 - 1.5 + z * SQRT3 < 0.0) {
		double tx = x, tz = z;
		x = (3.0 + SQRT3) / 4.0 + 0.5 * tx - SQRT3_2 * tz;
		z = (3.0 + 3.0 * SQRT3) / 4.0 - SQRT3_2 * tx - 0.5 * tz;
	}
	double d2 = x - SQRT3_2 - 2.5 + z * SQRT3;
	double d1 = z * 2.0 - SQRT3;
	double d3 = z - 1.5 * SQRT3 - 0.5 + x * SQRT3;
	double d4 = (x - 0.5) * 2.0;
	double v;
	if (d2 >= 0.0 && d1 >= 0.0 && d3 >= 0.0 && d4 >= 0.0) {
		v = fmin(fmin(fmin(fmin(d1, d2), d3), d4), 1.0);
		v = (five ? 5.000001 : 3.000001) - v;
	} else {
		double d5 = 2 * z - 2 * SQRT3 - 1.0;
		if (d5 >= 0) {
			v = 2.0 - fmin(d5, -d4);
		} else {
			double d6 = SQRT3 * x - z - SQRT3_2 + 0.5, d7 = d6 - 2.0;
			switch ((d6 >= 0 ? 0 : 1) + (d7 >= 0.0 ? 2 : 0)) {
			case 1:         /* the hexagon on the left */
				v = 1.0 - fmin(fmin(fmin(-d6, -d3), -d5), 1.0);
				break;
			case 2:         /* the hexagon below */
				v = 1.0 - fmin(fmin(d7, -d1), 1.0);
				break;
			default:        /* a slanted square */
				v = fmin(fmin(d6, -d2), -d7);
				v = five ? (mz + mx) % 2 + 3.0 - v : 2.0 - v;
				break;
			}
		}
	}
	return v / (five ? 5.0 : 3.0);
}

/* ---- Penrose tilings (types 26 and 27) ----
 * The plane is folded by the tiling's five-fold symmetry onto one half
 * kite, scaled down by the golden ratio squared as often as it takes to
 * reach the centre's level, and then the half kites and half darts are
 * subdivided as many times again (Robinson's triangles), each level one
 * subdivision; at the bottom the distance to the edges gives the value:
 * kites (or wide rhombs) above 0.5, darts (or narrow rhombs) below. */

#define SIN18 0.30901699437494742410
#define SIN36 0.58778525229247312917
#define SIN54 0.80901699437494742410
#define SIN72 0.95105651629515357212
#define SIN108 SIN72
#define SIN144 SIN36
#define COS18 SIN72
#define COS36 SIN54
#define COS72 SIN18
#define COS108 (-COS72)
#define COS144 (-COS36)
#define TAN72 3.0776835371752534026
#define TAN108 (-TAN72)
#define TAN144 (-0.72654252800536088590)
#define PHI 1.6180339887498948482
#define INVPHI 0.61803398874989484820
#define SQRPHI 2.6180339887498948482
#define INVSQRPHI 0.38196601125010515180
#define TILING_EPS 1e-6

static double max3(double a, double b, double c)
{
	return fmax(fmax(a, b), c);
}

static double penrose_half_dart(double x, double z, int depth, bool rhombs);

static double penrose_half_kite(double x, double z, int depth, bool rhombs)
{
	z = fabs(z);
	if (depth > 0) {
		if (z < (x - INVPHI) * TAN144)
			return penrose_half_dart(x * PHI, z * PHI, depth - 1, rhombs);
		x -= COS36;
		z -= SIN36;
		double rx = x * COS108 - z * SIN108, rz = z * COS108 + x * SIN108;
		return penrose_half_kite(rx * PHI, rz * PHI, depth - 1, rhombs);
	}
	/* the edge distances are scaled by POV-Ray's empirical factors */
	if (rhombs) {
		if (z < (x - INVPHI) * TAN72) {
			double d1 = fabs(SIN72 * (x - INVPHI) - COS72 * z) * 5.55;
			double d2 = fabs(SIN108 * (x - 1) - COS108 * z) * 5.55;
			return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + TILING_EPS);
		}
		double d1 = fabs(z) * 5.55, d2 = fabs(SIN72 * (x - INVPHI) - COS72 * z) * 5.55;
		return fmin(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - TILING_EPS);
	}
	double d1 = fabs(SIN36 * x - COS36 * z) * 4.46, d2 = fabs(SIN108 * (x - 1) - COS108 * z) * 4.46;
	return fmin(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - TILING_EPS);
}

static double penrose_half_dart(double x, double z, int depth, bool rhombs)
{
	z = fabs(z);
	if (depth > 0) {
		if (z < (x - INVPHI) * TAN108) {
			double rx = x * COS36 + z * SIN36, rz = z * COS36 - x * SIN36;
			return penrose_half_kite(rx * PHI, rz * PHI, depth - 1, rhombs);
		}
		x -= 1;
		double rx = x * COS144 + z * SIN144, rz = z * COS144 - x * SIN144;
		return penrose_half_dart(rx * PHI, rz * PHI, depth - 1, rhombs);
	}
	if (rhombs) {
		double d1 = fabs(SIN36 * x - COS36 * z) * 5.55, d2 = fabs(SIN144 * (x - 1) - COS144 * z) * 5.55;
		return fmin(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - TILING_EPS);
	}
	double d1 = fabs(z) * 4.46, d2 = fabs(SIN144 * (x - 1) - COS144 * z) * 4.46;
	return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + TILING_EPS);
}

static double tiling_penrose(Vec3 q, bool rhombs)
{
	double x = q.x, z = q.z;
	double r = sqrt(x * x + z * z);
	if (r <= EPS)
		return 1.0;
	z = fabs(z);
	if (x < r * COS36) {
		double rs = x < r * COS108 ? SIN144 : SIN72, rc = x < r * COS108 ? COS144 : COS72;
		double rx = x * rc + z * rs, rz = z * rc - x * rs;
		x = rx;
		z = fabs(rz);
	}
	if (rhombs) {
		x *= INVPHI;
		z *= INVPHI;
	}
	double dist = fabs(SIN108 * x - COS108 * z) / COS18;
	double levels = ceil(log(dist) / log(SQRPHI));
	int depth = levels > 0 ? (int)levels : 0;
	x *= pow(INVSQRPHI, depth);
	z *= pow(INVSQRPHI, depth);
	if (depth % 2) {
		double rx = x * COS36 + z * SIN36, rz = z * COS36 - x * SIN36;
		x = rx;
		z = fabs(rz);
	}
	return penrose_half_kite(x, z, depth * 2, rhombs);
}

/* Penrose's P1 tiling (type 25): pentagons of three kinds, stars, boats and
 * diamonds, each in its sixth of the value, subdivided four levels per
 * scaling by the golden ratio to the fourth. */

#define SIN162 SIN18
#define COS162 (-COS18)
#define TAN18 0.32491969623290632616
#define TAN36 0.72654252800536088590
#define TAN54 1.3763819204711735382
#define TAN126 (-TAN54)
#define TAN162 (-TAN18)

static double p1_pentagon1(double x, double z, int depth);
static double p1_pentagon2(double x, double z, int depth, bool in_quad);
static double p1_pentagon3(double x, double z, int depth, bool in_wedge);
static double p1_star(double x, double z, int depth);
static double p1_boat(double x, double z, int depth, bool in_wedge);
static double p1_diamond(double x, double z, int depth, bool side_a);

/* the fold of a pentagon onto one tenth of it */
static void p1_fold(double *x, double *z, double r)
{
	*z = fabs(*z);
	if (*x < r * COS36) {
		double rs = *x < r * COS108 ? SIN144 : SIN72, rc = *x < r * COS108 ? COS144 : COS72;
		double rx = *x * rc + *z * rs, rz = *z * rc - *x * rs;
		*x = rx;
		*z = fabs(rz);
	}
}

static double p1_edge(double x)
{
	return fabs(x - 0.5 / TAN36) * 5.55 * INVPHI;
}

static double p1_pentagon1(double x, double z, int depth)
{
	z = fabs(z);
	p1_fold(&x, &z, sqrt(x * x + z * z));
	if (depth > 0) {
		if (z < (x - 0.5 / TAN36) * TAN54 + 0.5)
			return p1_pentagon2((x - 0.5 / TAN36 - INVPHI * 0.5 * COS72 / SIN36) * PHI, z * PHI, depth - 1, false);
		double rx = x * COS36 + z * SIN36, rz = z * COS36 - x * SIN36;
		return p1_star(rx * PHI, rz * PHI, depth - 1);
	}
	return fmin(fmax(1.0 / 6 - p1_edge(x) / 6, 0.0), 1.0 / 6 - TILING_EPS);
}

static double p1_pentagon2(double x, double z, int depth, bool in_quad)
{
	z = fabs(z);
	if (depth > 0) {
		if (in_quad) {
			if (z < (x - INVSQRPHI * 0.5 / SIN36) * TAN54)
				return p1_pentagon1((x - 0.5 / SIN36) * PHI, z * PHI, depth - 1);
			if (z < (x - INVSQRPHI * 0.5 / SIN36) * TAN162)
				return p1_diamond(-x * PHI, z * PHI, depth - 1, true);
			double rx = x * COS108 - z * SIN108 + INVPHI * 0.5 / SIN36, rz = z * COS108 + x * SIN108;
			return p1_pentagon2(rx * PHI, rz * PHI, depth - 1, true);
		}
		if (z < (x + 0.5 / SIN36) * TAN18)
			return p1_diamond((x + 0.5 / SIN36 - INVSQRPHI * 0.5 / SIN36) * PHI, z * PHI, depth - 1, false);
		double rx = -(x * COS36 + z * SIN36) - COS72 * 0.5 / SIN36;
		double rz = (z * COS36 - x * SIN36) - SIN72 * 0.5 / SIN36;
		return p1_pentagon3(rx * PHI, rz * PHI, depth - 1, false);
	}
	p1_fold(&x, &z, sqrt(x * x + z * z));
	return fmin(fmax(2.0 / 6 - p1_edge(x) / 6, 1.0 / 6 + TILING_EPS), 2.0 / 6 - TILING_EPS);
}

static double p1_pentagon3(double x, double z, int depth, bool in_wedge)
{
	z = fabs(z);
	if (depth > 0) {
		if (in_wedge && x > INVSQRPHI * 0.5 * COS72 / SIN36) {
			double rx = -(x - INVSQRPHI * 0.5 * COS72 / SIN36 - INVPHI * 0.5 / TAN36);
			return p1_pentagon2(rx * PHI, z * PHI, depth - 1, true);
		}
		if (!in_wedge && x < 0.5 * COS108 / SIN36) {
			double rx = x * COS144 + z * SIN144 - 0.5 / SIN36, rz = z * COS144 - x * SIN144;
			return p1_pentagon2(rx * PHI, rz * PHI, depth - 1, false);
		}
		if (!in_wedge && z > (x - INVSQRPHI * 0.5 / SIN36) * TAN126) {
			double rx = -(x * COS36 - z * SIN36) - COS72 * 0.5 / SIN36;
			double rz = (z * COS36 + x * SIN36) - SIN72 * 0.5 / SIN36;
			return p1_pentagon3(rx * PHI, rz * PHI, depth - 1, false);
		}
		return p1_boat(x * PHI, z * PHI, depth - 1, in_wedge);
	}
	p1_fold(&x, &z, sqrt(x * x + z * z));
	return fmin(fmax(3.0 / 6 - p1_edge(x) / 6, 2.0 / 6 + TILING_EPS), 3.0 / 6 - TILING_EPS);
}

static double p1_star(double x, double z, int depth)
{
	z = fabs(z);
	if (depth > 0) {
		if (x < INVPHI * 0.5 / TAN36)
			return p1_pentagon1(x * PHI, z * PHI, depth - 1);
		return p1_pentagon3(-(x - INVPHI / TAN36) * PHI, z * PHI, depth - 1, true);
	}
	double d = fabs(SIN162 * (x - PHI * 0.5 / SIN36) - COS162 * z) * 5.55 * INVPHI;
	return fmin(fmax(4.0 / 6 - d / 6, 3.0 / 6 + TILING_EPS), 4.0 / 6 - TILING_EPS);
}

static double p1_boat(double x, double z, int depth, bool in_wedge)
{
	z = fabs(z);
	if (depth > 0) {
		if (in_wedge && x > PHI * 0.5 * COS108 / SIN36)
			return p1_pentagon1(-x * PHI, z * PHI, depth - 1);
		double rx = x, rz = z;
		if (!in_wedge) {
			rx = x * COS72 - z * SIN72;
			rz = z * COS72 + x * SIN72;
		}
		rx += 0.5 / SIN36;
		return p1_pentagon3(rx * PHI, rz * PHI, depth - 1, true);
	}
	double d1 = fabs(x - INVPHI * 0.5 * COS72 / SIN36) * 5.55 * INVPHI;
	x = -x;
	p1_fold(&x, &z, sqrt(x * x + z * z));
	double d2 = fabs(SIN162 * (x - PHI * 0.5 / SIN36) - COS162 * z) * 5.55 * INVPHI;
	return fmin(max3(5.0 / 6 - d1 / 6, 5.0 / 6 - d2 / 6, 4.0 / 6 + TILING_EPS), 5.0 / 6 - TILING_EPS);
}

static double p1_diamond(double x, double z, int depth, bool side_a)
{
	z = fabs(z);
	if (depth > 0)
		return side_a ? p1_pentagon1(x * PHI, z * PHI, depth - 1)
		              : p1_pentagon3(x * PHI, z * PHI, depth - 1, true);
	double d = fabs(SIN18 * (x + INVPHI * 0.5 / SIN36) - COS18 * z) * 5.55 * INVPHI;
	return fmin(fmax(6.0 / 6 - d / 6, 5.0 / 6 + TILING_EPS), 6.0 / 6 - TILING_EPS);
}

static double tiling_penrose1(Vec3 q)
{
	double x = q.x, z = q.z;
	double r = sqrt(x * x + z * z);
	if (r <= EPS)
		return 1.0;
	p1_fold(&x, &z, r);
	double levels = ceil(log(x * 2 * TAN36) / log(SQRPHI * SQRPHI));
	int depth = levels > 0 ? (int)levels : 0;
	x *= pow(INVSQRPHI * INVSQRPHI, depth);
	z *= pow(INVSQRPHI * INVSQRPHI, depth);
	return p1_pentagon1(x, z, depth * 4);
}

static double tiling(const Pigment *p, Vec3 q)
{
	switch (p->tiling_type) {
	case 2: return tiling_hexagon(q);
	case 3: return tiling_triangle(q);
	case 4: return tiling_lozenge(q);
	case 5: return tiling_rhombus(q);
	case 6: return tiling_rectangle(q);
	case 7: return tiling_octa_square(q);
	case 8: return tiling_square_triangle(q);
	case 9: return tiling_hexa_triangle(q);
	case 10: return tiling_square_offset(q);
	case 11: return tiling_square_rectangle(q);
	case 12: return tiling_rectangle_square(q);
	case 13: return tiling_square_internal(q);
	case 14: return tiling_square_internal_5(q);
	case 15: return tiling_square_double(q);
	case 16: return tiling_hexa_square_triangle(q, false);
	case 17: return tiling_hexa_square_triangle(q, true);
	case 18: return tiling_rectangle_pair(q);
	case 19: return tiling_hexa_tri(q, false);
	case 20: return tiling_hexa_tri(q, true);
	case 21: return tiling_square_tri(q);
	case 22: return tiling_dodeca_tri(q);
	case 23: return tiling_dodeca_hex(q, false);
	case 24: return tiling_dodeca_hex(q, true);
	case 25: return tiling_penrose1(q);
	case 26: return tiling_penrose(q, false);
	case 27: return tiling_penrose(q, true);
	default: return tiling_square(q);
	}
}

HOT static double raw(const Pigment *p, Vec3 q)
{
	switch (p->kind) {
	case PAT_MATERIAL_MAP: return image_map_material(p->image, q);
	case PAT_IMAGE_PATTERN: return image_map_pattern(p->image, q);
	case PAT_AGATE: return agate(p, q);
	case PAT_BOZO: case PAT_SPOTTED: case PAT_BUMPS: return noise(q, gen(p));
	case PAT_BRICK: return brick(p, q);
	case PAT_CELLS: return cells(q);
	case PAT_CHECKER: return checker(q);
	case PAT_CRACKLE: return crackle(p, q);
	case PAT_GRADIENT: {
		double v = v3dot(q, p->gradient);
		return v > 1.0 ? fmod(v, 1.0) : v;
	}
	case PAT_GRANITE: return granite(p, q);
	case PAT_HEXAGON: return hexagon(q);
	case PAT_SQUARE: return square(q);
	case PAT_TRIANGULAR: return triangular(q);
	case PAT_CUBIC: return cubic(q);
	case PAT_JULIA: return mandel_julia(p, q, true);
	case PAT_MANDEL: return mandel_julia(p, q, false);
	case PAT_MAGNET1M: return magnet(p, q, 1, false);
	case PAT_MAGNET1J: return magnet(p, q, 1, true);
	case PAT_MAGNET2M: return magnet(p, q, 2, false);
	case PAT_MAGNET2J: return magnet(p, q, 2, true);
	case PAT_LEOPARD: return leopard(q);
	case PAT_MARBLE: return q.x + turb_value(p, q);
	case PAT_ONION: return fmod(sqrt(q.x * q.x + q.y * q.y + q.z * q.z), 1.0);
	case PAT_RADIAL: return radial(q);
	case PAT_SPIRAL1: return spiral1(p, q);
	case PAT_SPIRAL2: return spiral2(p, q);
	case PAT_WOOD: return wood(p, q);
	case PAT_WAVES: return waves(p, q);
	case PAT_RIPPLES: return ripples(p, q);
	case PAT_WRINKLES: return wrinkles(p, q);
	case PAT_DENTS: {
		double n = noise(q, gen(p));
		return n * n * n;
	}
	case PAT_QUILTED: return quilted(p, q);
	case PAT_PLANAR: return clip_density(fabs(q.y));
	case PAT_BOXED: return clip_density(fmax(fabs(q.x), fmax(fabs(q.y), fabs(q.z))));
	case PAT_SPHERICAL: return clip_density(sqrt(q.x * q.x + q.y * q.y + q.z * q.z));
	case PAT_CYLINDRICAL: return clip_density(sqrt(q.x * q.x + q.z * q.z));
	case PAT_DENSITY_FILE: return density_file(p, q);
	case PAT_FUNCTION: {
		/* as POV-Ray: values above 1 wrap, those below 0 are left to
		 * the frequency step (which takes them into [0, 1)) */
		double v = fn_eval3(p->fn, q.x, q.y, q.z);
		return v > 1.0 ? fmod(v, 1.0) : v;
	}
	case PAT_OBJECT: return p->object && object_inside(p->object, q) ? 1.0 : 0.0;
	case PAT_SLOPE: return slope(p, q);
	case PAT_AOI: return aoi();
	case PAT_TILING: return tiling(p, q);
	case PAT_PAVEMENT: return pavement_value(p, q);
	case PAT_PIGMENT_PATTERN: {
		Colour c = pigment_eval(p->sub, q);
		return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
	}
	default: return 0.0;
	}
}

/* fmod(x, 1.00001), the frequency step's wrap, without the library call
 * for |x| < 2^20 (marble's x, and most pattern values): fmod is exact, and
 * so is this. Below 2 * 1.00001 the result is x or x -+ 1.00001 (exact by
 * Sterbenz). Above, k = trunc(|x| (1/y)) is the quotient, one less or one
 * more (the product's error is far below 1 for |x| < 2^20; a product, not
 * a division, because this sits on the chain from the noise to the
 * colour), and |x| - k y is computed exactly with y split into a 26-bit
 * head and its tail (each product with k < 2^21 fits in 53 bits, and each
 * difference is a representable multiple of 2^-52 below 2y); a k one off
 * leaves the difference in (-y, 0) or [y, 2y), and adding or taking y is
 * exact too. The result takes x's sign, as fmod's does. (Checked bit for
 * bit against fmod on 2e8 values, half of them at or next to multiples of
 * y.) */
static double wrap_frequency(double x)
{
	const double y = 1.00001;
	if (x >= 0) {
		if (x < y)
			return x;
		if (x < 2 * y)
			return x - y;
	} else if (x > -2 * y) {
		if (x > -y)
			return x;
		if (x < -y)
			return x + y;
		return -0.0;                    /* fmod(-y, y) keeps the sign */
	}
	double a = fabs(x);
	if (a < 1048576.0) {
		const double yh = (double)(long long)(y * 33554432.0) / 33554432.0, yl = y - yh;
		double k = (double)(long long)(a * (1.0 / y));
		double r = (a - k * yh) - k * yl;
		if (r < 0)
			r += y;
		else if (r >= y)
			r -= y;
		return copysign(r, x);
	}
	return fmod(x, y);
}

/* noise_triangle for v in [0, 2): floor(v) as a compare, not a
 * conversion's round trip (v + 0 as v - floor(v) turns -0 into +0) */
static double triangle_below_2(double v)
{
	double off = v >= 1.0 ? v - 1.0 : v + 0.0;
	double rest = 1.0 - off;
	return 2.0 * (off < rest ? off : rest);
}

/* The value's way to the colour is one chain from the noise on, so the
 * wrapped value's floor, which is -2, -1, 0 or 1 for |v| < 1.00001, is
 * chosen by compares. */
HOT double pattern_wave(const Pigment *p, double v)
{
	bool wrapped = p->frequency != 0.0;
	if (wrapped) {
		/* v 1 + 0 is v + 0 (-0 to +0) for every v: the default
		 * frequency and phase need no product on the value's chain */
		if (p->frequency == 1.0 && p->phase == 0.0)
			v = v + 0.0;
		else
			v = v * p->frequency + p->phase;
		v = wrap_frequency(v);
		if (v < 0.0)
			v -= v < -1.0 ? -2.0 : -1.0;
	} else if (v < 0.0) {
		v -= floor(v);
	}
	switch (p->wave) {
	case WAVE_RAMP: break;
	case WAVE_SINE: v = (1.0 + noise_cycloidal(v)) * 0.5; break;
	case WAVE_TRIANGLE: v = wrapped ? triangle_below_2(v) : noise_triangle(v); break;
	case WAVE_SCALLOP: v = fabs(noise_cycloidal(v * 0.5)); break;
	case WAVE_CUBIC: v = v * v * ((-2.0 * v) + 3.0); break;
	case WAVE_POLY: v = pow(v, p->exponent); break;
	}
	return v;
}

HOT double pattern_eval(const Pigment *p, Vec3 q)
{
	return pattern_wave(p, raw(p, q));
}
