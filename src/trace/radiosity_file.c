/* radiosity_file.c: the radiosity cache file of +RFI and +RFO, in POV-Ray
 * 3.7's text layout (facts from its radiosity.cpp, octree.cpp and
 * view.cpp, 3.7.0.10; the code is snell's own), so either program reads
 * the other's files.
 *
 * The file is a list of lines. A sample is one line: 'C', the bounce depth
 * counted from 1, the point's three coordinates ("%g"), the normal packed
 * as three hex bytes (each component c as int((c + 1) / 2 * 254 + 0.5)),
 * the gathered light's three channels ("%.4f"), the harmonic mean and the
 * smallest of its ray lengths ("%g"), and the direction to the nearest hit
 * packed like the normal; fields apart by tabs. POV-Ray skips every line
 * that does not start with 'C' ('B' and 'P' lines of older versions
 * included) and every 'C' line it cannot read, and loaded samples count
 * with quality 1.
 *
 * What POV-Ray does with them: +RFI reads the file before the pretrace
 * and +RFO writes every sample the render caches, appending to the file
 * when it was loaded. The pretrace runs as always, whether a file was
 * loaded or not; it reuses the loaded samples where they reach, so it
 * gathers fewer. A missing or unreadable file is silently ignored there;
 * snell warns and goes on in the same way. snell's final render caches
 * nothing (radiosity.c), so its file is the loaded samples and those of
 * the pretrace and its fill passes, written as soon as they are done.
 */
#include "trace/radiosity.h"
#include "base/diag.h"
#include "base/file.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* POV-Ray's packing of a unit vector component into a byte. */
static int pack(double c)
{
	int v = (int)((c + 1) * 0.5 * 254 + 0.499999);
	return v < 0 ? 0 : v > 255 ? 255 : v;
}

static int hexval(char c)
{
	if (c >= '0' && c <= '9')
		return c - '0';
	if (c >= 'a' && c <= 'f')
		return c - 'a' + 10;
	if (c >= 'A' && c <= 'F')
		return c - 'A' + 10;
	return -1;
}

/* Three hex bytes (sscanf's "%02x%02x%02x" of a whitespace-free word) as
 * a unit vector; false when they are not hex, or pack a zero vector and
 * `zero_ok` is not set. POV-Ray writes a zero direction to the nearest hit
 * (7f7f7f) for a sample whose rays all missed; it normalises it to NaN,
 * which never shortens the sample's radius, as a zero vector does here. */
static bool unpack(const char *w, size_t n, Vec3 *out, bool zero_ok)
{
	if (n < 6)
		return false;
	double c[3];
	for (int k = 0; k < 3; k++) {
		int hi = hexval(w[2 * k]), lo = hexval(w[2 * k + 1]);
		if (hi < 0 || lo < 0)
			return false;
		c[k] = (hi * 16 + lo) * (1.0 / 254.0) * 2 - 1;
	}
	double len = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
	if (!(len > 0)) {
		*out = v3(0, 0, 0);
		return zero_ok;
	}
	*out = v3(c[0] / len, c[1] / len, c[2] / len);
	return true;
}

/* The next whitespace-separated word of [*at, end): its start and length. */
static const char *word(const char **at, const char *end, size_t *n)
{
	const char *s = *at;
	while (s < end && (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\v' || *s == '\f'))
		s++;
	const char *e = s;
	while (e < end && !(*e == ' ' || *e == '\t' || *e == '\r' || *e == '\v' || *e == '\f'))
		e++;
	*at = e;
	*n = (size_t)(e - s);
	return s;
}

static bool number(const char *w, size_t n, double *out)
{
	char buf[64];
	if (n == 0 || n >= sizeof buf)
		return false;
	memcpy(buf, w, n);
	buf[n] = 0;
	char *e;
	double v = strtod(buf, &e);
	if (*e || !isfinite(v))
		return false;
	*out = v;
	return true;
}

/* One 'C' line (after the 'C'): the sample, or false. */
static bool parse_sample(const char *s, const char *end, RadFileSample *f)
{
	double v[11];
	Vec3 n = v3(0, 0, 0), to = v3(0, 0, 0);
	for (int i = 0; i < 11; i++) {
		size_t len;
		const char *w = word(&s, end, &len);
		if (i == 4 || i == 10) {
			if (!unpack(w, len, i == 4 ? &n : &to, i == 10))
				return false;
		} else if (!number(w, len, &v[i])) {
			return false;
		}
	}
	/* POV-Ray's sscanf ignores what follows the eleventh field */
	if (v[0] != floor(v[0]) || v[0] < 1 || v[0] > 1000)
		return false;
	f->depth = (int)v[0] - 1;
	f->p = v3(v[1], v[2], v[3]);
	f->n = n;
	f->ill = rgb(v[5], v[6], v[7]);
	f->hm = v[8];
	f->nearest = v[9];
	f->to_near = to;
	/* the cache's grid cells are indexed by 64-bit integers: a point
	 * beyond 1e7 or a radius below 1e-7 (which the pretrace's
	 * minimum_reuse never makes) would overflow them */
	const double far = 1e7;
	return f->hm > 1e-7 && f->hm < 1e30 && f->nearest >= 0 && fabs(v[1]) < far &&
	       fabs(v[2]) < far && fabs(v[3]) < far;
}

int rad_file_parse(RadCache *rc, const char *name, const char *text, size_t len)
{
	int loaded = 0, bad = 0, first_bad = 0;
	const char *end = text + len;
	int line = 1;
	for (const char *s = text; s < end; line++) {
		const char *e = memchr(s, '\n', (size_t)(end - s));
		if (!e)
			e = end;
		if (*s == 'C') {
			RadFileSample f;
			if (parse_sample(s + 1, e, &f)) {
				if (rad_add_loaded(rc, &f))
					loaded++;
			} else if (bad++ == 0) {
				first_bad = line;
			}
		}
		s = e < end ? e + 1 : end;
	}
	if (bad) {
		SrcLoc at = {name, first_bad, 1};
		if (bad > 1)
			diag_warning(at, "not a radiosity sample (POV-Ray's 'C' line of 11 fields): "
			             "skipped, like %d other line%s of the file", bad - 1, bad > 2 ? "s" : "");
		else
			diag_warning(at, "not a radiosity sample (POV-Ray's 'C' line of 11 fields): skipped");
	}
	return loaded;
}

bool rad_file_load(RadCache *rc, const char *name, Stats *st)
{
	size_t len;
	char *text = file_read_all(name, &len);
	if (!text) {
		SrcLoc none = {NULL, 0, 0};
		diag_warning(none, "cannot read the radiosity cache file '%s' (+RFI): %s; the "
		             "pretrace starts from an empty cache", name, file_error(errno));
		return false;
	}
	/* registered, so that a warning about a line quotes it */
	const char *shown = diag_register_source(name, text, len);
	st->rad_loaded += (uint64_t)rad_file_parse(rc, shown ? shown : name, text, len);
	diag_adopt_text(text);
	return true;
}

void rad_file_save(const RadCache *rc, const char *name, int from, bool append)
{
	SrcLoc none = {NULL, 0, 0};
	FILE *f = fopen(name, append ? "a" : "w");
	if (!f) {
		diag_warning(none, "cannot write the radiosity cache file '%s' (+RFO): %s", name,
		             strerror(errno));
		return;
	}
	int n = rc ? rad_sample_count(rc) : 0;
	for (int i = from; i < n; i++) {
		RadFileSample s;
		rad_sample_get(rc, i, &s);
		fprintf(f, "C%d\t%g\t%g\t%g\t%02x%02x%02x\t%.4f\t%.4f\t%.4f\t%g\t%g\t%02x%02x%02x\n",
		        s.depth + 1, s.p.x, s.p.y, s.p.z, pack(s.n.x), pack(s.n.y), pack(s.n.z),
		        s.ill.r, s.ill.g, s.ill.b, s.hm, s.nearest,
		        pack(s.to_near.x), pack(s.to_near.y), pack(s.to_near.z));
	}
	if (ferror(f) | (fclose(f) != 0))
		diag_warning(none, "cannot write the radiosity cache file '%s' (+RFO): %s", name,
		             strerror(errno));
}
