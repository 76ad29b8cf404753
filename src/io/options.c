/* options.c: POV-Ray's command line and INI files, so that an existing
 * `povray ...` command line works with the program name changed.
 *
 * Every option exists in up to two spellings, a switch (`+W160`, `-A`) and
 * an INI key (`Width=160`, `Antialias=off`), and both lead to the same
 * setter through one table. A switch's sign is the boolean (`+` on, `-` off)
 * and whatever follows its letters is its value; a key's value is either a
 * boolean word or the value itself. Items are applied strictly in the order
 * given, so later ones win, and INI files are simply more items read in
 * place. Matching is case-insensitive; file names keep their case.
 *
 * Values are stored as given; opt_finish() then derives what depends on
 * several of them (the output name from the input and type, the partial
 * render window) and checks what can only be checked at the end.
 */
#define _POSIX_C_SOURCE 200809L
#include "base/diag.h"
#include "io/options.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "io/image.h"

/* INI files may name INI files; this stops a file that names itself. */
#define MAX_INI_DEPTH 16

static int ini_depth;

/* Options are read before anything else is allocated or written, and what
 * they hold is still reachable from the caller's Options, so running out of
 * memory here may simply end the program. */
static void *xrealloc(void *p, size_t n)
{
	void *q = realloc(p, n ? n : 1);
	if (!q) {
		fputs("snell: error: out of memory reading the options\n", stderr);
		exit(1);
	}
	return q;
}

static char *xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(xrealloc(NULL, n), s, n);
}

static void set_string(char **dst, const char *s)
{
	free(*dst);
	*dst = xstrdup(s);
}

static bool ends_with_ci(const char *s, const char *suffix)
{
	size_t n = strlen(s), k = strlen(suffix);
	return n >= k && strcasecmp(s + n - k, suffix) == 0;
}

/* A whole string that is a number; POV-Ray accepts "0.3", and so do we
 * ".3", "3." and exponents. */
static bool to_double(const char *s, double *v)
{
	char *end;
	*v = 0;
	if (!*s || isspace((unsigned char)*s))
		return false;
	errno = 0;
	*v = strtod(s, &end);
	return *end == '\0' && errno == 0 && isfinite(*v);
}

/* Integers may be written as floats ("+H5.5" is 5 in POV-Ray): truncate. */
static bool to_int(const char *s, int *v)
{
	double d;
	*v = 0;
	if (!to_double(s, &d) || d < -1e9 || d > 1e9)
		return false;
	*v = (int)d;
	return true;
}

static bool to_bool(const char *s, bool *v)
{
	static const char *yes[] = {"on", "true", "yes", "1"}, *no[] = {"off", "false", "no", "0"};
	for (int i = 0; i < 4; i++) {
		if (strcasecmp(s, yes[i]) == 0)
			return *v = true, true;
		if (strcasecmp(s, no[i]) == 0)
			return *v = false, true;
	}
	return false;
}

static double clamp(double v, double lo, double hi)
{
	return v < lo ? lo : v > hi ? hi : v;
}

/* Each setter receives the option's name as the user wrote it (for
 * messages), `on` (the switch sign, or the key's boolean) and `val` (the
 * text after the switch letters, or the key's value; "" when none). */
typedef int (*Setter)(Options *o, const char *name, bool on, const char *val,
                      char *err, size_t errlen);

static int bad_value(const char *name, const char *val, const char *want, char *err,
                     size_t errlen)
{
	if (!*val)
		return diag_errbuf(err, errlen, "option '%s' needs %s", name, want);
	return diag_errbuf(err, errlen, "option '%s': '%s' is not %s", name, val, want);
}

static int need_int(const char *name, const char *val, int *v, char *err, size_t errlen)
{
	if (!to_int(val, v))
		return bad_value(name, val, "a number", err, errlen);
	return 0;
}

static int need_double(const char *name, const char *val, double *v, char *err, size_t errlen)
{
	if (!to_double(val, v))
		return bad_value(name, val, "a number", err, errlen);
	return 0;
}

static int no_value(const char *name, const char *val, char *err, size_t errlen)
{
	if (*val)
		return diag_errbuf(err, errlen, "option '%s' takes no value (found '%s')", name, val);
	return 0;
}

static int set_input(Options *o, const char *name, bool on, const char *val, char *err,
                     size_t errlen)
{
	(void)on;
	if (!*val)
		return bad_value(name, val, "a file name", err, errlen);
	set_string(&o->input, val);
	return 0;
}

static int set_output(Options *o, const char *name, bool on, const char *val, char *err,
                      size_t errlen)
{
	(void)on;
	if (!*val)
		return bad_value(name, val, "a file name", err, errlen);
	set_string(&o->output, val);
	return 0;
}

static int set_output_to_file(Options *o, const char *name, bool on, const char *val,
                              char *err, size_t errlen)
{
	if (no_value(name, val, err, errlen))
		return -1;
	o->output_off = !on;
	return 0;
}

static int set_size(int *dst, const char *name, const char *val, char *err, size_t errlen)
{
	int v;
	if (need_int(name, val, &v, err, errlen))
		return -1;
	if (v < 1 || v > 65535)
		return diag_errbuf(err, errlen, "option '%s': size %s is out of range (1..65535)", name, val);
	*dst = v;
	return 0;
}

static int set_width(Options *o, const char *name, bool on, const char *val, char *err,
                     size_t errlen)
{
	(void)on;
	return set_size(&o->width, name, val, err, errlen);
}

static int set_height(Options *o, const char *name, bool on, const char *val, char *err,
                      size_t errlen)
{
	(void)on;
	return set_size(&o->height, name, val, err, errlen);
}

/* +A[0.t]: the sign turns antialiasing on or off, an optional number sets
 * the threshold either way (POV-Ray insists on the leading 0; we don't). */
static int set_antialias(Options *o, const char *name, bool on, const char *val, char *err,
                         size_t errlen)
{
	double t;
	if (*val) {
		if (need_double(name, val, &t, err, errlen))
			return -1;
		o->aa_threshold = clamp(t, 0, 1);
	}
	o->antialias = on;
	return 0;
}

static int set_aa_threshold(Options *o, const char *name, bool on, const char *val, char *err,
                            size_t errlen)
{
	double t;
	(void)on;
	if (need_double(name, val, &t, err, errlen))
		return -1;
	o->aa_threshold = clamp(t, 0, 1);
	return 0;
}

static int set_aa_method(Options *o, const char *name, bool on, const char *val, char *err,
                         size_t errlen)
{
	int m;
	(void)on;
	if (need_int(name, val, &m, err, errlen))
		return -1;
	if (m < 1 || m > 2)
		return diag_errbuf(err, errlen, "option '%s': sampling method %s is not 1 or 2", name, val);
	o->aa_method = m;
	return 0;
}

static int set_aa_depth(Options *o, const char *name, bool on, const char *val, char *err,
                        size_t errlen)
{
	int d;
	(void)on;
	if (need_int(name, val, &d, err, errlen))
		return -1;
	o->aa_depth = (int)clamp(d, 1, 9);
	return 0;
}

static int set_jitter(Options *o, const char *name, bool on, const char *val, char *err,
                      size_t errlen)
{
	double a;
	if (*val) {
		if (need_double(name, val, &a, err, errlen))
			return -1;
		o->jitter_amount = clamp(a, 0, 1);
	}
	o->jitter = on;
	return 0;
}

static int set_jitter_amount(Options *o, const char *name, bool on, const char *val,
                             char *err, size_t errlen)
{
	double a;
	(void)on;
	if (need_double(name, val, &a, err, errlen))
		return -1;
	o->jitter_amount = clamp(a, 0, 1);
	return 0;
}

static int set_aa_gamma(Options *o, const char *name, bool on, const char *val, char *err,
                        size_t errlen)
{
	double g;
	(void)on;
	if (need_double(name, val, &g, err, errlen))
		return -1;
	if (g <= 0)
		return diag_errbuf(err, errlen, "option '%s': gamma must be positive", name);
	o->aa_gamma = g;
	return 0;
}

static int set_verbose(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	o->verbose = on;
	return 0;
}

/* +D takes an optional display-type letter, which a file renderer ignores. */
static int set_display(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	o->display = on;
	return 0;
}

static int set_threads(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	int n;
	(void)on;
	if (need_int(name, val, &n, err, errlen))
		return -1;
	if (n < 0 || n > 4096)
		return diag_errbuf(err, errlen, "option '%s': thread count %s is out of range (0..4096)",
		                   name, val);
	o->threads = n;
	return 0;
}

/* +F<type>[bits]; -F (with anything after it) writes no file. */
static int set_format(Options *o, const char *name, bool on, const char *val, char *err,
                      size_t errlen)
{
	if (!on) {
		o->output_off = true;
		return 0;
	}
	o->output_off = false;
	if (!*val)
		return 0;   /* "+F": output on, in the type already chosen */
	int type;
	switch (tolower((unsigned char)val[0])) {
	case 'n': type = IMG_PNG; break;
	case 'p': type = IMG_PPM; break;
	case 't': case 'c': type = IMG_TGA; break;   /* 'c' is RLE TGA: same pixels */
	case 'e': type = IMG_EXR; break;
	case 'h': type = IMG_HDR; break;
	case 'j': case 'b': case 's':
		return diag_errbuf(err, errlen, "option '%s': output type '%c' is not supported by snell "
		                   "(use N, P, T, C, E or H)", name, val[0]);
	default:
		return diag_errbuf(err, errlen, "option '%s': unknown output type '%c' "
		                   "(N, P, T, C, E or H)", name, val[0]);
	}
	const char *rest = val + 1;
	if (*rest) {
		int bits;
		if (tolower((unsigned char)*rest) == 'g') {
			if (type != IMG_PNG)
				return diag_errbuf(err, errlen, "option '%s': greyscale output is supported for "
				                   "PNG only (+FNg)", name);
			if (rest[1])
				return diag_errbuf(err, errlen, "option '%s': unexpected '%s' after the greyscale "
				                   "flag", name, rest + 1);
			o->grey = true;
			o->format = type;
			return 0;
		}
		if (!to_int(rest, &bits) || (bits != 8 && bits != 16))
			return diag_errbuf(err, errlen, "option '%s': bit depth '%s' is not 8 or 16", name, rest);
		o->bits = bits;
	}
	o->format = type;
	return 0;
}

static int set_bits(Options *o, const char *name, bool on, const char *val, char *err,
                    size_t errlen)
{
	int b;
	(void)on;
	if (need_int(name, val, &b, err, errlen))
		return -1;
	if (b < 1 || b > 16)
		return diag_errbuf(err, errlen, "option '%s': %s bits per colour is out of range (1..16)",
		                   name, val);
	o->bits = b > 8 ? 16 : 8;
	return 0;
}

static int set_alpha(Options *o, const char *name, bool on, const char *val, char *err,
                     size_t errlen)
{
	if (no_value(name, val, err, errlen))
		return -1;
	o->alpha = on;
	return 0;
}

static int set_grey(Options *o, const char *name, bool on, const char *val, char *err,
                    size_t errlen)
{
	if (no_value(name, val, err, errlen))
		return -1;
	o->grey = on;
	return 0;
}

static int set_lib_path(Options *o, const char *name, bool on, const char *val, char *err,
                        size_t errlen)
{
	(void)on;
	if (!*val)
		return bad_value(name, val, "a directory", err, errlen);
	o->lib_paths = xrealloc(o->lib_paths, (size_t)(o->nlib + 1) * sizeof *o->lib_paths);
	o->lib_paths[o->nlib++] = xstrdup(val);
	return 0;
}

/* Declare=NAME=VALUE; a later declaration of the same name replaces it. */
static int set_declare(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	(void)on;
	const char *eq = strchr(val, '=');
	if (!eq || eq == val)
		return bad_value(name, val, "of the form NAME=VALUE", err, errlen);
	size_t n = (size_t)(eq - val);
	if (!isalpha((unsigned char)val[0]) && val[0] != '_')
		return diag_errbuf(err, errlen, "option '%s': '%.*s' is not an identifier", name, (int)n, val);
	for (size_t i = 0; i < n; i++)
		if (!isalnum((unsigned char)val[i]) && val[i] != '_')
			return diag_errbuf(err, errlen, "option '%s': '%.*s' is not an identifier", name,
			                   (int)n, val);
	if (!eq[1])
		return diag_errbuf(err, errlen, "option '%s': no value for '%.*s'", name, (int)n, val);
	char *id = xrealloc(NULL, n + 1);
	memcpy(id, val, n);
	id[n] = '\0';
	for (int i = 0; i < o->ndeclares; i++)
		if (strcmp(o->declares[i].name, id) == 0) {
			free(id);
			set_string(&o->declares[i].value, eq + 1);
			return 0;
		}
	o->declares = xrealloc(o->declares, (size_t)(o->ndeclares + 1) * sizeof *o->declares);
	o->declares[o->ndeclares].name = id;
	o->declares[o->ndeclares].value = xstrdup(eq + 1);
	o->ndeclares++;
	return 0;
}

static int set_window_value(double *dst, const char *name, const char *val, char *err,
                            size_t errlen)
{
	double v;
	if (need_double(name, val, &v, err, errlen))
		return -1;
	if (v < 0)
		return diag_errbuf(err, errlen, "option '%s': %s is negative", name, val);
	*dst = v;
	return 0;
}

static int set_start_row(Options *o, const char *name, bool on, const char *val, char *err,
                         size_t errlen)
{
	(void)on;
	return set_window_value(&o->start_row, name, val, err, errlen);
}

static int set_end_row(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	(void)on;
	return set_window_value(&o->end_row, name, val, err, errlen);
}

static int set_start_col(Options *o, const char *name, bool on, const char *val, char *err,
                         size_t errlen)
{
	(void)on;
	return set_window_value(&o->start_col, name, val, err, errlen);
}

static int set_end_col(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	(void)on;
	return set_window_value(&o->end_col, name, val, err, errlen);
}

/* POV-Ray clamps the quality to 0..9 (10 and 11 once meant radiosity). */
static int set_quality(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	int q;
	(void)on;
	if (need_int(name, val, &q, err, errlen))
		return -1;
	o->quality = (int)clamp(q, 0, 9);
	return 0;
}

static int set_clock(Options *o, const char *name, bool on, const char *val, char *err,
                     size_t errlen)
{
	(void)on;
	if (need_double(name, val, &o->clock, err, errlen))
		return -1;
	o->clock_given = true;
	return 0;
}

static int set_clock_initial(Options *o, const char *name, bool on, const char *val,
                             char *err, size_t errlen)
{
	(void)on;
	return need_double(name, val, &o->clock_initial, err, errlen);
}

static int set_clock_final(Options *o, const char *name, bool on, const char *val, char *err,
                           size_t errlen)
{
	(void)on;
	return need_double(name, val, &o->clock_final, err, errlen);
}

static int set_frame_initial(Options *o, const char *name, bool on, const char *val,
                             char *err, size_t errlen)
{
	(void)on;
	o->frame_initial_set = true;
	return need_int(name, val, &o->frame_initial, err, errlen);
}

static int set_frame_final(Options *o, const char *name, bool on, const char *val, char *err,
                           size_t errlen)
{
	(void)on;
	o->frame_final_set = true;
	return need_int(name, val, &o->frame_final, err, errlen);
}

static int set_frame_step(Options *o, const char *name, bool on, const char *val, char *err,
                          size_t errlen)
{
	(void)on;
	return need_int(name, val, &o->frame_step, err, errlen);
}

static int set_cyclic(Options *o, const char *name, bool on, const char *val, char *err,
                      size_t errlen)
{
	if (no_value(name, val, err, errlen))
		return -1;
	o->cyclic = on;
	return 0;
}

/* +SF/+EF: POV-Ray reads the switch as a whole frame number unless its
 * value starts with 0 ("+SF0.25" is a fraction of the frames, "+SF2.5"
 * frame 2); the INI keys are always read as numbers, a value in (0,1)
 * being a fraction (io/anim.c). */
static int set_subset(double *dst, bool *set, const char *name, const char *val, char *err,
                      size_t errlen)
{
	double v;
	if (need_double(name, val, &v, err, errlen))
		return -1;
	if ((name[0] == '+' || name[0] == '-') && val[0] != '0')
		v = trunc(v);
	*dst = v;
	*set = true;
	return 0;
}

static int set_subset_start(Options *o, const char *name, bool on, const char *val, char *err,
                            size_t errlen)
{
	(void)on;
	return set_subset(&o->subset_start, &o->subset_start_set, name, val, err, errlen);
}

static int set_subset_end(Options *o, const char *name, bool on, const char *val, char *err,
                          size_t errlen)
{
	(void)on;
	return set_subset(&o->subset_end, &o->subset_end_set, name, val, err, errlen);
}

static int set_file_gamma(Options *o, const char *name, bool on, const char *val, char *err,
                          size_t errlen)
{
	double g;
	(void)on;
	o->file_gamma_set = true;
	if (strcasecmp(val, "srgb") == 0) {
		o->file_gamma_srgb = true;
		return 0;
	}
	if (!to_double(val, &g) || g <= 0)
		return bad_value(name, val, "sRGB or a positive number", err, errlen);
	o->file_gamma_srgb = false;
	o->file_gamma = g;
	return 0;
}

static int set_version(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	double v;
	(void)on;
	if (need_double(name, val, &v, err, errlen))
		return -1;
	if (v < 1.0 || v > 100)
		return diag_errbuf(err, errlen, "option '%s': '%s' is not a language version", name, val);
	o->version = v;
	return 0;
}

/* Stream bits in stream_flags, set when that stream is shown. */
enum { STREAM_DEBUG = 1, STREAM_FATAL = 2, STREAM_RENDER = 4, STREAM_STATS = 8,
       STREAM_WARNING = 16 };

static int set_stream_bit(Options *o, int bit, bool on)
{
	if (on)
		o->stream_flags |= bit;
	else
		o->stream_flags &= ~bit;
	return 0;
}

/* +G<x>[file]: a file name after the letter would redirect that stream to a
 * file; snell keeps its messages on stderr and ignores the name. */
static int set_stream_all(Options *o, const char *name, bool on, const char *val, char *err,
                          size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	o->quiet_all = !on;
	o->stream_flags = on ? STREAM_DEBUG | STREAM_FATAL | STREAM_RENDER | STREAM_STATS |
	                       STREAM_WARNING : 0;
	return 0;
}

static int set_stream_debug(Options *o, const char *name, bool on, const char *val,
                            char *err, size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	return set_stream_bit(o, STREAM_DEBUG, on);
}

static int set_stream_fatal(Options *o, const char *name, bool on, const char *val,
                            char *err, size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	return set_stream_bit(o, STREAM_FATAL, on);
}

static int set_stream_render(Options *o, const char *name, bool on, const char *val,
                             char *err, size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	return set_stream_bit(o, STREAM_RENDER, on);
}

static int set_stream_stats(Options *o, const char *name, bool on, const char *val,
                            char *err, size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	return set_stream_bit(o, STREAM_STATS, on);
}

static int set_stream_warning(Options *o, const char *name, bool on, const char *val,
                              char *err, size_t errlen)
{
	(void)name, (void)val, (void)err, (void)errlen;
	return set_stream_bit(o, STREAM_WARNING, on);
}

/* Options that change nothing in the image a file renderer writes (pause,
 * preview, bounding, block order, ...): accepted so that command lines and
 * INI files written for POV-Ray keep working. */
static int ignore(Options *o, const char *name, bool on, const char *val, char *err,
                  size_t errlen)
{
	(void)o, (void)name, (void)on, (void)val, (void)err, (void)errlen;
	return 0;
}

/* Options that would change the picture in a way snell does not implement
 * are refused rather than silently ignored; turning them off is fine. */
static int unsupported(Options *o, const char *name, bool on, const char *val, char *err,
                       size_t errlen)
{
	(void)o, (void)val;
	if (!on)
		return 0;
	return diag_errbuf(err, errlen, "option '%s' is not supported by snell", name);
}

/* The radiosity cache file (trace/radiosity_file.c): +RFI reads it before
 * the pretrace, +RFO writes it; +RF names it (POV-Ray's default is
 * object.rca in the working folder, whatever the scene). */
static int set_rad_from_file(Options *o, const char *name, bool on, const char *val,
                             char *err, size_t errlen)
{
	if (no_value(name, val, err, errlen))
		return -1;
	o->rad_from_file = on;
	return 0;
}

static int set_rad_to_file(Options *o, const char *name, bool on, const char *val,
                           char *err, size_t errlen)
{
	if (no_value(name, val, err, errlen))
		return -1;
	o->rad_to_file = on;
	return 0;
}

static int set_rad_file(Options *o, const char *name, bool on, const char *val, char *err,
                        size_t errlen)
{
	(void)on;
	if (!*val)
		return bad_value(name, val, "a file name", err, errlen);
	set_string(&o->rad_file, val);
	return 0;
}

/* `key` settings whose value is a boolean word; the others take a value. */
enum { VALUE, BOOL };

typedef struct {
	const char *sw;       /* switch letters after +/-, NULL if none */
	const char *key;      /* INI key, NULL if none */
	int kind;             /* how the key's value is read */
	Setter set;
} OptDef;

static const OptDef optdefs[] = {
	{"I", "Input_File_Name", VALUE, set_input},
	{"O", "Output_File_Name", VALUE, set_output},
	{NULL, "Output_To_File", BOOL, set_output_to_file},
	{"W", "Width", VALUE, set_width},
	{"H", "Height", VALUE, set_height},
	{"A", "Antialias", BOOL, set_antialias},
	{NULL, "Antialias_Threshold", VALUE, set_aa_threshold},
	{"AM", "Sampling_Method", VALUE, set_aa_method},
	{"R", "Antialias_Depth", VALUE, set_aa_depth},
	/* the radiosity cache file: its name alone does nothing (POV-Ray reads
	 * or writes it only with +RFI or +RFO). The vain pretrace (on by
	 * default) has POV-Ray's pretrace camera rays light their hits in full
	 * for the preview window; the cache, and so the picture, is the same
	 * either way, and snell's pretrace always skips that light (-RVP). */
	{"RFI", "Radiosity_From_File", BOOL, set_rad_from_file},
	{"RFO", "Radiosity_To_File", BOOL, set_rad_to_file},
	{"RF", "Radiosity_File_Name", VALUE, set_rad_file},
	{"RVP", "Radiosity_Vain_Pretrace", BOOL, ignore},
	{"J", "Jitter", BOOL, set_jitter},
	{NULL, "Jitter_Amount", VALUE, set_jitter_amount},
	{"AG", "Antialias_Gamma", VALUE, set_aa_gamma},
	{"AC", "Antialias_Confidence", VALUE, ignore},
	{"V", "Verbose", BOOL, set_verbose},
	{"D", "Display", BOOL, set_display},
	{NULL, "Display_Gamma", VALUE, ignore},
	{"WT", "Work_Threads", VALUE, set_threads},
	{"F", "Output_File_Type", VALUE, set_format},
	{NULL, "Bits_Per_Color", VALUE, set_bits},
	{"UA", "Output_Alpha", BOOL, set_alpha},
	{NULL, "Grayscale_Output", BOOL, set_grey},
	{"L", "Library_Path", VALUE, set_lib_path},
	{NULL, "Declare", VALUE, set_declare},
	{"SR", "Start_Row", VALUE, set_start_row},
	{"S", NULL, VALUE, set_start_row},
	{"ER", "End_Row", VALUE, set_end_row},
	{"E", NULL, VALUE, set_end_row},
	{"SC", "Start_Column", VALUE, set_start_col},
	{"EC", "End_Column", VALUE, set_end_col},
	{"Q", "Quality", VALUE, set_quality},
	{"K", "Clock", VALUE, set_clock},
	{"KI", "Initial_Clock", VALUE, set_clock_initial},
	{"KF", "Final_Clock", VALUE, set_clock_final},
	{"KFI", "Initial_Frame", VALUE, set_frame_initial},
	{"KFF", "Final_Frame", VALUE, set_frame_final},
	{"KC", "Cyclic_Animation", BOOL, set_cyclic},
	{"SF", "Subset_Start_Frame", VALUE, set_subset_start},
	{"EF", "Subset_End_Frame", VALUE, set_subset_end},
	{"STP", "Frame_Step", VALUE, set_frame_step},
	{NULL, "File_Gamma", VALUE, set_file_gamma},
	{"MV", "Version", VALUE, set_version},
	{"GA", "All_Console", BOOL, set_stream_all},
	{"GD", "Debug_Console", BOOL, set_stream_debug},
	{"GF", "Fatal_Console", BOOL, set_stream_fatal},
	{"GR", "Render_Console", BOOL, set_stream_render},
	{"GS", "Statistic_Console", BOOL, set_stream_stats},
	{"GW", "Warning_Console", BOOL, set_stream_warning},
	{NULL, "All_File", VALUE, ignore},
	{NULL, "Debug_File", VALUE, ignore},
	{NULL, "Fatal_File", VALUE, ignore},
	{NULL, "Render_File", VALUE, ignore},
	{NULL, "Statistic_File", VALUE, ignore},
	{NULL, "Warning_File", VALUE, ignore},
	{"GI", "Create_Ini", VALUE, ignore},
	{"GP", NULL, VALUE, ignore},
	{"P", "Pause_When_Done", BOOL, ignore},
	{"X", "Test_Abort", BOOL, ignore},
	{"XI", "Test_Abort_Count", VALUE, ignore},
	{"C", "Continue_Trace", BOOL, ignore},
	{"B", "Output_File_Buffer", VALUE, ignore},
	{NULL, "Buffer_Output", BOOL, ignore},
	{NULL, "Buffer_Size", VALUE, ignore},
	{"BS", "Render_Block_Size", VALUE, ignore},
	{NULL, "Render_Block_Step", VALUE, ignore},
	{"RP", "Render_Pattern", VALUE, ignore},
	{"SP", "Preview_Start_Size", VALUE, ignore},
	{"EP", "Preview_End_Size", VALUE, ignore},
	{"MB", "Bounding_Threshold", VALUE, ignore},
	{NULL, "Bounding", BOOL, ignore},
	{NULL, "Bounding_Method", VALUE, ignore},
	{"UL", "Light_Buffer", BOOL, ignore},
	{"UV", "Vista_Buffer", BOOL, ignore},
	{"UD", "Draw_Vistas", BOOL, ignore},
	{"UR", "Remove_Bounds", BOOL, ignore},
	{"SU", "Split_Unions", BOOL, ignore},
	{"WL", "Warning_Level", VALUE, ignore},
	{NULL, "Palette", VALUE, ignore},
	{NULL, "Dither_Method", VALUE, ignore},
	{"TH", "Dither", BOOL, unsupported},
	{"UF", "Field_Render", BOOL, unsupported},
	{"UO", "Odd_Field", BOOL, ignore},
	{"HI", "Include_Header", VALUE, unsupported},
	{NULL, "Pre_Scene_Command", VALUE, unsupported},
	{NULL, "Pre_Frame_Command", VALUE, unsupported},
	{NULL, "Post_Scene_Command", VALUE, unsupported},
	{NULL, "Post_Frame_Command", VALUE, unsupported},
	{NULL, "User_Abort_Command", VALUE, unsupported},
	{NULL, "Fatal_Error_Command", VALUE, unsupported},
};

static const int noptdefs = sizeof optdefs / sizeof optdefs[0];

/* The longest switch name that starts `body` wins, so "WT4" is threads and
 * "W160" the width. */
static const OptDef *find_switch(const char *body)
{
	const OptDef *best = NULL;
	size_t best_len = 0;
	for (int i = 0; i < noptdefs; i++) {
		const char *sw = optdefs[i].sw;
		if (!sw)
			continue;
		size_t n = strlen(sw);
		if (n > best_len && strncasecmp(body, sw, n) == 0) {
			best = &optdefs[i];
			best_len = n;
		}
	}
	return best;
}

static int apply_switch(Options *o, const char *item, char *err, size_t errlen)
{
	const OptDef *d = find_switch(item + 1);
	if (!d)
		return diag_errbuf(err, errlen, "unknown option '%s'", item);
	return d->set(o, item, item[0] == '+', item + 1 + strlen(d->sw), err, errlen);
}

static int apply_key(Options *o, const char *key, size_t keylen, const char *val, char *err,
                     size_t errlen)
{
	for (int i = 0; i < noptdefs; i++) {
		const OptDef *d = &optdefs[i];
		if (!d->key || strlen(d->key) != keylen || strncasecmp(d->key, key, keylen) != 0)
			continue;
		if (d->kind == VALUE)
			return d->set(o, d->key, true, val, err, errlen);
		bool on;
		if (!to_bool(val, &on)) {
			/* Antialias=0.3 style: POV-Ray reads a bare number as on */
			double t;
			if (!to_double(val, &t))
				return bad_value(d->key, val, "on or off", err, errlen);
			on = t != 0;
		}
		return d->set(o, d->key, on, "", err, errlen);
	}
	return diag_errbuf(err, errlen, "unknown option '%.*s'", (int)keylen, key);
}

/* Strip surrounding white space and one pair of double quotes, in place. */
static char *trim(char *s)
{
	while (isspace((unsigned char)*s))
		s++;
	size_t n = strlen(s);
	while (n && isspace((unsigned char)s[n - 1]))
		s[--n] = '\0';
	if (n >= 2 && s[0] == '"' && s[n - 1] == '"') {
		s[n - 1] = '\0';
		s++;
	}
	return s;
}

/* --name=value or --name value (the second form is handled by the caller,
 * which passes the next argument as `next`). Returns 1 when `next` was
 * used, 0 when not, -1 on error. */
static int apply_long(Options *o, const char *item, const char *next, char *err, size_t errlen)
{
	const char *eq = strchr(item, '=');
	size_t n = eq ? (size_t)(eq - item) : strlen(item);
	const char *val = eq ? eq + 1 : next;
	int used = eq ? 0 : 1;

	if (n == 6 && strncmp(item, "--help", n) == 0) {
		o->help = true;
		return eq ? diag_errbuf(err, errlen, "option '--help' takes no value") : 0;
	}
	if (n == 9 && strncmp(item, "--version", n) == 0) {
		o->version_flag = true;
		return eq ? diag_errbuf(err, errlen, "option '--version' takes no value") : 0;
	}
	if (n == 12 && strncmp(item, "--parse-only", n) == 0) {
		o->parse_only = true;
		return eq ? diag_errbuf(err, errlen, "option '--parse-only' takes no value") : 0;
	}
	if (n == 6 && strncmp(item, "--tile", n) == 0) {
		/* --tile alone: the window is the tile; no "--tile VALUE" form,
		 * since the next word is usually the scene */
		o->tile = true;
		if (!eq)
			return 0;
		char tail;
		if (sscanf(eq + 1, "%d/%d%c", &o->tile_k, &o->tile_n, &tail) != 2 || o->tile_n < 1 ||
		    o->tile_k < 1 || o->tile_k > o->tile_n)
			return diag_errbuf(err, errlen, "option '--tile': '%s' is not K/N (strip K of N, "
			                   "1 <= K <= N)", eq + 1);
		return 0;
	}
	if (n == 13 && strncmp(item, "--motion-blur", n) == 0) {
		if (!val || !*val)
			return diag_errbuf(err, errlen, "option '--motion-blur' needs a value");
		char *end;
		errno = 0;
		long m = strtol(val, &end, 10);
		double sh = 0.5;
		if (*end == ',') {
			if (!to_double(end + 1, &sh) || sh <= 0 || sh > 1)
				return diag_errbuf(err, errlen, "option '--motion-blur': shutter '%s' is not in "
				                   "(0,1] (a share of the frame interval)", end + 1);
		} else if (*end) {
			m = -1;
		}
		if (errno || m < 1 || m > 1024)
			return diag_errbuf(err, errlen, "option '--motion-blur': '%s' is not N[,shutter] "
			                   "(1 <= N <= 1024 subframes)", val);
		o->motion_blur = m > 1 ? (int)m : 0;
		o->shutter = sh;
		return used;
	}
	if (!((n == 7 && strncmp(item, "--stats", n) == 0) ||
	      (n == 13 && strncmp(item, "--trace-pixel", n) == 0) ||
	      (n == 9 && strncmp(item, "--fresnel", n) == 0) ||
	      (n == 10 && strncmp(item, "--max-loop", n) == 0)))
		return diag_errbuf(err, errlen, "unknown option '%.*s'", (int)n, item);
	if (!val || !*val)
		return diag_errbuf(err, errlen, "option '%.*s' needs a value", (int)n, item);

	if (item[2] == 's') {
		set_string(&o->stats_file, val);
	} else if (item[2] == 't') {
		int x, y;
		char tail;
		if (sscanf(val, "%d,%d%c", &x, &y, &tail) != 2 || x < 0 || y < 0)
			return diag_errbuf(err, errlen, "option '--trace-pixel': '%s' is not X,Y "
			                   "(0-based pixel column and row)", val);
		o->trace_pixel = true;
		o->trace_x = x;
		o->trace_y = y;
	} else if (item[2] == 'f') {
		if (strcmp(val, "schlick") == 0)
			o->schlick = true;
		else if (strcmp(val, "exact") == 0)
			o->schlick = false;
		else
			return diag_errbuf(err, errlen, "option '--fresnel': '%s' is not schlick or exact", val);
	} else {
		char *end;
		errno = 0;
		long m = strtol(val, &end, 10);
		if (*end || errno || m < 1 || m > 2000000000)
			return diag_errbuf(err, errlen, "option '--max-loop': '%s' is not a positive count", val);
		o->max_iterations = (int)m;
	}
	return used;
}

/* A bare argument: scene.pov, a library folder (ending in '/'), or an INI
 * file, possibly with a [Section]. */
static int apply_bare(Options *o, const char *item, char *err, size_t errlen)
{
	size_t n = strlen(item);
	if (ends_with_ci(item, ".pov")) {
		set_string(&o->input, item);
		return 0;
	}
	if (item[n - 1] == '/')
		return set_lib_path(o, item, true, item, err, errlen);

	char *path = xstrdup(item), *section = NULL;
	char *open = strrchr(path, '[');
	if (n > 2 && item[n - 1] == ']' && open && open != path) {
		*open = '\0';
		section = open + 1;
		section[strlen(section) - 1] = '\0';
	}
	int rc = opt_parse_ini(o, path, section, err, errlen);
	free(path);
	return rc;
}

int opt_apply(Options *o, const char *item, char *err, size_t errlen)
{
	if (!item[0])
		return 0;
	if (item[0] == '-' && item[1] == '-')
		return apply_long(o, item, NULL, err, errlen) < 0 ? -1 : 0;
	if (item[0] == '+' || item[0] == '-') {
		if (!item[1])
			return diag_errbuf(err, errlen, "unknown option '%s'", item);
		return apply_switch(o, item, err, errlen);
	}
	const char *eq = strchr(item, '=');
	if (eq && eq > item) {
		size_t k = (size_t)(eq - item);
		while (k && isspace((unsigned char)item[k - 1]))
			k--;
		bool is_key = k > 0;
		for (size_t i = 0; i < k; i++)
			if (!isalnum((unsigned char)item[i]) && item[i] != '_')
				is_key = false;
		if (is_key) {
			char *val = xstrdup(eq + 1);
			int rc = apply_key(o, item, k, trim(val), err, errlen);
			free(val);
			return rc;
		}
	}
	return apply_bare(o, item, err, errlen);
}

int opt_parse_args(Options *o, int argc, char **argv, char *err, size_t errlen)
{
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (a[0] == '-' && a[1] == '-' && !strchr(a, '=') && strcmp(a, "--tile") != 0) {
			int used = apply_long(o, a, i + 1 < argc ? argv[i + 1] : NULL, err, errlen);
			if (used < 0)
				return -1;
			i += used;
			continue;
		}
		if (opt_apply(o, a, err, errlen) != 0)
			return -1;
	}
	return 0;
}

/* One INI line: switches (several may share a line), Key=Value, or a bare
 * item such as another INI file. */
static int apply_ini_line(Options *o, char *line, const char *path, int lineno, char *err,
                          size_t errlen)
{
	int rc = 0;
	if (line[0] == '+' || line[0] == '-') {
		for (char *tok = strtok(line, " \t"); tok && rc == 0; tok = strtok(NULL, " \t"))
			rc = opt_apply(o, tok, err, errlen);
	} else {
		rc = opt_apply(o, line, err, errlen);
	}
	if (rc != 0 && err && errlen) {
		char *msg = xstrdup(err);
		snprintf(err, errlen, "%s:%d: %s", path, lineno, msg);
		free(msg);
	}
	return rc;
}

int opt_parse_ini(Options *o, const char *path, const char *section, char *err, size_t errlen)
{
	FILE *f = fopen(path, "r");
	char *tried = NULL;
	if (!f && !ends_with_ci(path, ".ini")) {
		/* like POV-Ray, "render[s2]" finds render.ini */
		tried = xrealloc(NULL, strlen(path) + 5);
		strcpy(tried, path);
		strcat(tried, ".ini");
		f = fopen(tried, "r");
		if (f)
			path = tried;
	}
	if (!f) {
		int e = errno;
		free(tried);
		return diag_errbuf(err, errlen, "cannot open INI file '%s': %s", path, strerror(e));
	}
	if (ini_depth >= MAX_INI_DEPTH) {
		fclose(f);
		free(tried);
		return diag_errbuf(err, errlen, "INI files nested more than %d deep (at '%s')",
		                   MAX_INI_DEPTH, path);
	}
	ini_depth++;

	/* Lines before the first [Section] always apply; a section's lines
	 * only when that section was asked for. */
	bool active = true;
	char *line = NULL;
	size_t cap = 0;
	int lineno = 0, rc = 0;
	while (rc == 0 && getline(&line, &cap, f) >= 0) {
		lineno++;
		char *semi = strchr(line, ';');
		if (semi)
			*semi = '\0';
		char *s = trim(line);
		if (!*s)
			continue;
		if (s[0] == '[') {
			char *close = strchr(s, ']');
			if (!close) {
				rc = diag_errbuf(err, errlen, "%s:%d: '[' without ']'", path, lineno);
				break;
			}
			*close = '\0';
			char *name = trim(s + 1);
			active = section && strcasecmp(name, section) == 0;
			continue;
		}
		if (active)
			rc = apply_ini_line(o, s, path, lineno, err, errlen);
	}
	free(line);
	fclose(f);
	free(tried);
	ini_depth--;
	return rc;
}

void opt_init(Options *o)
{
	memset(o, 0, sizeof *o);
	o->width = 160;
	o->height = 120;
	o->aa_threshold = 0.3;
	o->aa_method = 1;
	o->aa_depth = 3;
	o->jitter = true;
	o->jitter_amount = 1.0;
	o->aa_gamma = 2.5;
	o->format = -1;
	o->start_row = o->end_row = o->start_col = o->end_col = -1;
	o->quality = 9;
	o->file_gamma_srgb = true;
	o->file_gamma = 2.2;
	o->stream_flags = STREAM_DEBUG | STREAM_FATAL | STREAM_RENDER | STREAM_STATS |
	                  STREAM_WARNING;
	o->clock_final = 1.0;
	o->frame_initial = o->frame_final = 1;
	o->frame_step = 1;
	o->shutter = 0.5;
	o->max_iterations = 10000000;
}

void opt_free(Options *o)
{
	free(o->input);
	free(o->input_name);
	free(o->output);
	for (int i = 0; i < o->nlib; i++)
		free(o->lib_paths[i]);
	free(o->lib_paths);
	for (int i = 0; i < o->ndeclares; i++) {
		free(o->declares[i].name);
		free(o->declares[i].value);
	}
	free(o->declares);
	free(o->stats_file);
	free(o->rad_file);
	memset(o, 0, sizeof *o);
}

/* POV-Ray reads a start in [0,1) and an end in [0,1] as a fraction of the
 * size, anything else as a 1-based pixel number. It keeps the fraction in
 * single precision, which shows: +ER0.7 on 10 rows ends at row 6 (1-based),
 * not 7, because (double)0.7f * 10 is just below 7. */
static int window_start(double v, int size)
{
	if (v < 0)
		return 0;
	if (v < 1.0)
		return (int)((double)(float)v * size);
	return v > INT_MAX ? INT_MAX : (int)v - 1;
}

static int window_end(double v, int size)
{
	if (v < 0)
		return size - 1;
	if (v <= 1.0)
		return (int)((double)(float)v * size) - 1;
	return v > INT_MAX ? INT_MAX : (int)v - 1;
}

void opt_window(const Options *o, int *x0, int *x1, int *y0, int *y1)
{
	*x0 = window_start(o->start_col, o->width);
	*x1 = window_end(o->end_col, o->width);
	*y0 = window_start(o->start_row, o->height);
	*y1 = window_end(o->end_row, o->height);
	if (o->tile_n > 0) {
		/* --tile=K/N: row strip K of N, whole rows, the strips' sizes
		 * differing by one row at most */
		*x0 = 0;
		*x1 = o->width - 1;
		*y0 = (int)((long long)(o->tile_k - 1) * o->height / o->tile_n);
		*y1 = (int)((long long)o->tile_k * o->height / o->tile_n) - 1;
	}
}

static bool file_exists(const char *path)
{
	return access(path, F_OK) == 0;
}

/* The name with its last extension removed ("sub/x.pov" -> "sub/x"). */
static char *strip_extension(const char *path)
{
	char *s = xstrdup(path);
	char *dot = strrchr(s, '.'), *slash = strrchr(s, '/');
	if (dot && (!slash || dot > slash + 1))
		*dot = '\0';
	return s;
}

static char *concat(const char *a, const char *b)
{
	char *s = xrealloc(NULL, strlen(a) + strlen(b) + 1);
	strcpy(s, a);
	strcat(s, b);
	return s;
}

/* Output name and type. Like POV-Ray the default file is the input's name
 * with the type's extension, beside the input, and an explicit +F type
 * whose extension the name lacks gets it appended. Unlike POV-Ray, without
 * +F a known image extension on the name chooses the type (+Oout.exr writes
 * OpenEXR, where POV-Ray would write out.exr.png). */
static void resolve_output(Options *o)
{
	int type = o->format;
	if (type < 0 && o->output && strcmp(o->output, "-") != 0)
		type = img_type_from_name(o->output);
	if (type < 0)
		type = IMG_PNG;
	o->format = type;
	const char *ext = img_type_extension((ImgType)type);

	if (!o->output || o->output[strlen(o->output) - 1] == '/') {
		char *base = strip_extension(o->input);
		if (o->output) {
			const char *slash = strrchr(base, '/');
			char *name = concat(o->output, slash ? slash + 1 : base);
			free(base);
			base = name;
		}
		free(o->output);
		o->output = concat(base, ext);
		free(base);
		return;
	}
	if (strcmp(o->output, "-") == 0)
		return;
	if (img_type_from_name(o->output) != type) {
		char *name = concat(o->output, ext);
		free(o->output);
		o->output = name;
	}
}

int opt_finish(Options *o, char *err, size_t errlen)
{
	if (!o->input)
		return diag_errbuf(err, errlen, "no scene file given (name it as scene.pov or +Iscene.pov)");
	const char *slash = strrchr(o->input, '/');
	set_string(&o->input_name, slash ? slash + 1 : o->input);
	if (!file_exists(o->input) && !ends_with_ci(o->input, ".pov")) {
		char *p = concat(o->input, ".pov");
		if (file_exists(p)) {
			free(o->input);
			o->input = p;
		} else {
			free(p);
		}
	}
	/* a still's clock (pov-semantics §11.1): +K as POV-Ray keeps it, in
	 * single precision, and every predeclared frame identifier 0 */
	memset(&o->frame, 0, sizeof o->frame);
	o->frame.clock = o->clock_given ? (double)(float)o->clock : 0;
	o->frame.clock_on = o->clock_given;
	resolve_output(o);
	if (o->bits == 0)
		o->bits = 8;
	/* POV-Ray writes grey PNGs at 16 bits whatever else it is told */
	if (o->grey && !o->output_off) {
		if (o->format != IMG_PNG)
			return diag_errbuf(err, errlen, "Grayscale_Output: greyscale output is supported for "
			                   "PNG only");
		o->bits = 16;
	}

	if (o->tile && o->tile_n > o->height)
		return diag_errbuf(err, errlen, "option '--tile=%d/%d': a %d-row picture has fewer than "
		                   "%d strips", o->tile_k, o->tile_n, o->height, o->tile_n);
	if (o->tile && (o->format != IMG_PNG || strcmp(o->output, "-") == 0))
		return diag_errbuf(err, errlen, "option '--tile' writes PNG files (+FN, and an output "
		                   "file rather than '-')");
	int x0, x1, y0, y1;
	opt_window(o, &x0, &x1, &y0, &y1);
	if (x0 < 0 || x0 >= o->width || y0 < 0 || y0 >= o->height)
		return diag_errbuf(err, errlen, "invalid start column or row (+SC/+SR) for a %dx%d image",
		                   o->width, o->height);
	if (x1 < 0 || x1 >= o->width || y1 < 0 || y1 >= o->height)
		return diag_errbuf(err, errlen, "invalid end column or row (+EC/+ER) for a %dx%d image",
		                   o->width, o->height);
	return 0;
}

void opt_print_help(FILE *out)
{
	fputs(
"usage: snell [options] scene.pov [options]\n"
"\n"
"snell renders POV-Ray 3.7 scene files and takes POV-Ray's options: +X turns\n"
"a switch on, -X off, Key=Value pairs and INI files work as in POV-Ray, and\n"
"options apply in order (later ones win). Case does not matter. Unlike\n"
"POV-Ray, snell reads no povray.ini of its own.\n"
"\n"
"Input and output\n"
"  scene.pov, +Ifile     scene file (\".pov\" is appended if not found)\n"
"  +Ofile                output file (default: the scene's name with the type's\n"
"                        extension, beside the scene; \"-\" = standard output;\n"
"                        a name ending in / is a folder)\n"
"  +F<t>[bits]           output type: N PNG (default), P PPM, T TGA, C TGA,\n"
"                        E OpenEXR (float, linear), H Radiance HDR;\n"
"                        bits 8 or 16 (+FN16); +FNg a 16-bit grey PNG\n"
"                        (Grayscale_Output). Without +F the output name's\n"
"                        extension picks the type. -F writes no file\n"
"  +UA / -UA             write an alpha channel\n"
"  File_Gamma=g|sRGB     output encoding (default sRGB; 1.0 = linear)\n"
"  +Lpath, dir/          add a library path for #include (repeatable)\n"
"  file.ini[Section]     read an INI file (and that section of it)\n"
"  Declare=NAME=VALUE    declare an identifier before the scene is parsed\n"
"  +MVx                  language version (Version=x)\n"
"  +Kf                   clock value of a still (default 0)\n"
"\n"
"Animation (as POV-Ray 3.7: the scene is parsed anew for every frame)\n"
"  +KFIn +KFFn           initial and final frame: frames 1..1 (the default)\n"
"                        are a still; anything else renders every frame, as\n"
"                        name01.png, name02.png, ... (digits of the final frame)\n"
"  +KIf +KFf             clock of the initial and final frame (default 0, 1)\n"
"  +SFn +EFn             render only frames n..m of the range (+SF0.5: from\n"
"                        half way; values in (0,1) are fractions)\n"
"  +KC / -KC             cyclic: the final frame is one step before the clock\n"
"                        wraps to the initial clock\n"
"  +STPn                 every n-th frame (Frame_Step)\n"
"\n"
"Image\n"
"  +Wn +Hn               width and height (default 160x120)\n"
"  +SRn +ERn +SCn +ECn   partial render: start/end row and column, as 1-based\n"
"                        pixels or as fractions (start in [0,1), end in [0,1]);\n"
"                        the rest of the image is black\n"
"  +Qn                   quality 0..9 (default 9)\n"
"  +RFI / +RFO           read / write the radiosity cache file (POV-Ray's .rca\n"
"                        text layout) before / after the pretrace\n"
"  +RFname               its name (Radiosity_File_Name; default object.rca)\n"
"\n"
"Antialiasing\n"
"  +A[t] / -A            antialiasing on/off, threshold t (default 0.3)\n"
"  +AMn                  method 1 (default) or 2 (adaptive)\n"
"  +Rn                   depth 1..9 (default 3)\n"
"  +J[f] / -J            jitter on (default, amount f = 1.0) / off\n"
"  +AGg                  antialiasing gamma (default 2.5)\n"
"\n"
"Running\n"
"  +WTn                  render threads (default: every core; 0 = every core)\n"
"  +V / -V               verbose: progress and statistics\n"
"  +GA / -GA             all console messages on/off (+GW +GS +GR +GD +GF)\n"
"  +D / -D               display: accepted and ignored (snell has no window)\n"
"  Ignored as in a file render: +P +X +C +B +BS +RP +SP +EP +MB +UL +UV +UD\n"
"  +UR +SU +WL Display_Gamma. Refused: +TH (dither), +UF, +HI, shell commands.\n"
"\n"
"INI keys: Input_File_Name Output_File_Name Output_To_File Width Height\n"
"  Antialias Antialias_Threshold Sampling_Method Antialias_Depth Jitter\n"
"  Jitter_Amount Antialias_Gamma Verbose Display Work_Threads Output_File_Type\n"
"  Bits_Per_Color Output_Alpha Grayscale_Output Library_Path Declare Start_Row End_Row\n"
"  Start_Column End_Column Quality Clock Initial_Clock Final_Clock\n"
"  Initial_Frame Final_Frame Subset_Start_Frame Subset_End_Frame\n"
"  Cyclic_Animation Frame_Step File_Gamma Version All_Console (and the other\n"
"  *_Console keys). ';' starts a comment; [Section] starts a section; lines\n"
"  may also hold +X switches.\n"
"\n"
"snell's own options\n"
"  --help                this text\n"
"  --version             print the version\n"
"  --parse-only          parse the scene, report its errors and warnings,\n"
"                        render and write nothing (exit 0 if it parsed)\n"
"  --stats=FILE          write the render statistics to FILE as JSON (in an\n"
"                        animation one file per frame, numbered as the images)\n"
"  --trace-pixel=X,Y     print the ray tree of one pixel (0-based) and stop\n"
"  --fresnel=schlick|exact  Fresnel weighting formula (default exact, as\n"
"                        POV-Ray; schlick is snell's faster approximation)\n"
"  --max-loop=N          bound on #while/#for iterations (default 10000000)\n"
"  --tile                write only the partial-render window (+SR/+ER/+SC/+EC),\n"
"                        as a PNG tile that records where it sits\n"
"  --tile=K/N            the same for row strip K of N (1 <= K <= N)\n"
"  --stitch OUT TILE...  put tiles back together into OUT, the file a single\n"
"                        render would have written; tiles that overlap, leave\n"
"                        pixels uncovered or come from other renders are errors\n"
"  --motion-blur=N[,S]   average N renders per frame in linear light, at clock\n"
"                        values spread over a shutter S frame intervals long\n"
"                        (default 0.5), centred on the frame's clock\n"
"\n"
"Exit status: 0 success, 1 scene or render failure, 2 bad command line.\n"
"snell(1) has the details, and describes snell-compare, which checks a scene\n"
"against POV-Ray.\n",
	      out);
}
