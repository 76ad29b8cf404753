/* render.c: the pixel loop, antialiasing and threads.
 *
 * The image is cut into 32x32 blocks aligned to the image's top-left
 * corner, and threads take blocks from a shared counter. Everything a block
 * computes depends only on the block and the scene: a centre sample is a
 * pure function of its pixel, jitter is a hash of the sample position, and
 * every block is rendered whole even when only part of it lies in a
 * partial-render window. So the picture is bit-identical for any thread
 * count and for any window.
 *
 * POV-Ray's method 1 compares a block's first row and column with the row
 * above and the column to the left, which it traces again for each block:
 * 2-5% of the camera samples of an antialiased picture. snell traces every
 * centre sample of the block grid first, in a pass of its own, keeping each
 * block's last row and column aside; the antialiasing pass then reads its
 * neighbours from there and traces only the ones outside the grid. The
 * picture is the same, and so are the counts for any thread count.
 *
 * Antialiasing follows POV-Ray 3.7 (pov-semantics §7): method 1 compares
 * each centre sample with its left and upper neighbours and supersamples on
 * a d x d grid, keeping the centre as one sample; method 2 traces pixel
 * corners and subdivides recursively. Colour differences are taken on
 * values raised to working-gamma/2.5, plus the transmit difference.
 */
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "base/bigmem.h"
#include "trace/camera.h"
#include "trace/focal.h"
#include "trace/render.h"

#define BLOCK 32
/* Every worker runs on a thread of its own with this much stack: the
 * tracer recurses once per trace level (up to 256), and the main thread's
 * stack is whatever `ulimit -s` left it. The size is reserved, not used;
 * pages are touched only as deep as rays go. */
#define WORKER_STACK ((size_t)16 << 20)

volatile sig_atomic_t render_interrupted;

typedef struct { float r, g, b, t; } Px;
typedef struct { float v[4]; } Enc;

typedef struct {
	const Tracer *tr;
	const Camera *cam;
	const FocalBlur *fb;            /* NULL: no focal blur */
	const RenderParams *p;
	int bx, by;                    /* blocks across and down */
	int ox, oy;                    /* the block grid's top-left pixel */
	atomic_int next;
	atomic_int done;
	float *out;
	/* method 1: the centre samples of each block-row's last row (by rows
	 * of gw) and of each block-column's last column (bx columns of gh),
	 * gw x gh being the block grid's size in pixels, clipped to the image */
	Px *edge_row, *edge_col;
	int gw, gh;
	int passes;                    /* 2: method 1's centres take a pass of their own,
	                                * so the picture's pass finds them in out */
	pthread_mutex_t progress_lock;
	double t_start;
} Job;

/* Each worker's state, and every buffer it writes, starts on a cache line
 * of its own and fills whole lines (line_alloc), so that no two workers
 * ever write one line: with the buffers packed by malloc, where they
 * happened to meet depended on the heap (even the length of a +L path
 * moved it), and two threads cost up to 1.4 times one thread's CPU. */
#define LINE 64

typedef struct {
	_Alignas(LINE) Job *job;
	Stats st;
	Px *grid;                      /* method 2: sub-sample cache of one pixel */
	unsigned char *have;
	Px *blk;                       /* method 1 / 2: block values */
	unsigned char *mark;
	Enc *egrid, *eblk;             /* the colours of grid and blk, encoded */
} Worker;

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* A well-mixed 64-bit hash (splitmix64's finaliser). */
static uint64_t mix64(uint64_t z)
{
	z += 0x9e3779b97f4a7c15ULL;
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

/* camera_ray's ray, read again one coordinate at a time before it is
 * passed on by value (why: colour_reread in base/colour.h). Returned, not
 * built in place: a compound literal in the call is a temporary that
 * GCC copies with 16-byte loads again. */
static inline Ray ray_reread(const Ray *r)
{
	return (Ray){v3reread(&r->o), v3reread(&r->d)};
}

/* The colour of camera ray r, read again one channel at a time as it
 * comes back. */
static inline Colour camera_colour(Worker *w, const Ray *r)
{
	Colour c = trace_camera_ray(w->job->tr, ray_reread(r), &w->st, NULL);
	return colour_reread(&c);
}

/* Jitter offsets in [-0.5, 0.5), a pure function of the unjittered sample
 * position, so a sample shared by two pixels or two blocks is the same
 * sample. POV-Ray uses a table of its own here; ours is a hash. */
static void jitter_at(double x, double y, double *jx, double *jy)
{
	int64_t ix = (int64_t)floor(x * 4096.0 + 0.5);
	int64_t iy = (int64_t)floor(y * 4096.0 + 0.5);
	uint64_t h = mix64((uint64_t)ix * 0x100000001b3ULL ^ mix64((uint64_t)iy));
	*jx = (double)(h >> 40) / (double)(1 << 24) - 0.5;
	*jy = (double)((h >> 16) & 0xffffff) / (double)(1 << 24) - 0.5;
}

static Px sample(Worker *w, double x, double y)
{
	const Job *j = w->job;
	/* after a signal the rest of the block costs nothing; it is thrown away */
	if (render_interrupted) {
		Px none = {0, 0, 0, 0};
		return none;
	}
	Colour c;
	if (j->fb) {
		c = focal_sample(j->fb, j->tr, j->cam, x, y, j->p->width, j->p->height, &w->st);
	} else if (j->cam->type == CAM_MESH) {
		/* a mesh camera's rays per pixel: the mean of those that exist */
		Colour sum = {0, 0, 0, 0, 0};
		int n = 0, rays = camera_rays(j->cam);
		for (int k = 0; k < rays; k++) {
			Ray r;
			if (!camera_ray_k(j->cam, x, y, j->p->width, j->p->height, k, &r))
				continue;
			Colour ck = camera_colour(w, &r);
			sum.r += ck.r;
			sum.g += ck.g;
			sum.b += ck.b;
			sum.f += ck.f;
			sum.t += ck.t;
			n++;
		}
		if (n == 0) {
			Px none = {0, 0, 0, 1};
			return none;
		}
		c = (Colour){sum.r / n, sum.g / n, sum.b / n, sum.f / n, sum.t / n};
	} else {
		Ray r;
		if (!camera_ray(j->cam, x, y, j->p->width, j->p->height, &r)) {
			Px none = {0, 0, 0, 1};
			return none;
		}
		c = camera_colour(w, &r);
	}
	Px px = {(float)c.r, (float)c.g, (float)c.b, (float)c.t};
	return px;
}

/* A sample as sample() returned it (in two registers of two channels
 * each), read again one channel at a time: GCC joined the halves through
 * the stack and read them back with one 16-byte load, which waited for
 * the two 8-byte stores (why: colour_reread in base/colour.h). */
static inline Px px_reread(const Px *p)
{
	const volatile Px *v = p;
	return (Px){v->r, v->g, v->b, v->t};
}

static Px sample_jittered(Worker *w, double x, double y, double scale)
{
	if (w->job->p->jitter && scale > 0) {
		double jx, jy;
		jitter_at(x, y, &jx, &jy);
		x += jx * scale;
		y += jy * scale;
	}
	return sample(w, x, y);
}

/* A sample's colour raised to the antialiasing exponent, computed once
 * when the sample is stored: a pixel is compared with up to six others.
 * The arithmetic is POV-Ray's (PowerLawGammaCurve::Encode and
 * Colour_Distance_RGBT): single-precision pow of the colour clamped at
 * zero, an exponent within 0.01 of 1 taken as none (no clamp either), the
 * distance summed in single precision; the transmit channel is compared as
 * it is. powf also costs less than the double pow it replaced, which was a
 * few percent of an antialiased scene. */
static Enc encode(const RenderParams *p, Px c)
{
	float e = (float)p->aa_exponent;
	if (fabsf(1.0f - e) <= 0.01f) {
		Enc q = {{c.r, c.g, c.b, c.t}};
		return q;
	}
	/* fmaxf's answers (a NaN gives 0) without its three calls */
	float r = c.r > 0 ? c.r : 0.0f, g = c.g > 0 ? c.g : 0.0f, b = c.b > 0 ? c.b : 0.0f;
	Enc q = {{powf(r, e), powf(g, e), powf(b, e), c.t}};
	return q;
}

static bool differs(const RenderParams *p, const Enc *a, const Enc *b)
{
	float d = fabsf(a->v[0] - b->v[0]) + fabsf(a->v[1] - b->v[1]) + fabsf(a->v[2] - b->v[2]) +
	          fabsf(a->v[3] - b->v[3]);
	return d >= p->threshold;
}

static bool in_window(const RenderParams *p, int x, int y)
{
	return x >= p->x0 && x <= p->x1 && y >= p->y0 && y <= p->y1;
}

static float *pixel_at(const Job *j, int x, int y)
{
	return j->out + ((size_t)y * j->p->width + x) * 4;
}

static void put_px(float *o, Px v)
{
	o[0] = v.r; o[1] = v.g; o[2] = v.b; o[3] = v.t;
}

static void store(Job *j, int x, int y, Px v)
{
	if (in_window(j->p, x, y))
		put_px(pixel_at(j, x, y), v);
}

/* ---- no antialiasing ---------------------------------------------------- */

static void block_plain(Worker *w, int bx0, int by0, int bx1, int by1)
{
	for (int y = by0; y <= by1; y++)
		for (int x = bx0; x <= bx1; x++) {
			w->st.pixels++;
			store(w->job, x, y, sample(w, x, y));
		}
}

/* ---- method 1 ----------------------------------------------------------- */

/* d x d supersamples around (x, y), averaged with the centre value. */
static Px supersample(Worker *w, int x, int y, Px centre)
{
	const RenderParams *p = w->job->p;
	int d = p->depth;
	double step = 1.0 / d, first = -(0.5 - 0.5 / d), js = p->jitter_amount / d;
	double r = centre.r, g = centre.g, b = centre.b, t = centre.t;
	for (int sy = 0; sy < d; sy++)
		for (int sx = 0; sx < d; sx++) {
			Px s = sample_jittered(w, x + first + sx * step, y + first + sy * step, js);
			r += s.r; g += s.g; b += s.b; t += s.t;
		}
	w->st.samples += (uint64_t)d * d;
	double n = d * d + 1;
	Px v = {(float)(r / n), (float)(g / n), (float)(b / n), (float)(t / n)};
	return v;
}

static void block_method1(Worker *w, int bx0, int by0, int bx1, int by1)
{
	const RenderParams *p = w->job->p;
	int bw = bx1 - bx0 + 1, bh = by1 - by0 + 1, stride = bw + 1;
	/* index (x+1, y+1): row and column 0 are the neighbours above and left */
	Px *v = w->blk;
	Enc *e = w->eblk;
	unsigned char *mark = w->mark;
	memset(mark, 0, (size_t)stride * (bh + 1));
#define AT(x, y) ((size_t)((y) + 1) * stride + (x) + 1)
#define PUT(k, c) (v[k] = (c), e[k] = encode(p, v[k]))
	Job *j = w->job;
	/* the block's place in the grid: neighbours inside it were traced by
	 * the centres pass */
	int r = (by0 - j->oy) / BLOCK, c = (bx0 - j->ox) / BLOCK;
	bool have = j->passes == 2;
	for (int x = 0; x < bw; x++) {
		if (have && r > 0) {
			PUT(AT(x, -1), j->edge_row[(size_t)(r - 1) * j->gw + bx0 + x - j->ox]);
		} else {
			w->st.pixels++;
			PUT(AT(x, -1), sample(w, bx0 + x, by0 - 1));
		}
		mark[AT(x, -1)] = 1;
	}
	for (int y = 0; y < bh; y++) {
		if (have && c > 0) {
			PUT(AT(-1, y), j->edge_col[(size_t)(c - 1) * j->gh + by0 + y - j->oy]);
		} else {
			w->st.pixels++;
			PUT(AT(-1, y), sample(w, bx0 - 1, by0 + y));
		}
		mark[AT(-1, y)] = 1;
	}
	for (int y = 0; y < bh; y++)
		for (int x = 0; x < bw; x++) {
			size_t k = AT(x, y), kl = AT(x - 1, y), kt = AT(x, y - 1);
			if (have) {
				const float *o = pixel_at(j, bx0 + x, by0 + y);
				Px c0 = {o[0], o[1], o[2], o[3]};
				PUT(k, c0);
			} else {
				w->st.pixels++;
				PUT(k, sample(w, bx0 + x, by0 + y));
			}
			bool ld = differs(p, &e[kl], &e[k]);
			bool td = differs(p, &e[kt], &e[k]);
			if (ld && !mark[kl]) {
				PUT(kl, supersample(w, bx0 + x - 1, by0 + y, v[kl]));
				mark[kl] = 1;
			}
			if (td && !mark[kt]) {
				PUT(kt, supersample(w, bx0 + x, by0 + y - 1, v[kt]));
				mark[kt] = 1;
			}
			if (ld || td) {
				PUT(k, supersample(w, bx0 + x, by0 + y, v[k]));
				mark[k] = 1;
			}
		}
	for (int y = 0; y < bh; y++)
		for (int x = 0; x < bw; x++) {
			Px none = {0, 0, 0, 0};
			if (in_window(p, bx0 + x, by0 + y))
				put_px(pixel_at(j, bx0 + x, by0 + y), v[AT(x, y)]);
			else if (have)      /* the centres pass left a sample there */
				put_px(pixel_at(j, bx0 + x, by0 + y), none);
		}
#undef PUT
#undef AT
}

/* The centres pass of method 1: every centre sample of one block, kept in
 * the image, its last row and column also aside for the blocks below and
 * to the right. */
static void block_centres(Worker *w, int bx0, int by0, int bx1, int by1)
{
	Job *j = w->job;
	int r = (by0 - j->oy) / BLOCK, c = (bx0 - j->ox) / BLOCK;
	for (int y = by0; y <= by1; y++)
		for (int x = bx0; x <= bx1; x++) {
			w->st.pixels++;
			Px s = sample(w, x, y);
			Px v = px_reread(&s);
			put_px(pixel_at(j, x, y), v);
			if (y == by1)
				j->edge_row[(size_t)r * j->gw + x - j->ox] = v;
			if (x == bx1)
				j->edge_col[(size_t)c * j->gh + y - j->oy] = v;
		}
}

/* ---- method 2 ----------------------------------------------------------- */

/* The sub-sample grid of one pixel has n+1 points a side, n = 2^(depth-1);
 * its four corners come from the block's corner samples. */
static Px grid_point(Worker *w, int px, int py, int n, int i, int j, const Enc **e)
{
	size_t k = (size_t)j * (n + 1) + i;
	*e = &w->egrid[k];
	if (!w->have[k]) {
		const RenderParams *p = w->job->p;
		double js = p->jitter_amount / ((1 << p->depth) + 1);
		w->grid[k] = sample_jittered(w, px - 0.5 + (double)i / n, py - 0.5 + (double)j / n, js);
		w->egrid[k] = encode(p, w->grid[k]);
		w->have[k] = 1;
		w->st.samples++;
	}
	return w->grid[k];
}

static Px mean4(Px a, Px b, Px c, Px d)
{
	Px m = {(a.r + b.r + c.r + d.r) / 4, (a.g + b.g + c.g + d.g) / 4,
	        (a.b + b.b + c.b + d.b) / 4, (a.t + b.t + c.t + d.t) / 4};
	return m;
}

static Px subdivide(Worker *w, int px, int py, int n, int i0, int j0, int size, int level)
{
	const RenderParams *p = w->job->p;
	const Enc *ea, *eb, *ec, *ed;
	Px a = grid_point(w, px, py, n, i0, j0, &ea);
	Px b = grid_point(w, px, py, n, i0 + size, j0, &eb);
	Px c = grid_point(w, px, py, n, i0, j0 + size, &ec);
	Px d = grid_point(w, px, py, n, i0 + size, j0 + size, &ed);
	if (level > 0 && (differs(p, ea, eb) || differs(p, ec, ed) || differs(p, ea, ec) ||
	                  differs(p, eb, ed) || differs(p, ea, ed) || differs(p, eb, ec))) {
		int h = size / 2;
		Px q0 = subdivide(w, px, py, n, i0, j0, h, level - 1);
		Px q1 = subdivide(w, px, py, n, i0 + h, j0, h, level - 1);
		Px q2 = subdivide(w, px, py, n, i0, j0 + h, h, level - 1);
		Px q3 = subdivide(w, px, py, n, i0 + h, j0 + h, h, level - 1);
		return mean4(q0, q1, q2, q3);
	}
	return mean4(a, b, c, d);
}

static void block_method2(Worker *w, int bx0, int by0, int bx1, int by1)
{
	const RenderParams *p = w->job->p;
	int bw = bx1 - bx0 + 1, bh = by1 - by0 + 1, stride = bw + 1;
	int n = 1 << (p->depth - 1);
	double js = p->jitter_amount / ((1 << p->depth) + 1);
	Px *corner = w->blk;
	Enc *ecorner = w->eblk;
	for (int y = 0; y <= bh; y++)
		for (int x = 0; x <= bw; x++) {
			w->st.pixels++;
			size_t k = (size_t)y * stride + x;
			corner[k] = sample_jittered(w, bx0 + x - 0.5, by0 + y - 0.5, js);
			ecorner[k] = encode(p, corner[k]);
		}
	size_t gsz = (size_t)(n + 1) * (n + 1);
	for (int y = 0; y < bh; y++)
		for (int x = 0; x < bw; x++) {
			memset(w->have, 0, gsz);
			size_t k00 = 0, k10 = n, k01 = (size_t)n * (n + 1), k11 = k01 + n;
			size_t c00 = (size_t)y * stride + x, c01 = c00 + stride;
			w->grid[k00] = corner[c00];
			w->grid[k10] = corner[c00 + 1];
			w->grid[k01] = corner[c01];
			w->grid[k11] = corner[c01 + 1];
			w->egrid[k00] = ecorner[c00];
			w->egrid[k10] = ecorner[c00 + 1];
			w->egrid[k01] = ecorner[c01];
			w->egrid[k11] = ecorner[c01 + 1];
			w->have[k00] = w->have[k10] = w->have[k01] = w->have[k11] = 1;
			Px v = subdivide(w, bx0 + x, by0 + y, n, 0, 0, n, p->depth - 1);
			store(w->job, bx0 + x, by0 + y, v);
		}
}

/* ---- threads ------------------------------------------------------------ */

static void progress(Job *j)
{
	int done = atomic_load(&j->done), total = j->bx * j->by * j->passes;
	if (!j->p->progress || pthread_mutex_trylock(&j->progress_lock) != 0)
		return;
	double el = now_s() - j->t_start;
	double left = done > 0 ? el * (total - done) / done : 0;
	fprintf(stderr, "\rsnell: %d/%d blocks %3.0f%%  %.1fs elapsed, %.1fs left   ",
	        done, total, 100.0 * done / total, el, left);
	if (done == total)
		fputc('\n', stderr);
	fflush(stderr);
	pthread_mutex_unlock(&j->progress_lock);
}

/* One pass over the blocks: the centres of method 1 when centres is set,
 * else the picture. */
static void worker_pass(Worker *w, bool centres)
{
	Job *j = w->job;
	const RenderParams *p = j->p;
	for (;;) {
		if (render_interrupted)
			break;
		int k = atomic_fetch_add(&j->next, 1);
		if (k >= j->bx * j->by)
			break;
		/* block grid over the window's bounding blocks, aligned to the image */
		int bx0 = j->ox + k % j->bx * BLOCK, by0 = j->oy + k / j->bx * BLOCK;
		int bx1 = bx0 + BLOCK - 1, by1 = by0 + BLOCK - 1;
		if (bx1 >= p->width) bx1 = p->width - 1;
		if (by1 >= p->height) by1 = p->height - 1;
		if (centres)
			block_centres(w, bx0, by0, bx1, by1);
		else if (!p->antialias)
			block_plain(w, bx0 > p->x0 ? bx0 : p->x0, by0 > p->y0 ? by0 : p->y0,
			            bx1 < p->x1 ? bx1 : p->x1, by1 < p->y1 ? by1 : p->y1);
		else if (p->method == 2)
			block_method2(w, bx0, by0, bx1, by1);
		else
			block_method1(w, bx0, by0, bx1, by1);
		atomic_fetch_add(&j->done, 1);
		progress(j);
	}
}

static void *worker_centres(void *arg)
{
	worker_pass(arg, true);
	return NULL;
}

static void *worker_main(void *arg)
{
	worker_pass(arg, false);
	return NULL;
}

/* Runs fn on nt threads of their own and waits for them; workers that do
 * not start leave their blocks to the others, and when none starts this
 * thread does them all. */
static void run_pass(Worker *ws, int nt, void *(*fn)(void *))
{
	pthread_t *tid = calloc(nt, sizeof *tid);
	int started = 0;
	if (tid) {
		pthread_attr_t attr;
		bool sized = pthread_attr_init(&attr) == 0;
		if (sized && pthread_attr_setstacksize(&attr, WORKER_STACK) != 0) {
			pthread_attr_destroy(&attr);
			sized = false;
		}
		for (started = 0; started < nt; started++)
			if (pthread_create(&tid[started], sized ? &attr : NULL, fn, &ws[started]) != 0)
				break;
		if (sized)
			pthread_attr_destroy(&attr);
	}
	if (started == 0)
		fn(&ws[0]);
	for (int i = 0; i < started; i++)
		pthread_join(tid[i], NULL);
	free(tid);
}

static void *line_alloc(size_t n)
{
	return aligned_alloc(LINE, (n + LINE - 1) / LINE * LINE);
}

float *render_image(const Tracer *tr, const Camera *cam, const RenderParams *p, Stats *st)
{
	tracer_pretrace(tr, cam, p->width, p->height, st);
	Job j = {.tr = tr, .cam = cam, .p = p};
	j.ox = p->x0 / BLOCK * BLOCK;
	j.oy = p->y0 / BLOCK * BLOCK;
	j.bx = p->x1 / BLOCK - p->x0 / BLOCK + 1;
	j.by = p->y1 / BLOCK - p->y0 / BLOCK + 1;
	atomic_init(&j.next, 0);
	atomic_init(&j.done, 0);
	pthread_mutex_init(&j.progress_lock, NULL);
	j.t_start = now_s();
	j.out = bigmem_calloc((size_t)p->width * p->height * 4, sizeof(float));  /* huge pages */
	int nt = p->threads < 1 ? 1 : p->threads;
	if (nt > j.bx * j.by)
		nt = j.bx * j.by;
	Worker *ws = line_alloc(nt * sizeof *ws);
	if (ws)
		memset(ws, 0, nt * sizeof *ws);
	bool fb_failed;
	FocalBlur *fb = focal_new(cam, &fb_failed);
	j.fb = fb;
	int n = p->antialias && p->method == 2 ? 1 << (p->depth - 1) : 1;
	size_t gsz = (size_t)(n + 1) * (n + 1), bsz = (size_t)(BLOCK + 1) * (BLOCK + 1);
	bool ok = j.out && ws && !fb_failed;
	for (int i = 0; ok && i < nt; i++) {
		ws[i].job = &j;
		ws[i].grid = line_alloc(gsz * sizeof(Px));
		ws[i].have = line_alloc(gsz);
		ws[i].blk = line_alloc(bsz * sizeof(Px));
		ws[i].mark = line_alloc(bsz);
		ws[i].egrid = line_alloc(gsz * sizeof(Enc));
		ws[i].eblk = line_alloc(bsz * sizeof(Enc));
		ok = ws[i].grid && ws[i].have && ws[i].blk && ws[i].mark && ws[i].egrid && ws[i].eblk;
	}
	/* method 1's centres pass, when its edge rows and columns fit in
	 * memory (without them each block traces its neighbours itself) */
	j.passes = 1;
	if (ok && p->antialias && p->method != 2) {
		j.gw = j.bx * BLOCK < p->width - j.ox ? j.bx * BLOCK : p->width - j.ox;
		j.gh = j.by * BLOCK < p->height - j.oy ? j.by * BLOCK : p->height - j.oy;
		j.edge_row = malloc((size_t)j.by * j.gw * sizeof(Px));
		j.edge_col = malloc((size_t)j.bx * j.gh * sizeof(Px));
		if (j.edge_row && j.edge_col)
			j.passes = 2;
	}
	if (ok && j.passes == 2) {
		run_pass(ws, nt, worker_centres);
		atomic_store(&j.next, 0);
	}
	if (ok && !render_interrupted)
		run_pass(ws, nt, worker_main);
	for (int i = 0; ws && i < nt; i++) {
		stats_add(st, &ws[i].st);
		free(ws[i].grid); free(ws[i].have); free(ws[i].blk); free(ws[i].mark);
		free(ws[i].egrid); free(ws[i].eblk);
	}
	free(ws);
	free(j.edge_row);
	free(j.edge_col);
	focal_free(fb);
	pthread_mutex_destroy(&j.progress_lock);
	if (!ok || render_interrupted) {
		free(j.out);
		return NULL;
	}
	return j.out;
}

void render_trace_pixel(const Tracer *tr, const Camera *cam, const RenderParams *p,
                        int x, int y, FILE *log)
{
	Stats st;
	memset(&st, 0, sizeof st);
	Ray r;
	tracer_pretrace(tr, cam, p->width, p->height, &st);
	if (!camera_ray(cam, x, y, p->width, p->height, &r)) {
		fprintf(log, "pixel %d,%d: no camera ray (outside the camera's image) = transparent black\n", x, y);
		return;
	}
	fprintf(log, "pixel %d,%d: camera ray\n", x, y);
	Colour c = trace_camera_ray(tr, r, &st, log);
	fprintf(log, "pixel %d,%d = rgb <%.6f, %.6f, %.6f> transmit %.6f\n", x, y, c.r, c.g, c.b, c.t);
}
