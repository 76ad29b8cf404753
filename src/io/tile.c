/* tile.c: tiles of a picture, rendered apart and put back together.
 *
 * A farm splits a large picture into windows (+SR/+ER/+SC/+EC, or
 * --tile=K/N for row strips) and renders each on its own machine. With
 * --tile each writes only its window, as a PNG that says where it sits:
 * an oFFs chunk (the offset in pixels, which image viewers know) and a
 * tEXt chunk "snell-tile" with the full picture's size and an identity of
 * the render (a hash of the scene file and of every option that changes
 * pixels), so that tiles of different scenes, frames or settings are not
 * mixed. The chunks are added to the file the ordinary writer made, so a
 * tile's pixels are encoded exactly as the full picture's.
 *
 * Stitching reads the tiles, checks that they belong together, cover the
 * picture and do not overlap, and writes the picture with the same writer,
 * bit depth, channels and transfer tag (read back from the tile's sRGB or
 * gAMA chunk). Since the renderer gives a window exactly the pixels of the
 * full render (trace/render.c), the stitched file is byte for byte the
 * single render's file.
 */
#include "io/tile.h"

#include <errno.h>
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/diag.h"
#include "base/file.h"
#include "io/image.h"
#include "io/output.h"

#define TILE_KEY "snell-tile"

/* ---- PNG chunks ---------------------------------------------------------- */

static uint32_t crc_table[256];

static uint32_t png_crc(const unsigned char *p, size_t n)
{
	if (!crc_table[1])
		for (uint32_t i = 0; i < 256; i++) {
			uint32_t c = i;
			for (int k = 0; k < 8; k++)
				c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
			crc_table[i] = c;
		}
	uint32_t c = 0xffffffffu;
	for (size_t i = 0; i < n; i++)
		c = crc_table[(c ^ p[i]) & 0xff] ^ (c >> 8);
	return c ^ 0xffffffffu;
}

static void put32(unsigned char *p, uint32_t v)
{
	p[0] = (unsigned char)(v >> 24);
	p[1] = (unsigned char)(v >> 16);
	p[2] = (unsigned char)(v >> 8);
	p[3] = (unsigned char)v;
}

static uint32_t get32(const unsigned char *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Append one chunk (length, type, data, CRC) at *at. */
static size_t put_chunk(unsigned char *at, const char *type, const void *data, size_t n)
{
	put32(at, (uint32_t)n);
	memcpy(at + 4, type, 4);
	memcpy(at + 8, data, n);
	put32(at + 8 + n, png_crc(at + 4, n + 4));
	return n + 12;
}

static unsigned char *read_all(const char *path, size_t *n, char *err, size_t errlen)
{
	unsigned char *buf = (unsigned char *)file_read_all(path, n);
	if (!buf)
		diag_errbuf(err, errlen, "cannot read '%s': %s", path, file_error(errno));
	return buf;
}

static const unsigned char png_sig[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};

/* ---- the render's identity ----------------------------------------------- */

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
	const unsigned char *b = p;
	for (size_t i = 0; i < n; i++)
		h = (h ^ b[i]) * 0x100000001b3ULL;
	return h;
}

/* Everything that decides a tile's pixels: the scene file's bytes (not its
 * path, which differs between machines), the size, sampling, quality,
 * frame, declarations and file encoding. Included files are not read. */
static uint64_t render_identity(const Options *o)
{
	uint64_t h = 0xcbf29ce484222325ULL;
	size_t n;
	char err[256];
	unsigned char *scene = read_all(o->input, &n, err, sizeof err);
	if (scene) {
		h = fnv(h, scene, n);
		free(scene);
	}
	char buf[1024];
	const FrameVars *f = &o->frame;
	int len = snprintf(buf, sizeof buf,
	                   "%d %d aa%d %d %.17g %d j%d %.17g %.17g q%d a%d b%d t%d g%d %d %.17g "
	                   "v%.17g s%d m%d c%.17g %d %.17g %.17g %.17g %.17g %.17g %.17g mb%d %.17g",
	                   o->width, o->height, o->antialias, o->aa_method, o->aa_threshold,
	                   o->aa_depth, o->jitter, o->jitter_amount, o->aa_gamma, o->quality,
	                   o->alpha, o->bits, o->format, o->file_gamma_set, o->file_gamma_srgb,
	                   o->file_gamma, o->version, o->schlick, o->max_iterations, f->clock,
	                   f->clock_on, f->clock_delta, f->frame_number, f->initial_frame,
	                   f->final_frame, f->initial_clock, f->final_clock, o->motion_blur,
	                   o->shutter);
	h = fnv(h, buf, (size_t)len);
	for (int i = 0; i < o->ndeclares; i++) {
		h = fnv(h, o->declares[i].name, strlen(o->declares[i].name) + 1);
		h = fnv(h, o->declares[i].value, strlen(o->declares[i].value) + 1);
	}
	return h;
}

/* ---- writing a tile ------------------------------------------------------ */

int tile_write(const Options *o, const Settings *s, const float *rgbt, int w, int h,
               int x0, int x1, int y0, int y1, char *err, size_t errlen)
{
	int tw = x1 - x0 + 1, th = y1 - y0 + 1;
	float *win = malloc((size_t)tw * th * 4 * sizeof *win);
	if (!win)
		return diag_errbuf(err, errlen, "out of memory for a %dx%d tile", tw, th);
	for (int y = 0; y < th; y++)
		memcpy(win + (size_t)y * tw * 4, rgbt + ((size_t)(y0 + y) * w + x0) * 4,
		       (size_t)tw * 4 * sizeof *win);
	int rc = output_write(o, s, win, tw, th, err, errlen);
	free(win);
	if (rc != 0)
		return -1;

	/* the writer's file, with our two chunks after IHDR */
	size_t n;
	unsigned char *png = read_all(o->output, &n, err, errlen);
	if (!png)
		return -1;
	if (n < 33 || memcmp(png, png_sig, 8) != 0 || memcmp(png + 12, "IHDR", 4) != 0) {
		free(png);
		return diag_errbuf(err, errlen, "'%s' is not the PNG file a tile should be", o->output);
	}
	size_t ihdr_end = 8 + 12 + get32(png + 8);
	char text[256];
	int tl = snprintf(text, sizeof text, "%s%ccanvas=%dx%d offset=%d,%d size=%dx%d id=%016" PRIx64,
	                  TILE_KEY, 0, w, h, x0, y0, tw, th, render_identity(o));
	unsigned char offs[9];
	put32(offs, (uint32_t)x0);
	put32(offs + 4, (uint32_t)y0);
	offs[8] = 0;   /* unit: pixels */
	unsigned char *out = malloc(n + 12 + sizeof offs + 12 + (size_t)tl);
	char *tmp = malloc(strlen(o->output) + 16);
	if (!out || !tmp) {
		free(png);
		free(out);
		free(tmp);
		return diag_errbuf(err, errlen, "out of memory writing the tile '%s'", o->output);
	}
	size_t k = 0;
	memcpy(out, png, ihdr_end);
	k = ihdr_end;
	k += put_chunk(out + k, "oFFs", offs, sizeof offs);
	k += put_chunk(out + k, "tEXt", text, (size_t)tl);
	memcpy(out + k, png + ihdr_end, n - ihdr_end);
	k += n - ihdr_end;
	free(png);

	sprintf(tmp, "%s.tileXXXXXX", o->output);
	int fd = mkstemp(tmp);
	FILE *f = fd >= 0 ? fdopen(fd, "wb") : NULL;
	bool ok = f && fwrite(out, 1, k, f) == k;
	if (f && fclose(f) != 0)
		ok = false;
	if (!f && fd >= 0)
		close(fd);
	ok = ok && rename(tmp, o->output) == 0;
	if (!ok) {
		diag_errbuf(err, errlen, "cannot write the tile '%s': %s", o->output, strerror(errno));
		if (fd >= 0)
			unlink(tmp);
	}
	free(out);
	free(tmp);
	return ok ? 0 : -1;
}

/* ---- stitching ----------------------------------------------------------- */

typedef struct {
	const char *path;
	int canvas_w, canvas_h, x, y, w, h;
	int bits, nch;
	double gamma;                  /* transfer tag: 0 = sRGB, else a power curve */
	char id[17];
} TileInfo;

static int tile_info(const char *path, TileInfo *t, char *err, size_t errlen)
{
	size_t n;
	unsigned char *png = read_all(path, &n, err, errlen);
	if (!png)
		return -1;
	memset(t, 0, sizeof *t);
	t->path = path;
	bool have_text = false, have_srgb = false, have_gama = false;
	uint32_t gama = 0;
	int ctype = -1;
	int rc = 0;
	if (n < 8 || memcmp(png, png_sig, 8) != 0) {
		rc = diag_errbuf(err, errlen, "'%s' is not a PNG file, so not a snell tile", path);
		goto done;
	}
	for (size_t i = 8; i + 12 <= n;) {
		uint32_t len = get32(png + i);
		if (len > n - i - 12)
			break;
		const unsigned char *type = png + i + 4, *d = png + i + 8;
		if (memcmp(type, "IHDR", 4) == 0 && len >= 13) {
			t->bits = d[8];
			ctype = d[9];
		} else if (memcmp(type, "sRGB", 4) == 0) {
			have_srgb = true;
		} else if (memcmp(type, "gAMA", 4) == 0 && len >= 4) {
			have_gama = true;
			gama = get32(d);
		} else if (memcmp(type, "tEXt", 4) == 0 && len > sizeof TILE_KEY &&
		           memcmp(d, TILE_KEY, sizeof TILE_KEY) == 0) {
			char text[256];
			size_t tl = len - sizeof TILE_KEY < sizeof text - 1 ? len - sizeof TILE_KEY
			                                                    : sizeof text - 1;
			memcpy(text, d + sizeof TILE_KEY, tl);
			text[tl] = '\0';
			have_text = sscanf(text, "canvas=%dx%d offset=%d,%d size=%dx%d id=%16s",
			                   &t->canvas_w, &t->canvas_h, &t->x, &t->y, &t->w, &t->h,
			                   t->id) == 7;
		} else if (memcmp(type, "IEND", 4) == 0) {
			break;
		}
		i += 12 + (size_t)len;
	}
	if (!have_text) {
		rc = diag_errbuf(err, errlen, "'%s' is not a snell tile: it does not say where it sits "
		                 "(render it with --tile)", path);
		goto done;
	}
	if (t->canvas_w < 1 || t->canvas_h < 1 || t->w < 1 || t->h < 1 || t->x < 0 || t->y < 0 ||
	    t->x + t->w > t->canvas_w || t->y + t->h > t->canvas_h) {
		rc = diag_errbuf(err, errlen, "tile '%s': its place (%dx%d at %d,%d) is outside its "
		                 "%dx%d picture", path, t->w, t->h, t->x, t->y, t->canvas_w, t->canvas_h);
		goto done;
	}
	if ((ctype != 2 && ctype != 6) || (t->bits != 8 && t->bits != 16)) {
		rc = diag_errbuf(err, errlen, "tile '%s': not an 8- or 16-bit RGB(A) PNG", path);
		goto done;
	}
	t->nch = ctype == 6 ? 4 : 3;
	if (have_srgb)
		t->gamma = 0;
	else if (have_gama && gama > 0)
		t->gamma = 100000.0 / gama;
	else
		rc = diag_errbuf(err, errlen, "tile '%s' has no sRGB or gAMA chunk", path);
done:
	free(png);
	return rc;
}

int tile_stitch(const char *out, char *const *tiles, int ntiles, char *err, size_t errlen)
{
	if (ntiles < 1)
		return diag_errbuf(err, errlen, "no tiles to stitch");
	TileInfo *ti = calloc((size_t)ntiles, sizeof *ti);
	if (!ti)
		return diag_errbuf(err, errlen, "out of memory");
	int rc = 0;
	for (int i = 0; i < ntiles && rc == 0; i++) {
		rc = tile_info(tiles[i], &ti[i], err, errlen);
		if (rc || i == 0)
			continue;
		const TileInfo *a = &ti[0], *b = &ti[i];
		if (a->canvas_w != b->canvas_w || a->canvas_h != b->canvas_h)
			rc = diag_errbuf(err, errlen, "tiles '%s' and '%s' belong to pictures of different "
			                 "sizes (%dx%d and %dx%d)", a->path, b->path, a->canvas_w,
			                 a->canvas_h, b->canvas_w, b->canvas_h);
		else if (strcmp(a->id, b->id) != 0)
			rc = diag_errbuf(err, errlen, "tiles '%s' and '%s' come from different renders "
			                 "(the scene, a picture option or the frame differ)", a->path, b->path);
		else if (a->bits != b->bits || a->nch != b->nch || a->gamma != b->gamma)
			rc = diag_errbuf(err, errlen, "tiles '%s' and '%s' are encoded differently (bit depth, "
			                 "alpha or transfer curve)", a->path, b->path);
	}
	int W = ti[0].canvas_w, H = ti[0].canvas_h, nch = ti[0].nch;
	float *pix = NULL;
	int *owner = NULL;
	if (rc == 0) {
		pix = calloc((size_t)W * H * nch, sizeof *pix);
		owner = malloc((size_t)W * H * sizeof *owner);
		if (!pix || !owner)
			rc = diag_errbuf(err, errlen, "out of memory for a %dx%d picture", W, H);
		else
			for (size_t p = 0; p < (size_t)W * H; p++)
				owner[p] = -1;
	}
	for (int i = 0; i < ntiles && rc == 0; i++) {
		const TileInfo *t = &ti[i];
		for (int y = t->y; y < t->y + t->h && rc == 0; y++)
			for (int x = t->x; x < t->x + t->w; x++) {
				int o = owner[(size_t)y * W + x];
				if (o >= 0) {
					rc = diag_errbuf(err, errlen, "tiles '%s' and '%s' overlap (at column %d, "
					                 "row %d)", ti[o].path, t->path, x + 1, y + 1);
					break;
				}
				owner[(size_t)y * W + x] = i;
			}
		if (rc)
			break;
		int w, h, c;
		float *tp = img_read(t->path, &w, &h, &c, err, errlen);
		if (!tp) {
			rc = -1;
			break;
		}
		if (w != t->w || h != t->h || c != nch) {
			free(tp);
			rc = diag_errbuf(err, errlen, "tile '%s' holds %dx%d pixels, not the %dx%d it says",
			                 t->path, w, h, t->w, t->h);
			break;
		}
		for (int y = 0; y < h; y++)
			memcpy(pix + ((size_t)(t->y + y) * W + t->x) * nch, tp + (size_t)y * w * nch,
			       (size_t)w * nch * sizeof *pix);
		free(tp);
	}
	if (rc == 0) {
		long missing = 0;
		int mx = 0, my = 0;
		for (int y = H - 1; y >= 0; y--)
			for (int x = W - 1; x >= 0; x--)
				if (owner[(size_t)y * W + x] < 0) {
					missing++;
					mx = x;
					my = y;
				}
		if (missing)
			rc = diag_errbuf(err, errlen, "the tiles do not cover the %dx%d picture: %ld pixel%s "
			                 "missing, the first at column %d, row %d", W, H, missing,
			                 missing == 1 ? " is" : "s are", mx + 1, my + 1);
	}
	if (rc == 0)
		rc = img_write_gamma(out, IMG_PNG, ti[0].bits, W, H, nch, pix, ti[0].gamma, err, errlen);
	free(pix);
	free(owner);
	free(ti);
	return rc;
}
