/* photons.c: the photon map of POV-Ray 3.7 (lighting/photons.cpp and the
 * shooting tasks), written from its behaviour.
 *
 * What must match POV-Ray to the photon, and why: the picture is a sum over
 * the photons near each point divided by the area they were found in, so a
 * map of other photons is noise against POV-Ray's. The shooting grid (rings
 * of constant angle around the direction to the target's bounding sphere,
 * each started at a random phase), the random table it reads (32768
 * doubles from a default-seeded Mersenne Twister, as Boost makes them), the
 * colour rounding to RGBE and the direction to two bytes are therefore
 * POV-Ray's. So is the kd-tree: its median split by partial quicksort
 * decides the order of the photon array, and POV-Ray estimates the gather
 * radius from photons picked by the C library's rand() out of that array
 * (glibc's generator, reproduced here, unseeded). The gather's bounded
 * heap is POV-Ray's too, including that the first photon beyond a full
 * heap evicts the heap's top before the search radius shrinks.
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "base/bigmem.h"
#include "trace/photons.h"
#include "appearance/noise.h"

#define EPSILON 1e-10
#define RAND_COUNT 32768
#define PH_PI 3.14159265358979323846

/* ---- random numbers ----------------------------------------------------- */

/* POV-Ray's RandomDoubleSequence(0, 1, 32768) is the same mt19937 table
 * the patterns use (noise_rand, built once by noise_init). */

double photon_rand_next(PhotonRand *r)
{
	r->index = (r->index + 1) % RAND_COUNT;
	return noise_rand((size_t)r->index);
}

/* glibc's rand() from its default seed (the additive feedback generator of
 * random_r's TYPE_3). */
typedef struct {
	int32_t r[34];
	int i;
} CRand;

static void crand_init(CRand *c)
{
	c->r[0] = 1;
	for (int i = 1; i < 31; i++) {
		int64_t v = (16807LL * c->r[i - 1]) % 2147483647;
		if (v < 0)
			v += 2147483647;
		c->r[i] = (int32_t)v;
	}
	for (int i = 31; i < 34; i++)
		c->r[i] = c->r[i - 31];
	c->i = 34;
	/* the first 310 outputs are discarded */
	for (int n = 34; n < 344; n++) {
		uint32_t v = (uint32_t)c->r[(n - 31) % 34] + (uint32_t)c->r[(n - 3) % 34];
		c->r[n % 34] = (int32_t)v;
	}
	c->i = 344;
}

static int crand_next(CRand *c)
{
	int n = c->i++;
	uint32_t v = (uint32_t)c->r[(n - 31) % 34] + (uint32_t)c->r[(n - 3) % 34];
	c->r[n % 34] = (int32_t)v;
	return (int)(v >> 1);
}

/* ---- shooting ----------------------------------------------------------- */

/* v turned by angle a about the unit axis k (POV-Ray's axis rotation). */
static Vec3 rotate_about(Vec3 v, Vec3 k, double a)
{
	double c = cos(a), s = sin(a);
	double m00 = k.x * k.x + c * (1 - k.x * k.x), m01 = k.x * k.y * (1 - c) + k.z * s,
	       m02 = k.x * k.z * (1 - c) - k.y * s;
	double m10 = k.x * k.y * (1 - c) - k.z * s, m11 = k.y * k.y + c * (1 - k.y * k.y),
	       m12 = k.y * k.z * (1 - c) + k.x * s;
	double m20 = k.x * k.z * (1 - c) + k.y * s, m21 = k.y * k.z * (1 - c) - k.x * s,
	       m22 = k.z * k.z + c * (1 - k.z * k.z);
	return v3(v.x * m00 + v.y * m10 + v.z * m20, v.x * m01 + v.y * m11 + v.z * m21,
	          v.x * m02 + v.y * m12 + v.z * m22);
}

/* The frame toward the target's bounding sphere seen from `from`. */
typedef struct {
	Vec3 ctr, toctr, up, left;
	double rad, dist;
} Aim;

static void aim_frame(Aim *a, Vec3 from, bool parallel, Vec3 ldir)
{
	Vec3 t = v3sub(a->ctr, from);
	a->dist = v3len(t);
	a->toctr = v3norm(t);
	a->up = fabs(fabs(a->toctr.z) - 1) < 0.1 ? v3(0, 1, 0) : v3(0, 0, 1);
	a->left = v3norm(v3cross(parallel ? ldir : a->toctr, a->up));
}

/* A cylinder light's photon (POV-Ray's computeAttenuation): full within
 * the radius of the axis, fading to nothing at falloff, by the distance
 * of the photon's start (in the plane through the light across its
 * direction) from the light. */
static double cylinder_attenuation(const Light *l, Vec3 o)
{
	double len = v3len(v3sub(o, l->location));
	if (!(len < l->cyl_falloff))
		return 0;
	double d = 1 - len / l->cyl_falloff;
	double att = pow(d, l->tightness);
	double hi = 1 - l->cyl_radius / l->cyl_falloff;
	if (l->cyl_radius > 0 && len > l->cyl_radius) {
		/* cubic_spline(0, hi, d) */
		if (d < hi) {
			double q = d / hi;
			att *= (3 - 2 * q) * q * q;
		}
	}
	return att;
}

static double spot_attenuation(const Light *l, Vec3 dir)
{
	if (!l->spotlight)
		return 1;
	Vec3 s = v3norm(v3sub(l->point_at, l->location));
	double c = v3dot(dir, s);
	if (c <= 0)
		return 0;
	double att = pow(c, l->tightness);
	if (l->radius_cos > 0 && c < l->radius_cos) {
		/* POV-Ray's cubic_spline(falloff, radius, c) */
		if (c < l->falloff_cos)
			return 0;
		double q = (c - l->falloff_cos) / (l->radius_cos - l->falloff_cos);
		att *= (3 - 2 * q) * q * q;
	}
	return att;
}

void photon_shoot(const PhotonSettings *ps, const Light *l, Vec3 lo, Vec3 hi, double density,
                  PhotonRand *rnd, PhotonRayFn fn, void *ctx, Stats *st)
{
	noise_init();
	Aim aim;
	aim.ctr = v3scale(v3add(lo, hi), 0.5);
	aim.rad = v3len(v3sub(aim.ctr, lo));
	Vec3 ldir = v3norm(v3sub(l->point_at, l->location));
	aim_frame(&aim, l->location, l->parallel, ldir);
	bool area = l->ph_area_light && l->n1 > 0 && (l->n1 > 1 || l->n2 > 1);
	double spread = density * ps->spacing;
	if (!l->parallel)
		spread /= aim.dist;
	if (area)
		spread *= sqrt((double)l->n1 * l->n2);
	double dtheta = l->parallel ? spread : atan(spread);
	if (!(spread > 0))
		return;
	/* (POV-Ray's loop aims from a fresh frame each ring, so a light
	 * inside the bounding sphere changes only the range of angles) */
	double maxtheta;
	if (l->parallel)
		maxtheta = aim.rad;
	else if (aim.dist >= aim.rad)
		maxtheta = asin(aim.rad / aim.dist);
	else
		maxtheta = PH_PI;
	int nx = 1, ny = 1;
	if (area && !l->parallel) {
		nx = l->n1 > 0 ? l->n1 : 1;
		ny = l->n2 > 0 ? l->n2 : 1;
	}
	bool hit_once = false;
	for (double theta = 0; theta < maxtheta; theta += dtheta) {
		bool hit = false;
		double dphi = theta < EPSILON ? 2 * PH_PI
		            : l->parallel ? dtheta / theta : dtheta / sin(theta);
		Aim a = aim;
		double minphi = -PH_PI + dphi * photon_rand_next(rnd) * 0.5;
		double maxphi = PH_PI - dphi / 2 + (minphi + PH_PI);
		for (double phi = minphi; phi < maxphi; phi += dphi) {
			double jphi = phi + dphi * (photon_rand_next(rnd) - 0.5) * ps->jitter;
			double jtheta = theta + dtheta * (photon_rand_next(rnd) - 0.5) * ps->jitter;
			for (int ax = 0; ax < nx; ax++) {
				for (int ay = 0; ay < ny; ay++) {
					Vec3 o = l->location, d;
					if (nx * ny > 1) {
						Vec3 s1 = nx > 1 ? v3scale(l->axis1, ax / (double)(nx - 1) - 0.5) : v3(0, 0, 0);
						Vec3 s2 = ny > 1 ? v3scale(l->axis2, ay / (double)(ny - 1) - 0.5) : v3(0, 0, 0);
						o = v3add(o, v3add(s1, s2));
						aim_frame(&a, o, false, ldir);
						if (fabs(a.dist) < EPSILON) {
							a.up = v3(1, 0, 0);
							a.left = v3(0, 1, 0);
							a.toctr = v3(0, 0, 1);
						}
					}
					if (l->parallel) {
						d = ldir;
						double k = v3dot(d, a.toctr);
						o = v3add(a.ctr, v3scale(d, -k * a.dist));
						Vec3 v = rotate_about(v3scale(a.left, jtheta), ldir, jphi);
						o = v3add(o, v);
					} else {
						double s = sin(jtheta), c = cos(jtheta);
						Vec3 v = v3add(v3scale(a.left, -s), v3scale(a.toctr, c));
						d = rotate_about(v, a.toctr, jphi);
					}
					double att = (l->cylinder ? cylinder_attenuation(l, o) : spot_attenuation(l, d)) /
					             (nx * ny);
					st->photons_shot++;
					if (att < 0.00001)
						continue;
					if (fn(ctx, o, d, rgb_scale(l->colour, att), spread))
						hit = true;
				}
			}
		}
		if (hit)
			hit_once = true;
		if (hit_once && !hit && theta > ps->autostop * maxtheta)
			break;
	}
}

/* ---- storing ------------------------------------------------------------ */

static void to_rgbe(unsigned char e[4], RGB c)
{
	float r = (float)c.r, g = (float)c.g, b = (float)c.b;
	float v = r;
	if (g > v)
		v = g;
	if (b > v)
		v = b;
	if (v < 1e-32f) {
		e[0] = e[1] = e[2] = e[3] = 0;
		return;
	}
	if (v != v) {
		/* a photon darkened to NaN by a too-short media interval: POV-Ray's
		 * conversion leaves black (mantissas 0, exponent byte 250) */
		e[0] = e[1] = e[2] = 0;
		e[3] = 250;
		return;
	}
	int ex;
	v = (float)(frexp(v, &ex) * 256.0 / v);
	e[0] = (unsigned char)(r * v);
	e[1] = (unsigned char)(g * v);
	e[2] = (unsigned char)(b * v);
	e[3] = (unsigned char)(ex + 250);
}

/* 2^(e - 258) per RGBE exponent byte, as floats (make_tabs fills it): a
 * gather decodes up to gather_max colours, and ldexp was a tenth of a
 * caustics scene's instructions */
static float rgbe_scale[256];

RGB photon_colour(const Photon *ph)
{
	if (!ph->rgbe[3])
		return rgb(0, 0, 0);
	float f = rgbe_scale[ph->rgbe[3]];
	return rgb(ph->rgbe[0] * f, ph->rgbe[1] * f, ph->rgbe[2] * f);
}

/* sin and cos of k*pi/127, k = -127..127, as POV-Ray tabulates them */
static double sin_tab[255], cos_tab[255];
static bool tab_ready;

static void make_tabs(void)
{
	if (tab_ready)
		return;
	for (int i = 0; i < 255; i++) {
		double t = (double)(i - 127) * PH_PI / 127.0;
		sin_tab[i] = sin(t);
		cos_tab[i] = cos(t);
	}
	for (int e = 0; e < 256; e++)
		rgbe_scale[e] = (float)ldexp(1.0, e - (250 + 8));
	tab_ready = true;
}

Vec3 photon_direction(const Photon *ph)
{
	int t = ph->theta + 127, p = ph->phi + 127;
	double cx = cos_tab[t];
	return v3(cx * cos_tab[p], sin_tab[t], cx * sin_tab[p]);
}

void photon_store(PhotonMap *m, Vec3 p, Vec3 from, RGB col)
{
	if (m->n == m->cap) {
		int cap = m->cap ? 2 * m->cap : 16384;
		Photon *np = realloc(m->ph, (size_t)cap * sizeof *np);
		if (!np) {
			m->failed = true;
			return;
		}
		m->ph = np;
		m->cap = cap;
	}
	Photon *ph = &m->ph[m->n++];
	to_rgbe(ph->rgbe, col);
	ph->loc[0] = (float)p.x;
	ph->loc[1] = (float)p.y;
	ph->loc[2] = (float)p.z;
	ph->axis = 0;
	Vec3 d = v3norm(v3sub(from, p));
	double dl = sqrt(d.x * d.x + d.z * d.z);
	double phi = acos(d.x / dl);
	if (d.z < 0)
		phi = -phi;
	if (phi != phi)
		phi = 0;        /* straight up or down (x86 turns NaN into 0 here) */
	double theta = acos(dl);
	if (d.y < 0)
		theta = -theta;
	ph->theta = (signed char)(theta * 127.0 / PH_PI);
	ph->phi = (signed char)(phi * 127.0 / PH_PI);
}

/* ---- the kd-tree ---------------------------------------------------------- */

static void swap_ph(Photon *a, int i, int j)
{
	Photon t = a[i];
	a[i] = a[j];
	a[j] = t;
}

/* Partial quicksort on axis d that leaves the median at mid: a
 * median-of-three pivot moved to `left`, then only the side holding mid
 * is sorted further (POV-Ray's halfSortRec, step for step, because the
 * array order it leaves decides which photons the radius estimate picks). */
static void half_sort(Photon *a, int left, int right, int d, int mid)
{
	while (left < right) {
		swap_ph(a, (left + right) >> 1, left + 1);
		if (a[left + 1].loc[d] > a[right].loc[d])
			swap_ph(a, left + 1, right);
		if (a[left].loc[d] > a[right].loc[d])
			swap_ph(a, left, right);
		if (a[left + 1].loc[d] > a[left].loc[d])
			swap_ph(a, left + 1, left);
		int j = left + 1, k = right;
		float pivot;
		while (j <= k) {
			pivot = a[left].loc[d];
			for (j++; j <= right && a[j].loc[d] < pivot; j++) {
			}
			for (k--; k >= left && a[k].loc[d] > pivot; k--) {
			}
			if (j < k)
				swap_ph(a, j, k);
		}
		swap_ph(a, left, k);
		if (k - left > 0 && mid >= left && mid < k)
			right = k - 1;
		else if (right - k > 0 && mid > k && mid <= right)
			left = k + 1;
		else
			break;
	}
}

static void subdivide(Photon *a, int start, int end)
{
	while (start <= end) {
		if (start == end) {
			a[start].axis = 0;
			return;
		}
		float lo[3] = {1e10f, 1e10f, 1e10f}, hi[3] = {-1e10f, -1e10f, -1e10f};
		for (int i = start; i <= end; i++)
			for (int j = 0; j < 3; j++) {
				if (a[i].loc[j] < lo[j])
					lo[j] = a[i].loc[j];
				if (a[i].loc[j] > hi[j])
					hi[j] = a[i].loc[j];
			}
		int d = 0;
		if (hi[1] - lo[1] > hi[d] - lo[d])
			d = 1;
		if (hi[2] - lo[2] > hi[d] - lo[d])
			d = 2;
		int mid = (start + end) >> 1;
		if (end - start >= 2)
			half_sort(a, start, end, d, mid);
		a[mid].axis = (unsigned char)d;
		subdivide(a, start, mid - 1);
		start = mid + 1;
	}
}

/* The bounds of the photons of subtree [start, end], kept at its node
 * (mid). The gather skips a subtree its sphere cannot reach: two thirds
 * of the searches of a caustics scene find nothing, and without bounds
 * each walked some 30 to 90 nodes to learn it. Only the array matters, not
 * whether its split axes are a valid tree (a loaded file's may not be). */
static void box_build(float (*box)[6], const Photon *a, int start, int end)
{
	int mid = (start + end) >> 1;
	float *b = box[mid];
	for (int k = 0; k < 3; k++)
		b[k] = b[k + 3] = a[mid].loc[k];
	for (int side = 0; side < 2; side++) {
		int s = side ? mid + 1 : start, e = side ? end : mid - 1;
		if (s > e)
			continue;
		box_build(box, a, s, e);
		const float *c = box[(s + e) >> 1];
		for (int k = 0; k < 3; k++) {
			if (c[k] < b[k])
				b[k] = c[k];
			if (c[k + 3] > b[k + 3])
				b[k + 3] = c[k + 3];
		}
	}
}

static void make_boxes(PhotonMap *m)
{
	free(m->box);
	free(m->xyz);
	m->box = NULL;
	m->xyz = NULL;
	if (m->n <= 0)
		return;
	m->box = malloc((size_t)m->n * sizeof *m->box);
	if (m->box)
		box_build(m->box, m->ph, 0, m->n - 1);
	m->xyz = malloc((size_t)m->n * 3 * sizeof *m->xyz);
	if (m->xyz)
		for (int i = 0; i < m->n; i++)
			memcpy(m->xyz + 3 * i, m->ph[i].loc, sizeof m->ph[i].loc);
}

/* The count grid. Four fifths of a caustics scene's gathers are at points
 * with no photon within even the expanded radius, and each walked some 20
 * tree nodes to learn it. The counts, summed from the grid's low corner,
 * give the photons in any box of cells with eight reads; a gather whose
 * search box (the point -+ the radius: the flattened distance is never
 * less than the plain one) covers only empty cells finds nothing, exactly
 * as the walk would. Cells are about half the gather radius, fewer if the
 * grid would pass GRID_CELLS. A photon's cell and the query's are found by
 * the same monotone arithmetic, so no photon in the box is missed. */
#define GRID_CELLS (1 << 20)

static int grid_cell(const PhotonMap *m, int k, double x)
{
	double c = (x - m->glo[k]) * m->ginv;
	if (!(c >= 0))
		return 0;
	if (c >= m->gn[k])
		return m->gn[k] - 1;
	return (int)c;
}

/* index of the sum of cells [0, i) x [0, j) x [0, k) */
static size_t grid_at(const PhotonMap *m, int i, int j, int k)
{
	return ((size_t)k * (size_t)(m->gn[1] + 1) + (size_t)j) * (size_t)(m->gn[0] + 1) + (size_t)i;
}

static void make_grid(PhotonMap *m)
{
	free(m->sum);
	m->sum = NULL;
	if (m->n <= 0 || !m->box || !(m->min_rad > 0))
		return;
	const float *b = m->box[(m->n - 1) >> 1];
	double ext[3], vol = 1, side = m->min_rad * 0.5;
	for (int k = 0; k < 3; k++) {
		m->glo[k] = b[k];
		ext[k] = (double)b[k + 3] - b[k];
	}
	for (;;) {
		vol = 1;
		for (int k = 0; k < 3; k++) {
			double c = floor(ext[k] / side) + 1;
			vol *= c;
		}
		if (vol <= GRID_CELLS)
			break;
		side *= 1.25;
	}
	m->ginv = 1 / side;
	for (int k = 0; k < 3; k++)
		m->gn[k] = (int)floor(ext[k] / side) + 1;
	size_t cells = (size_t)(m->gn[0] + 1) * (size_t)(m->gn[1] + 1) * (size_t)(m->gn[2] + 1);
	m->sum = bigmem_calloc(cells, sizeof *m->sum);   /* ~1,000 pages: huge ones */
	if (!m->sum)
		return;
	for (int i = 0; i < m->n; i++) {
		const float *l = m->ph[i].loc;
		m->sum[grid_at(m, grid_cell(m, 0, l[0]) + 1, grid_cell(m, 1, l[1]) + 1,
		               grid_cell(m, 2, l[2]) + 1)]++;
	}
	/* prefix sums along each axis in turn: each entry adds the one before
	 * it along that axis (step entries back) */
	size_t step[3] = {1, (size_t)(m->gn[0] + 1), (size_t)(m->gn[0] + 1) * (size_t)(m->gn[1] + 1)};
	for (int a = 0; a < 3; a++)
		for (int k = 1; k <= m->gn[2]; k++)
			for (int j = 1; j <= m->gn[1]; j++)
				for (int i = 1; i <= m->gn[0]; i++) {
					size_t at = grid_at(m, i, j, k);
					m->sum[at] += m->sum[at - step[a]];
				}
}

/* Whether the cells the box p -+ size covers hold no photon. */
static bool grid_empty(const PhotonMap *m, const double p[3], double size)
{
	int lo[3], hi[3];
	/* (widened: p -+ size rounds, and a photon just inside must count) */
	size = size * 1.000001 + 1e-30;
	for (int k = 0; k < 3; k++) {
		/* a box wholly outside the grid on one side holds none */
		if (p[k] + size < m->glo[k] || (p[k] - size - m->glo[k]) * m->ginv >= m->gn[k])
			return true;
		lo[k] = grid_cell(m, k, p[k] - size);
		hi[k] = grid_cell(m, k, p[k] + size) + 1;
	}
	int32_t c = m->sum[grid_at(m, hi[0], hi[1], hi[2])] - m->sum[grid_at(m, lo[0], hi[1], hi[2])] -
	            m->sum[grid_at(m, hi[0], lo[1], hi[2])] - m->sum[grid_at(m, hi[0], hi[1], lo[2])] +
	            m->sum[grid_at(m, lo[0], lo[1], hi[2])] + m->sum[grid_at(m, lo[0], hi[1], lo[2])] +
	            m->sum[grid_at(m, hi[0], lo[1], lo[2])] - m->sum[grid_at(m, lo[0], lo[1], lo[2])];
	return c == 0;
}

/* ---- gathering ------------------------------------------------------------ */

typedef struct {
	const PhotonMap *m;
	double pt[3];
	Vec3 norm;
	bool flatten;
	double dmax, sqrt_dmax;
	int target, n;
	bool heaped;                   /* list is a heap (it filled) */
	const Photon **list;
	double *dist;
} Gather;

/* The bounded max-heap of POV-Ray's gather. Until it is full it is only a
 * list (most gathers never fill it); the first photon after that makes it
 * a heap. Which photons it holds is POV-Ray's, whatever the heap's inner
 * order: the farthest is evicted, and the first photon beyond a full heap
 * evicts it even if that photon is farther still. */
static void heap_insert(Gather *g, const Photon *ph, double d)
{
	g->dist[g->n] = d;
	g->list[g->n] = ph;
	g->n++;
}

/* entry k (from 1) moved down until neither child is farther */
static void sift_down(Gather *g, int k)
{
	double d = g->dist[k - 1];
	const Photon *ph = g->list[k - 1];
	for (int c = 2 * k; c <= g->n; k = c, c = 2 * k) {
		if (c < g->n && g->dist[c] > g->dist[c - 1])
			c++;
		if (!(g->dist[c - 1] > d))
			break;
		g->dist[k - 1] = g->dist[c - 1];
		g->list[k - 1] = g->list[c - 1];
	}
	g->dist[k - 1] = d;
	g->list[k - 1] = ph;
}

static void heap_replace_top(Gather *g, const Photon *ph, double d)
{
	if (!g->heaped) {
		for (int k = g->n / 2; k >= 1; k--)
			sift_down(g, k);
		g->heaped = true;
	}
	int k = 1, k2 = 2;
	for (; k2 < g->n; k = k2, k2 += k) {
		double a = g->dist[k2 - 1], b = g->dist[k2];
		if (b > a) {
			a = b;
			k2++;
		}
		if (!(a > d))
			break;
		g->dist[k - 1] = a;
		g->list[k - 1] = g->list[k2 - 1];
	}
	if (k2 == g->n && g->dist[k2 - 1] > d) {
		g->dist[k - 1] = g->dist[k2 - 1];
		g->list[k - 1] = g->list[k2 - 1];
		k = k2;
	}
	g->dist[k - 1] = d;
	g->list[k - 1] = ph;
	g->dmax = g->dist[0];
}

/* POV-Ray's recursive search (gatherPhotonsRec), walked with a stack of its
 * own: a node, then the subtree on the query's side of its split, then the
 * other subtree if the search sphere (as it has shrunk by then) still
 * crosses the split. The same nodes in the same order as the recursion, so
 * the same heap; a recursive call per node cost about four times the
 * instructions of the node's own work. */
typedef struct {
	int start, end;
	bool right;                    /* the subtree above the split */
	double at, split;
} Deferred;

#define LEAF 8

static inline double gap(double lo, double hi)
{
	double e = lo > hi ? lo : hi;
	return e > 0 ? e : 0;
}

/* A photon within reach: into the gather, and once it is full the reach
 * shrinks to its farthest (heap_replace_top's rule). */
static inline void offer(Gather *g, const Photon *ph, double d, double *dmax, double *r)
{
	if (g->n + 1 > g->target) {
		heap_replace_top(g, ph, d);
		*dmax = g->dmax;
		*r = sqrt(*dmax);
	} else {
		heap_insert(g, ph, d);
	}
}

static void gather_tree(Gather *g, int start, int end)
{
	const Photon *ph0 = g->m->ph;
	const float (*box)[6] = (const float (*)[6])g->m->box;
	const float *xyz = g->m->xyz;
	const double px = g->pt[0], py = g->pt[1], pz = g->pt[2];
	const double nx = g->norm.x, ny = g->norm.y, nz = g->norm.z;
	const bool flatten = g->flatten;
	double dmax = g->dmax, r = g->sqrt_dmax;
	/* one deferred subtree per level: a balanced tree of 2^31 photons
	 * is 31 levels deep */
	Deferred stack[40];
	int top = 0;
	for (;;) {
		int mid = (start + end) >> 1;
		/* (a leaf's box is its photon, which the tests below reject
		 * as surely) */
		if (box && start != end) {
			/* the squared distance to the subtree's bounds: no more than
			 * any of its photons' d (rounding is monotone and the sum is
			 * taken in the same order), so a skipped subtree holds no
			 * photon the heap would take */
			const float *b = box[mid];
			/* (the larger of the two sides' gaps, or 0: the same
			 * values as choosing by the side, without branches) */
			double e0 = gap(b[0] - px, px - b[3]);
			double e1 = gap(b[1] - py, py - b[4]);
			double e2 = gap(b[2] - pz, pz - b[5]);
			if (e0 * e0 + e1 * e1 + e2 * e2 >= dmax)
				goto next;
			if (end - start < LEAF && xyz) {
				/* a small subtree: its photons in array order */
				for (int i = start; i <= end; i++) {
					const float *l = xyz + 3 * i;
					double v0 = l[0] - px, v1 = l[1] - py, v2 = l[2] - pz;
					double d = v0 * v0 + v1 * v1 + v2 * v2;
					if (flatten) {
						double f = fabs(nx * v0 + ny * v1 + nz * v2);
						d += f * d * 16;
					}
					if (d < dmax)
						offer(g, &ph0[i], d, &dmax, &r);
				}
				goto next;
			}
		}
		const Photon *ph = &ph0[mid];
		int axis = ph->axis;
		double at = g->pt[axis], split = ph->loc[axis];
		double va = split - at;
		if (!(va * va > dmax)) {
			double v0 = ph->loc[0] - px, v1 = ph->loc[1] - py, v2 = ph->loc[2] - pz;
			double d = v0 * v0 + v1 * v1 + v2 * v2;
			if (flatten) {
				/* an ellipsoid flattened along the normal: no
				 * bleeding round sharp corners */
				double f = fabs(nx * v0 + ny * v1 + nz * v2);
				d += f * d * 16;
			}
			if (d < dmax)
				offer(g, ph, d, &dmax, &r);
		}
		int ns, ne;                /* the near subtree, if searched */
		bool go;
		if (at - split < 0) {
			go = at - r < split && mid - 1 >= start;
			ns = start;
			ne = mid - 1;
			/* (the radius only shrinks: a side out of reach now
			 * stays so) */
			if (end >= mid + 1 && at + r > split)
				stack[top++] = (Deferred){mid + 1, end, true, at, split};
		} else {
			go = at + r > split && end >= mid + 1;
			ns = mid + 1;
			ne = end;
			if (mid - 1 >= start && at - r < split)
				stack[top++] = (Deferred){start, mid - 1, false, at, split};
		}
		if (go) {
			start = ns;
			end = ne;
			continue;
		}
	next:
		/* the next deferred subtree the sphere still reaches */
		for (;;) {
			if (top == 0) {
				g->sqrt_dmax = r;
				return;
			}
			const Deferred *df = &stack[--top];
			if (df->right ? df->at + r > df->split : df->at - r < df->split) {
				start = df->start;
				end = df->end;
				break;
			}
		}
	}
}

static int gather_once(Gather *g, double size, double *r)
{
	g->n = 0;
	g->heaped = false;
	g->dmax = size * size;
	g->sqrt_dmax = size;
	if (g->m->n > 0 && !(g->m->sum && grid_empty(g->m, g->pt, size)))
		gather_tree(g, 0, g->m->n - 1);
	*r = g->sqrt_dmax;
	return g->n;
}

int photon_gather(const PhotonMap *m, const PhotonSettings *ps, Vec3 p, Vec3 N,
                  const Photon **out, double *radius)
{
	int max = ps->gather_max;
	const Photon *spare[max];
	double dist[max], dist2[max];
	Gather g = {m, {p.x, p.y, p.z}, N, true, 0, 0, max, 0, false, out, dist};
	double size = m->min_rad, r;
	int n = gather_once(&g, size, &r);
	double prev = n / (r * r);
	if (prev == 0)
		prev = 1e-16;
	for (int step = 1; n < ps->gather_min && step < m->steps; step++) {
		size += m->rad_step;
		Gather g2 = g;
		g2.list = spare;
		g2.dist = dist2;
		double r2;
		int n2 = gather_once(&g2, size, &r2);
		double dens = n2 / (r2 * r2);
		if ((dens - prev) / prev < ps->expand_tolerance || (n2 < ps->expand_min && n2 > 0)) {
			prev = dens == 0 ? 1e-16 : dens;
			r = r2;
			n = n2;
			memcpy(out, spare, (size_t)n * sizeof *out);
		} else {
			break;
		}
	}
	*radius = r;
	return n;
}

/* POV-Ray's setGatherOptions: without a given radius, the radius that
 * would hold gather_max photons at the mean density of photons picked at
 * random, widened where many of them sit in sparse regions. A media map's
 * photons fill a volume: its densities are per volume, and its radius is
 * doubled at the end. cr is the one C rand() sequence both maps draw from. */
static void choose_radius(PhotonMap *m, const PhotonSettings *ps, bool media, CRand *cr,
                          double mult)
{
	if (m->min_rad <= 0) {
		int max = ps->gather_max;
		const Photon **list = malloc((size_t)max * sizeof *list);
		double *dist = malloc((size_t)max * sizeof *dist);
		if (!list || !dist) {
			free(list);
			free(dist);
			m->failed = true;
			m->min_rad = 1;
			return;
		}
		int samples = m->n / 20;
		if (samples > 1000)
			samples = 1000;
		if (samples < 100)
			samples = 100;
		double sum = 0;
		for (int i = 0; i < samples; i++) {
			const Photon *ph = &m->ph[crand_next(cr) % m->n];
			Gather g = {m, {ph->loc[0], ph->loc[1], ph->loc[2]}, v3(0, 0, 0), false, 0, 0, max, 0,
			            false, list, dist};
			double r;
			int n = gather_once(&g, 10000000.0, &r);
			double dens = r <= 0 ? sum / i : media ? 3.0 * n / (4.0 * PH_PI * r * r * r)
			            : n / (PH_PI * r * r);
			sum += dens;
		}
		double avg = sum / samples;
		/* (POV-Ray's cube root is pow(x, 0.3333)) */
		m->min_rad = media ? pow(3.0 * max / (avg * PH_PI * 4.0), 0.3333) : sqrt(max / (avg * PH_PI));
		int less = 0;
		for (int i = 0; i < samples; i++) {
			const Photon *ph = &m->ph[crand_next(cr) % m->n];
			Gather g = {m, {ph->loc[0], ph->loc[1], ph->loc[2]}, v3(0, 0, 0), false, 0, 0, max, 0,
			            false, list, dist};
			double r;
			int n = gather_once(&g, m->min_rad, &r);
			if (r > 0) {
				double dens = media ? 3.0 * n / (4.0 * PH_PI * r * r * r) : n / (PH_PI * r * r);
				if (dens < avg * 0.7 && dens > avg * 0.05)
					less++;
			}
		}
		m->min_rad *= 1.0 + 20.0 * ((double)less / samples);
		free(list);
		free(dist);
	}
	m->min_rad *= mult;
	if (media)
		m->min_rad *= 2;
	m->rad_step = m->min_rad * 2;
}

/* The kd-trees (unless the maps come sorted from a file) and the gather
 * radii, which both ways read one sequence of rand(). */
static void build_maps(PhotonMap *m, PhotonMap *media, const PhotonSettings *ps, bool sorted)
{
	make_tabs();
	CRand cr;
	crand_init(&cr);
	m->steps = 2;
	m->min_rad = ps->radius;
	if (m->n > 0) {
		if (!sorted)
			subdivide(m->ph, 0, m->n - 1);
		make_boxes(m);
		choose_radius(m, ps, false, &cr, ps->radius_mult);
		make_grid(m);
	}
	if (!media)
		return;
	media->steps = 2;
	media->min_rad = ps->media_radius;
	if (media->n > 0) {
		if (!sorted)
			subdivide(media->ph, 0, media->n - 1);
		make_boxes(media);
		choose_radius(media, ps, true, &cr, ps->media_radius_mult);
		make_grid(media);
	}
}

void photon_map_build(PhotonMap *m, PhotonMap *media, const PhotonSettings *ps)
{
	build_maps(m, media, ps, false);
}

/* ---- the photon file ------------------------------------------------------ */

/* POV-Ray 3.7's layout (its PhotonSortingTask::save on a little-endian
 * machine): per map an int32 count, then 20 bytes a photon, in the order
 * of the balanced kd-tree: three floats, RGBE, axis, theta, phi and a
 * byte of padding (written as 0). The surface map comes first. */
enum { FILE_PHOTON = 20 };

static void put32(unsigned char *b, uint32_t v)
{
	for (int i = 0; i < 4; i++)
		b[i] = (unsigned char)(v >> (8 * i));
}

static uint32_t get32(const unsigned char *b)
{
	return (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
}

static bool write_map(FILE *f, const PhotonMap *m)
{
	unsigned char b[FILE_PHOTON];
	put32(b, m ? (uint32_t)m->n : 0);
	if (fwrite(b, 4, 1, f) != 1)
		return false;
	for (int i = 0; m && i < m->n; i++) {
		const Photon *ph = &m->ph[i];
		for (int k = 0; k < 3; k++) {
			uint32_t u;
			memcpy(&u, &ph->loc[k], sizeof u);
			put32(b + 4 * k, u);
		}
		memcpy(b + 12, ph->rgbe, 4);
		b[16] = ph->axis;
		b[17] = (unsigned char)ph->theta;
		b[18] = (unsigned char)ph->phi;
		b[19] = 0;
		if (fwrite(b, sizeof b, 1, f) != 1)
			return false;
	}
	return true;
}

int photon_map_save(const PhotonMap *m, const PhotonMap *media, const char *path)
{
	FILE *f = fopen(path, "wb");
	if (!f)
		return errno ? errno : EIO;
	bool ok = write_map(f, m) && write_map(f, media);
	int err = ok ? 0 : errno ? errno : EIO;
	if (fclose(f) != 0 && ok)
		err = errno ? errno : EIO;
	return err;
}

/* One map of the file from offset *at (its count and photons, which the
 * parser checked are all there). */
static bool read_map(PhotonMap *m, const unsigned char *b, size_t len, size_t *at)
{
	if (len - *at < 4)
		return true;
	uint32_t n = get32(b + *at);
	*at += 4;
	if (n > (len - *at) / FILE_PHOTON)
		return true;
	if (m && n > 0) {
		m->ph = malloc((size_t)n * sizeof *m->ph);
		if (!m->ph)
			return false;
		m->n = m->cap = (int)n;
		for (uint32_t i = 0; i < n; i++) {
			const unsigned char *r = b + *at + (size_t)i * FILE_PHOTON;
			Photon *ph = &m->ph[i];
			for (int k = 0; k < 3; k++) {
				uint32_t u = get32(r + 4 * k);
				memcpy(&ph->loc[k], &u, sizeof u);
			}
			memcpy(ph->rgbe, r + 12, 4);
			ph->axis = r[16] > 2 ? 0 : r[16];
			ph->theta = (signed char)r[17];
			ph->phi = (signed char)r[18];
		}
	}
	*at += (size_t)n * FILE_PHOTON;
	return true;
}

bool photon_map_load(PhotonMap *m, PhotonMap *media, const PhotonSettings *ps, const unsigned char *b,
                     size_t len)
{
	size_t at = 0;
	if (!read_map(m, b, len, &at) || !read_map(media, b, len, &at))
		return false;
	build_maps(m, media, ps, true);
	return true;
}

void photon_map_free(PhotonMap *m)
{
	free(m->ph);
	free(m->box);
	free(m->sum);
	free(m->xyz);
	m->xyz = NULL;
	m->ph = NULL;
	m->box = NULL;
	m->sum = NULL;
	m->n = m->cap = 0;
}
