/* image_map.c: looking a point up in an image, POV-Ray 3.7's way.
 *
 * A point is first mapped to image coordinates u, v in pixels (planar:
 * x and y over the unit square, one image per unit, repeating; spherical,
 * cylindrical and torus: angles around the y axis), nudged by 1e-10 as
 * POV-Ray does, then wrapped into the image with v flipped (an image's
 * first row is its top). `once` makes everything outside the unit square
 * (or outside the image after mapping) clear white, rgbt <1,1,1,1>.
 * Interpolation takes the four (bilinear, normalised distance) or sixteen
 * (bicubic) pixels around u+0.5, v+0.5 with POV-Ray's weights; with `once`
 * the neighbours clamp to the edge instead of wrapping. Premultiplied data
 * is interpolated as stored and divided by its alpha afterwards. `repeat`
 * scales the image's size in the mapping (the wrap stays the pixel
 * count), `offset` shifts the pixel coordinates before the wrap.
 *
 * An image_pattern's value is the grey of that colour, or its transmit
 * (use_alpha), clamped to [0, 1].
 */
#include <math.h>
#include "appearance/image_map.h"

#define IMAP_EPS 1e-10
#define PI 3.14159265358979323846264338327950288
#define TWO_PI (2 * PI)

static const Colour clear_white = {1, 1, 1, 0, 1};

static double wrap(double v, double n)
{
	double t = fmod(v, n);
	if (t < 0)
		t += n;
	return t >= n ? 0 : t;
}

/* Angle of (x, z) from +x towards +z, in [0, 2 pi). */
static double around_y(double x, double z, double len)
{
	if (z == 0)
		return x > 0 ? 0 : PI;
	double th = acos(x / len);
	return z < 0 ? TWO_PI - th : th;
}

/* Pattern point -> pixel coordinates before wrapping; false when the point
 * maps to nothing (once, or a point on the axis). */
static bool map_uv(const ImageMap *m, Vec3 p, double *u, double *v)
{
	double W = m->width > 0 ? m->width : m->img->w, H = m->height > 0 ? m->height : m->img->h;
	double x = p.x, y = p.y, z = p.z;
	*u = *v = 0;
	switch (m->map_type) {
	case IMAP_SPHERICAL: {
		double len = sqrt(x * x + y * y + z * z);
		if (len == 0)
			return false;
		x /= len, y /= len, z /= len;
		double phi = 0.5 + asin(y) / PI;
		double r = sqrt(x * x + z * z);
		double th = r == 0 ? 0 : around_y(x, z, r) / TWO_PI;
		*u = th * W;
		*v = phi * H;
		return true;
	}
	case IMAP_CYLINDRICAL: {
		if (m->once && (y < 0 || y > 1))
			return false;
		*v = fmod(y * H, H);
		double len = sqrt(x * x + y * y + z * z);
		if (len == 0)
			return false;
		x /= len, z /= len;
		double r = sqrt(x * x + z * z);
		if (r == 0)
			return false;
		*u = around_y(x, z, r) / TWO_PI * W;
		return true;
	}
	case IMAP_TORUS: {
		double len = sqrt(x * x + z * z);
		if (len == 0)
			return false;
		double th = -around_y(x, z, len);
		double dx = len - 1.0;         /* major radius 1 */
		double l2 = sqrt(dx * dx + y * y);
		double phi = acos(-dx / l2);
		if (y > 0)
			phi = TWO_PI - phi;
		*u = -th / TWO_PI * W;
		*v = phi / TWO_PI * H;
		return true;
	}
	default:
		if (m->once && (x < 0 || x > 1 || y < 0 || y > 1))
			return false;
		*u = fmod(x * W, W);
		*v = fmod(y * H, H);
		return true;
	}
}

/* The number of the pixel at (fx, fy), wrapped, or clamped to the edge
 * for `once`. */
static size_t pixel_at(const ImageMap *m, double fx, double fy)
{
	const ImagePixels *im = m->img;
	int ix, iy;
	if (m->once) {
		ix = fx < 0 ? 0 : fx >= im->w ? im->w - 1 : (int)fx;
		iy = fy < 0 ? 0 : fy >= im->h ? im->h - 1 : (int)fy;
	} else {
		ix = (int)wrap(fx, im->w);
		iy = (int)wrap(fy, im->h);
		if (ix >= im->w) ix = im->w - 1;
		if (iy >= im->h) iy = im->h - 1;
	}
	return (size_t)iy * im->w + ix;
}

/* Pixel (fx, fy), wrapped or clamped to the edge. */
static Colour pixel(const ImageMap *m, double fx, double fy)
{
	const float *q = m->img->px + pixel_at(m, fx, fy) * 5;
	Colour c = {q[0], q[1], q[2], q[3], q[4]};
	return c;
}

static void add(Colour *a, Colour c, double k)
{
	a->r += c.r * k;
	a->g += c.g * k;
	a->b += c.b * k;
	a->f += c.f * k;
	a->t += c.t * k;
}

/* The weights of the four pixels around a point, p and q its fractions. */
static void four_weights(const ImageMap *m, double p, double q, double w[4])
{
	if (m->interpolate == IMAP_BILINEAR) {
		w[0] = p * q;
		w[1] = (1 - p) * q;
		w[2] = p * (1 - q);
		w[3] = (1 - p) * (1 - q);
	} else if (m->interpolate != IMAP_NORMDIST) {
		/* POV-Ray leaves the weights unset for the values only an
		 * image_map refuses; 3.7.0.10 reads them as zeros */
		w[0] = w[1] = w[2] = w[3] = 0;
	} else {
		double d[4] = {(1 - p) * (1 - p) + (1 - q) * (1 - q), p * p + (1 - q) * (1 - q),
		               (1 - p) * (1 - p) + q * q, p * p + q * q};
		double sum = 0;
		for (int i = 0; i < 4; i++)
			sum += (w[i] = 1.0 / d[i]);
		for (int i = 0; i < 4; i++)
			w[i] /= sum;
	}
}

static Colour four(const ImageMap *m, double x, double y)
{
	x += 0.5;
	y += 0.5;
	int ix = (int)x, iy = (int)y;
	double w[4];
	four_weights(m, x - ix, y - iy, w);
	Colour c = {0, 0, 0, 0, 0};
	add(&c, pixel(m, ix, iy), w[0]);
	add(&c, pixel(m, ix - 1, iy), w[1]);
	add(&c, pixel(m, ix, iy - 1), w[2]);
	add(&c, pixel(m, ix - 1, iy - 1), w[3]);
	return c;
}

static void cubic(double *f, double x)
{
	double p = x - (int)x, q = 1 - p;
	f[0] = -0.5 * p * q * q;
	f[1] = 0.5 * q * (q * (3 * p + 1) + 1);
	f[2] = 0.5 * p * (p * (3 * q + 1) + 1);
	f[3] = -0.5 * q * p * p;
}

static Colour sixteen(const ImageMap *m, double x, double y)
{
	x += 0.5;
	y += 0.5;
	int ix = (int)x, iy = (int)y;
	double fx[4], fy[4];
	cubic(fx, x);
	cubic(fy, y);
	Colour c = {0, 0, 0, 0, 0};
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			add(&c, pixel(m, ix + i - 2, iy + j - 2), fx[i] * fy[j]);
	return c;
}

/* Pixel coordinates of a pattern point: mapped, offset and nudged, then
 * wrapped into the image with v flipped (an image's first row is its
 * top); false off a `once` image. */
static bool map_xy(const ImageMap *m, Vec3 p, double *x, double *y)
{
	const ImagePixels *im = m->img;
	double u, v;
	if (!map_uv(m, p, &u, &v))
		return false;
	u += m->off_u + IMAP_EPS;
	v += m->off_v + IMAP_EPS;
	if (m->once && (u >= im->w || v >= im->h || u < 0 || v < 0))
		return false;
	*x = wrap(u, im->w);
	*y = wrap(-v, im->h);
	return true;
}

/* The colour at image coordinates x, y, interpolated as the map says. */
static Colour lookup(const ImageMap *m, double x, double y)
{
	switch (m->interpolate) {
	case IMAP_NEAREST: return pixel(m, x, y);
	case IMAP_BICUBIC: return sixteen(m, x, y);
	default: return four(m, x, y);
	}
}

Colour image_map_eval(const ImageMap *m, Vec3 p)
{
	double x, y;
	if (!map_xy(m, p, &x, &y))
		return clear_white;
	Colour c = lookup(m, x, y);
	if (m->img->premultiplied) {
		double a = 1.0 - c.t;
		if (a > IMAP_EPS) {
			c.r /= a;
			c.g /= a;
			c.b /= a;
		}
	}
	return c;
}

double image_map_pattern(const ImageMap *m, Vec3 p)
{
	double x, y;
	if (!map_xy(m, p, &x, &y))
		return 0.0;
	/* POV-Ray hands the pattern the pixels as stored (premultiplied or not) */
	Colour c = lookup(m, x, y);
	double v;
	if (m->use == IMAP_USE_ALPHA)
		v = m->img->has_alpha ? c.t : c.r;
	else
		v = 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
	return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* ---- bump maps ------------------------------------------------------------ */

/* A pixel's palette index, -1 without a palette; wrapped or clamped as
 * `pixel` does. */
static double index_at(const ImageMap *m, double fx, double fy)
{
	if (!m->img->index)
		return -1;
	return m->img->index[pixel_at(m, fx, fy)];
}

/* The grey and the palette index at image coordinates x, y, interpolated
 * as the map says: POV-Ray weighs the four or sixteen indices as it weighs
 * the colours and truncates, so an image without a palette reads -1. */
static void bump_sample(const ImageMap *m, double x, double y, double *grey, int *index,
                        Colour *colour)
{
	Colour c;
	double idx;
	if (m->interpolate == IMAP_NEAREST) {
		c = pixel(m, x, y);
		idx = index_at(m, x, y);
	} else if (m->interpolate != IMAP_BICUBIC) {
		c = four(m, x, y);
		double px = x + 0.5, py = y + 0.5;
		int ix = (int)px, iy = (int)py;
		double w[4];
		four_weights(m, px - ix, py - iy, w);
		idx = w[0] * index_at(m, ix, iy) + w[1] * index_at(m, ix - 1, iy) +
		      w[2] * index_at(m, ix, iy - 1) + w[3] * index_at(m, ix - 1, iy - 1);
	} else {
		c = sixteen(m, x, y);
		double px = x + 0.5, py = y + 0.5;
		int ix = (int)px, iy = (int)py;
		double fx[4], fy[4];
		cubic(fx, px);
		cubic(fy, py);
		idx = 0;
		for (int i = 0; i < 4; i++)
			for (int j = 0; j < 4; j++)
				idx += fx[i] * fy[j] * index_at(m, ix + i - 2, iy + j - 2);
	}
	*grey = 0.297 * c.r + 0.589 * c.g + 0.114 * c.b;
	*index = (int)idx;
	if (colour)
		*colour = c;
}

int image_map_material(const ImageMap *m, Vec3 p)
{
	double x, y;
	if (!map_xy(m, p, &x, &y))
		return 0;
	Colour c;
	int index;
	double grey;
	bump_sample(m, x, y, &grey, &index, &c);
	int k = index == -1 ? (int)(c.r * 255.0) : index;
	if (k > m->nmats)
		k %= m->nmats;
	return k < m->nmats ? k : m->nmats - 1;
}

static double wrap_once(double v, int n)
{
	if (v < 0)
		return v + n;
	return v >= n ? v - n : v;
}

Vec3 image_map_bump(const ImageMap *m, Vec3 p, Vec3 n, double amount)
{
	const ImagePixels *im = m->img;
	double x, y;
	if (!map_xy(m, p, &x, &y))
		return n;
	/* heights here, one pixel left and down, and one right and down */
	double g[3];
	int k[3];
	bump_sample(m, x, y, &g[0], &k[0], NULL);
	x = wrap_once(x - 1, im->w);
	y = wrap_once(y + 1, im->h);
	bump_sample(m, x, y, &g[1], &k[1], NULL);
	x = wrap_once(x + 2, im->w);
	bump_sample(m, x, y, &g[2], &k[2], NULL);
	bool greys = m->use != IMAP_USE_INDEX || k[0] == -1 || k[1] == -1 || k[2] == -1;
	Vec3 p1 = v3(0, amount * (greys ? g[0] : k[0]), 0);
	Vec3 p2 = v3(-1, amount * (greys ? g[1] : k[1]), 1);
	Vec3 p3 = v3(1, amount * (greys ? g[2] : k[2]), 1);
	Vec3 b = v3norm(v3cross(v3sub(p3, p2), v3sub(p1, p2)));
	/* that slope, in a frame whose y is the surface normal */
	Vec3 yp = n, xp = v3cross(n, v3(0, 1, 0));
	double len = v3len(xp);
	if (len < IMAP_EPS) {
		yp = fabs(n.y - 1) < IMAP_EPS ? v3(0, 1, 0) : v3(0, -1, 0);
		xp = v3(1, 0, 0);
		len = 1;
	}
	xp = v3scale(xp, 1 / len);
	Vec3 zp = v3norm(v3cross(xp, yp));
	return v3sub(v3add(v3scale(xp, b.x), v3scale(yp, b.y)), v3scale(zp, b.z));
}

bool image_map_can_transmit(const ImageMap *m)
{
	if (m->once)
		return true;
	const ImagePixels *im = m->img;
	size_t n = (size_t)im->w * im->h;
	for (size_t i = 0; i < n; i++)
		if (im->px[i * 5 + 3] != 0 || im->px[i * 5 + 4] != 0)
			return true;
	return false;
}
