/* parse_image.c: image_map, bump_map, image_pattern, the image of a
 * material_map and of a height_field, and the image files behind them.
 *
 * The file is found as POV-Ray finds it (the working directory, then each
 * library path; snell also tries the main scene's folder last), read once
 * per parse through io's image.h whatever number of pigments name it, and
 * turned here, at parse time, into what the renderer reads: one r, g, b,
 * filter, transmit value per pixel in the scene's working gamma
 * (appearance/image_map.h). Doing the conversion here keeps appearance
 * free of files and gamma curves.
 *
 * The gamma rules are POV-Ray 3.7's for image files (the readers in base/image/):
 * in a legacy scene (no #version 3.7, no assumed_gamma) values are taken
 * as stored; otherwise a `gamma` keyword decodes the file with that curve,
 * and without it PNG follows its sRGB or gAMA chunk (sRGB if neither),
 * JPEG, GIF and TGA are sRGB, OpenEXR and HDR linear, and PPM, PGM, TIFF
 * and IFF are taken as stored; decoded values are then encoded with the
 * working gamma (assumed_gamma). A pre-3.7 scene with assumed_gamma
 * decodes files without chunks with the working gamma itself, so they too
 * pass unchanged. Alpha is never gamma-coded: transmit = 1 - alpha.
 *
 * Palette images (PNG with a PLTE; POV-Ray reads grey PNGs through a
 * table of greys too, but not as colour-mapped images) take `filter N, v`
 * and `transmit N, v` per palette entry, and `filter all v`/`transmit all v` set every entry;
 * other images add the `all` amounts to every pixel, as POV-Ray does.
 */
#include "lang/parse_api.h"
#include "appearance/image_map.h"
#include "io/image.h"
#include "lang/func_compile.h"
#include "geometry/shapes.h"
#include "appearance/pattern.h"
#include "appearance/pigment.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* A file read during this parse (in the parse arena). */
typedef struct CachedImage {
	struct CachedImage *next;
	char *path;
	ImgImage im;                   /* buffers in the parse arena */
	int type;                      /* how it was read: img_load's type */
} CachedImage;

typedef enum { FT_NONE = -1, FT_GIF, FT_TGA, FT_IFF, FT_PPM, FT_PGM, FT_PNG, FT_JPEG, FT_TIFF,
               FT_SYS, FT_EXR, FT_HDR, FT_BMP, FT_POT } FileType;

static const struct { int kw; FileType type; const char *ext; } file_types[] = {
	{KW_GIF, FT_GIF, "gif"}, {KW_TGA, FT_TGA, "tga"}, {KW_IFF, FT_IFF, "iff"},
	{KW_PPM, FT_PPM, "ppm"}, {KW_PGM, FT_PGM, "pgm"}, {KW_PNG, FT_PNG, "png"},
	{KW_JPEG, FT_JPEG, "jpeg"}, {KW_TIFF, FT_TIFF, "tiff"}, {KW_SYS, FT_SYS, NULL},
	{KW_EXR, FT_EXR, "exr"}, {KW_HDR, FT_HDR, "hdr"}, {KW_BMP, FT_BMP, "bmp"},
};

/* The type POV-Ray infers from a name's extension (its table has these). */
static FileType type_from_name(const char *name)
{
	static const struct { const char *ext; FileType t; } ext[] = {
		{"gif", FT_GIF}, {"tga", FT_TGA}, {"iff", FT_IFF}, {"ppm", FT_PPM}, {"pgm", FT_PGM},
		{"png", FT_PNG}, {"jpg", FT_JPEG}, {"jpeg", FT_JPEG}, {"tif", FT_TIFF},
		{"tiff", FT_TIFF}, {"exr", FT_EXR}, {"hdr", FT_HDR}, {"bmp", FT_BMP},
	};
	const char *dot = strrchr(name, '.'), *slash = strrchr(name, '/');
	if (!dot || (slash && dot < slash))
		return FT_NONE;
	for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++)
		if (strcasecmp(dot + 1, ext[i].ext) == 0)
			return ext[i].t;
	return FT_NONE;
}

/* Where the file is: as named, in each library path, beside the scene;
 * then all that again with the type's extension appended, as POV-Ray
 * does. */
static char *find_image_as(Parse *p, const char *name)
{
	if (access(name, F_OK) == 0 || name[0] == '/')
		return arena_strdup(&p->arena, name);
	char path[4096];
	for (int i = 0; i < p->opt->nlib; i++) {
		const char *lp = p->opt->lib_paths[i];
		size_t l = strlen(lp);
		snprintf(path, sizeof path, "%.2000s%s%.2000s", lp, l && lp[l - 1] == '/' ? "" : "/", name);
		if (access(path, F_OK) == 0)
			return arena_strdup(&p->arena, path);
	}
	/* POV-Ray's own include folder: its system povray.ini puts it on the
	 * library path, so the sample scenes find test.png there */
	snprintf(path, sizeof path, "%s/%.2000s", dir_pov_include_dir(), name);
	if (access(path, F_OK) == 0)
		return arena_strdup(&p->arena, path);
	const char *main_path = p->files[0]->path;
	const char *slash = strrchr(main_path, '/');
	if (slash) {
		snprintf(path, sizeof path, "%.*s/%.2000s", (int)(slash - main_path) > 2000 ? 2000
		         : (int)(slash - main_path), main_path, name);
		if (access(path, F_OK) == 0)
			return arena_strdup(&p->arena, path);
	}
	return NULL;
}

static void *arena_copy(Parse *p, const void *src, size_t n)
{
	return src && n ? arena_dup(&p->arena, src, n) : NULL;
}

static char *find_image(Parse *p, const char *name, FileType type)
{
	char *path = find_image_as(p, name);
	for (size_t i = 0; !path && i < sizeof file_types / sizeof file_types[0]; i++)
		if (file_types[i].type == type && file_types[i].ext && strlen(name) < 2000) {
			char with[2100];
			snprintf(with, sizeof with, "%s.%s", name, file_types[i].ext);
			path = find_image_as(p, with);
		}
	return path;
}

/* The file's pixels, read on first use and kept for the rest of the parse. */
static const ImgImage *load_image(Parse *p, SrcLoc at, const char *name, FileType type)
{
	char *path = find_image(p, name, type == FT_POT ? FT_GIF : type);
	if (!path)
		diag_error(at, "cannot find image file '%s' (searched the working directory, the "
		           "library paths, %s and the scene's folder)", name, dir_pov_include_dir());
	int as = type == FT_PNG ? IMG_PNG : type == FT_PPM || type == FT_PGM ? IMG_PPM
	       : type == FT_GIF ? IMG_IN_GIF : type == FT_POT ? IMG_IN_POT : type == FT_TGA ? IMG_TGA
	       : -1;
	for (CachedImage *c = p->images; c; c = c->next)
		if (strcmp(c->path, path) == 0 && c->type == as)
			return &c->im;
	/* POV-Ray's IFF reader (3.7.0.10) reads on past the last chunk of
	 * every file and fails, so no IFF file is ever read */
	if (type == FT_IFF)
		diag_error(at, "cannot read '%s': POV-Ray 3.7 reads no IFF file (its reader runs past "
		           "the end of every one: \"Unexpected EOF while reading IFF file\")", path);
	ImgImage im;
	char err[1024];
	if (img_load(path, as, &im, err, sizeof err) != 0)
		diag_error(at, "%s", err);
	CachedImage *c = arena_alloc(&p->arena, sizeof *c);
	c->path = path;
	c->type = as;
	c->im = im;
	size_t n = (size_t)im.w * im.h;
	c->im.pix = arena_copy(p, im.pix, n * im.nch * sizeof *im.pix);
	c->im.index = arena_copy(p, im.index, im.index ? n : 0);
	c->im.pal = arena_copy(p, im.pal, im.pal ? 256 * sizeof *im.pal : 0);
	img_image_free(&im);
	c->next = p->images;
	p->images = c;
	return &c->im;
}

/* ---- gamma -------------------------------------------------------------- */

/* A transfer curve: sRGB, a power law with decoding gamma g, or none. */
typedef struct {
	enum { CURVE_NONE, CURVE_SRGB, CURVE_POWER } kind;
	double g;
} Curve;

static double decode(Curve c, double v)
{
	switch (c.kind) {
	case CURVE_SRGB:
		return v <= 0.04045 ? v / 12.92 : pow((v + 0.055) / 1.055, 2.4);
	case CURVE_POWER:
		return v > 0 ? pow(v, c.g) : v;
	default:
		return v;
	}
}

static double encode(Curve c, double v)
{
	switch (c.kind) {
	case CURVE_SRGB:
		return v <= 0.0031308 ? v * 12.92 : 1.055 * pow(v, 1 / 2.4) - 0.055;
	case CURVE_POWER:
		return v > 0 ? pow(v, 1 / c.g) : v;
	default:
		return v;
	}
}

/* How a file's stored values become working-space values: decode with
 * `file`, encode with `work`; `raw` means neither. */
typedef struct {
	bool raw;
	Curve file, work;
} Transcode;

static double transcode(const Transcode *t, double v)
{
	return t->raw ? v : encode(t->work, decode(t->file, v));
}

static Transcode choose_transcode(Parse *p, FileType type, const ImgImage *im, bool have_override,
                                  Curve override)
{
	const Settings *s = &p->scene->settings;
	double version = p->version_seen ? p->lang_version : 3.62;
	bool legacy = !s->assumed_gamma_set && version < 3.7 - 1e-9;
	Curve work = {CURVE_POWER, 1.0};
	if (s->assumed_gamma_set) {
		work.kind = s->assumed_gamma_srgb ? CURVE_SRGB : CURVE_POWER;
		work.g = s->assumed_gamma;
	}
	Transcode t = {false, {CURVE_NONE, 1}, work};
	if (legacy) {
		/* POV-Ray has no working gamma here: a gamma keyword decodes only */
		t.raw = !have_override;
		t.file = override;
		t.work.kind = CURVE_NONE;
		return t;
	}
	if (have_override) {
		t.file = override;
		return t;
	}
	bool v36 = version < 3.7 - 1e-9;
	Curve srgb = {CURVE_SRGB, 2.2};
	switch (type) {
	case FT_PNG:
		if (im->transfer == IMG_TRANSFER_SRGB) {
			t.file = srgb;
		} else if (im->transfer == IMG_TRANSFER_POWER) {
			t.file.kind = CURVE_POWER;
			t.file.g = im->file_gamma;
		} else if (v36) {
			t.raw = true;
		} else {
			t.file = srgb;
		}
		return t;
	case FT_JPEG: case FT_GIF: case FT_TGA: case FT_BMP:
		if (v36)
			t.raw = true;
		else
			t.file = srgb;
		return t;
	case FT_EXR: case FT_HDR:
		t.file.kind = CURVE_NONE;     /* linear, then to the working gamma */
		return t;
	default:                          /* PPM, PGM, TIFF, IFF: as stored */
		t.raw = true;
		return t;
	}
}

/* ---- the pixels the renderer reads ------------------------------------- */

typedef struct {
	double filter[256], transmit[256];
	bool filter_set[256], transmit_set[256];
	bool all_filter_set, all_transmit_set;
	double all_filter, all_transmit;
} Overrides;

static void sample(const ImgImage *im, size_t i, float out[4])
{
	const float *s = im->pix + i * im->nch;
	switch (im->nch) {
	case 1: out[0] = out[1] = out[2] = s[0]; out[3] = 1; break;
	case 2: out[0] = out[1] = out[2] = s[0]; out[3] = s[1]; break;
	case 3: out[0] = s[0]; out[1] = s[1]; out[2] = s[2]; out[3] = 1; break;
	default: out[0] = s[0]; out[1] = s[1]; out[2] = s[2]; out[3] = s[3]; break;
	}
}

static ImagePixels *build_pixels(Parse *p, const ImgImage *im, const Transcode *tc,
                                 const Overrides *ov, bool premultiplied)
{
	ImagePixels *px = arena_alloc(&p->scene->arena, sizeof *px);
	size_t n = (size_t)im->w * im->h;
	px->w = im->w;
	px->h = im->h;
	px->premultiplied = premultiplied;
	px->px = arena_alloc(&p->scene->arena, n * 5 * sizeof *px->px);
	if (im->index) {
		float pal[256][5];
		for (int k = 0; k < 256; k++) {
			pal[k][0] = (float)transcode(tc, im->pal[k][0]);
			pal[k][1] = (float)transcode(tc, im->pal[k][1]);
			pal[k][2] = (float)transcode(tc, im->pal[k][2]);
			pal[k][3] = 0;
			pal[k][4] = 1 - im->pal[k][3];
			if (ov->all_filter_set)
				pal[k][3] = (float)ov->all_filter;
			if (ov->all_transmit_set)
				pal[k][4] = (float)ov->all_transmit;
			if (ov->filter_set[k])
				pal[k][3] = (float)ov->filter[k];
			if (ov->transmit_set[k])
				pal[k][4] = (float)ov->transmit[k];
		}
		for (size_t i = 0; i < n; i++)
			memcpy(px->px + i * 5, pal[im->index[i]], sizeof pal[0]);
		return px;
	}
	/* grey and colour: the curve per distinct 8- or 16-bit value would be
	 * quicker, but an image is converted once per scene */
	for (size_t i = 0; i < n; i++) {
		float s[4];
		sample(im, i, s);
		float *d = px->px + i * 5;
		for (int c = 0; c < 3; c++)
			d[c] = (float)transcode(tc, s[c]);
		d[3] = (float)ov->all_filter;
		d[4] = (float)(1 - s[3] + ov->all_transmit);
	}
	return px;
}

/* ---- the syntax ---------------------------------------------------------- */

/* file_gamma = "gamma" ( float | "srgb" ) ; (after the keyword) */
static Curve parse_gamma(Parse *p, SrcLoc at)
{
	Curve c = {CURVE_SRGB, 2.2};
	if (parse_take_kw(p, KW_SRGB))
		return c;
	double g = expr_float(p);
	if (!(g > 0))
		diag_error(at, "gamma value must be positive");
	c.kind = CURVE_POWER;
	c.g = g;
	return c;
}

/* filter/transmit argument: "all" float | float "," float */
static void parse_palette_amount(Parse *p, const PTok *k, const ImgImage *im, bool is_filter,
                                 Overrides *ov)
{
	if (parse_take_kw(p, KW_ALL)) {
		double v = expr_float(p);
		if (is_filter) {
			ov->all_filter_set = true;
			ov->all_filter = v;
		} else {
			ov->all_transmit_set = true;
			ov->all_transmit = v;
		}
		return;
	}
	const char *what = is_filter ? "filter" : "transmit";
	int reg = (int)(expr_float(p) + 0.01);
	if (!im->index)
		diag_error(k->t.loc, "'%s' with a palette index needs a colour-mapped image "
		           "(a palette PNG, a GIF or a colour-mapped Targa)", what);
	if (reg < 0 || reg >= (im->npal > 0 ? im->npal : 256))
		diag_error(k->t.loc, "%s palette index %d is out of range (the image has %d entries)",
		           what, reg, im->npal);
	parse_optional_comma(p);
	double v = expr_float(p);
	if (is_filter) {
		ov->filter_set[reg] = true;
		ov->filter[reg] = v;
	} else {
		ov->transmit_set[reg] = true;
		ov->transmit[reg] = v;
	}
}

/* image_map = "image_map" "{" image_file { image_map_modifier } "}" ;
 * image_file = [ file_type ] string [ file_gamma ] [ "premultiplied" float ] ;
 * file_type = "gif" | "tga" | "iff" | "ppm" | "pgm" | "png" | "jpeg" | "tiff" | "sys"
 *           | "exr" | "hdr" ;
 * image_map_modifier = map_modifier | "use_color" | "use_colour" | "use_index"
 *                    | ( "filter" | "transmit" ) ( "all" float | float [","] float ) ; */
/* image_file, as image_map, bump_map and image_pattern read it: the file
 * read (once per parse), its type, and the gamma and premultiplied
 * keywords after it. */
/* [ file_type ] string: the file's type (named, or told by the name's
 * extension; with none, the output type, PNG) and its name and place.
 * `pot` is the height field's extra type. */
static FileType file_type_and_name(Parse *p, bool pot, const char **name, SrcLoc *name_at)
{
	FileType type = FT_NONE;
	const PTok *t = tok_peek(p);
	if (pot && t->t.kind == TK_KEYWORD && t->t.code == KW_POT) {
		type = FT_POT;
		tok_next(p);
	} else if (t->t.kind == TK_KEYWORD)
		for (size_t i = 0; i < sizeof file_types / sizeof file_types[0]; i++)
			if (t->t.code == file_types[i].kw) {
				type = file_types[i].type;
				tok_next(p);
				break;
			}
	*name_at = tok_peek(p)->t.loc;
	*name = expr_string(p);
	if (type == FT_NONE) {
		type = type_from_name(*name);
		if (type == FT_NONE) {
			const char *dot = strrchr(*name, '.');
			if (dot && !strchr(dot, '/'))
				diag_error(*name_at, "cannot tell the image file type from the extension of '%s'; "
				           "name it (png, jpeg, tga, ...)", *name);
			type = FT_PNG;
		}
	}
	return type;
}

static const ImgImage *image_file(Parse *p, FileType *type_out, bool *have_gamma, Curve *override,
                                  bool *premultiplied)
{
	const char *name;
	SrcLoc name_at;
	FileType type = file_type_and_name(p, false, &name, &name_at);
	if (type == FT_SYS)              /* as Debian's POV-Ray 3.7 says */
		diag_error(name_at, "this platform has not defined a sys file type");
	if (type == FT_BMP)
		diag_error(name_at, "bmp image files are not supported yet");
	const ImgImage *im = load_image(p, name_at, name, type);
	*have_gamma = *premultiplied = false;
	override->kind = CURVE_NONE;
	override->g = 1;
	if (parse_at_kw(p, KW_GAMMA)) {
		PTok g = tok_next(p);
		*override = parse_gamma(p, g.t.loc);
		*have_gamma = true;
	}
	if (parse_take_kw(p, KW_PREMULTIPLIED))
		*premultiplied = expr_float(p) != 0;
	*type_out = type;
	return im;
}

/* A new map of image im, its size and offset the image's own. */
static ImageMap *new_map(Parse *p, const ImgImage *im)
{
	ImageMap *m = arena_alloc(&p->scene->arena, sizeof *m);
	memset(m, 0, sizeof *m);
	m->width = (float)im->w;
	m->height = (float)im->h;
	return m;
}

/* map_modifier = "once" | "interpolate" float | "map_type" float
 *              | "repeat" vector | "offset" vector ;
 * What image_map, bump_map, image_pattern and material_map all take: true
 * if k was one. Only an image_map checks its interpolate and map_type
 * values (strict); elsewhere POV-Ray takes any, an unknown map_type
 * mapping as planar (see image_map.h for interpolate). */
static bool map_modifier(Parse *p, ImageMap *m, const ImgImage *im, const PTok *k, bool strict)
{
	switch (k->t.code) {
	case KW_ONCE:
		m->once = true;
		return true;
	case KW_INTERPOLATE: {
		int v = (int)expr_float(p);
		if (strict && v != IMAP_BILINEAR && v != IMAP_NORMDIST && v != IMAP_BICUBIC)
			diag_error(k->t.loc, "invalid interpolate value %d (2 bilinear, 3 bicubic, 4 normalised "
			           "distance)", v);
		m->interpolate = v;
		return true;
	}
	case KW_MAP_TYPE: {
		int v = (int)expr_float(p);
		if (strict && v != IMAP_PLANAR && v != IMAP_SPHERICAL && v != IMAP_CYLINDRICAL &&
		    v != IMAP_TORUS)
			diag_error(k->t.loc, "invalid map_type value %d (0 planar, 1 spherical, "
			           "2 cylindrical, 5 torus)", v);
		m->map_type = v;
		return true;
	}
	case KW_REPEAT: {
		double r[2];
		expr_vector_n(p, r, 2);
		if (!(r[0] > 0) || !(r[1] > 0))
			diag_error(k->t.loc, "an image's repeat needs two positive factors, found <%g, %g>",
			           r[0], r[1]);
		m->width = (float)(im->w * r[0]);
		m->height = (float)(im->h * r[1]);
		return true;
	}
	case KW_OFFSET: {
		double o[2];
		expr_vector_n(p, o, 2);
		m->off_u = o[0] * -(double)im->w;
		m->off_v = o[1] * -(double)im->h;
		return true;
	}
	default:
		return false;
	}
}

void parse_image_map(Parse *p, Pigment *pg)
{
	PTok kw = {*p->prev, NULL};
	parse_open_block(p, &kw);
	FileType type;
	bool have_gamma, premultiplied;
	Curve override;
	const ImgImage *im = image_file(p, &type, &have_gamma, &override, &premultiplied);

	ImageMap *m = new_map(p, im);
	Overrides *ov = arena_alloc(&p->arena, sizeof *ov);
	memset(ov, 0, sizeof *ov);
	PTok k;
	while (parse_block_keyword(p, &kw, &k)) {
		if (map_modifier(p, m, im, &k, true))
			continue;
		switch (k.t.code) {
		case KW_USE_COLOR:
		case KW_USE_COLOUR:
		case KW_USE_INDEX:
			break;                   /* they choose for material maps and bumps only */
		case KW_FILTER:
		case KW_TRANSMIT:
			parse_palette_amount(p, &k, im, k.t.code == KW_FILTER, ov);
			break;
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
	Transcode tc = choose_transcode(p, type, im, have_gamma, override);
	m->img = build_pixels(p, im, &tc, ov, premultiplied);
	pg->kind = PAT_IMAGE_MAP;
	pg->image = m;
}

/* ---- bump_map ------------------------------------------------------------ */

/* The pixels a bump map reads: the file's values as stored (POV-Ray
 * applies no gamma to a bump map's image unless `gamma` is given, and
 * then only decodes), an 8-bit grey PNG through POV-Ray's table of greys
 * (see hf_pixel), and the palette indices. */
static ImagePixels *raw_pixels(Parse *p, const ImgImage *im, FileType type, bool decode_it,
                               Curve c)
{
	ImagePixels *px = arena_alloc(&p->scene->arena, sizeof *px);
	memset(px, 0, sizeof *px);
	size_t n = (size_t)im->w * im->h;
	px->w = im->w;
	px->h = im->h;
	px->px = arena_alloc(&p->scene->arena, n * 5 * sizeof *px->px);
	if (im->index)
		px->index = arena_dup(&p->scene->arena, im->index, n);
	px->has_alpha = im->nch == 2 || im->nch == 4;
	bool grey_table = type == FT_PNG && !im->index && im->bits <= 8 && im->nch == 1;
	for (size_t i = 0; i < n; i++) {
		float s[4];
		if (im->index) {
			const float *e = im->pal[im->index[i]];
			s[0] = e[0]; s[1] = e[1]; s[2] = e[2]; s[3] = e[3];
		} else {
			sample(im, i, s);
		}
		float *d = px->px + i * 5;
		for (int k = 0; k < 3; k++) {
			float v = decode_it ? (float)decode(c, s[k]) : s[k];
			if (grey_table)
				v = (float)(unsigned char)((v * 0.297f + v * 0.589f + v * 0.114f) * 255.0f) / 255.0f;
			d[k] = v;
		}
		d[3] = 0;
		d[4] = 1 - s[3];
	}
	return px;
}

/* A map whose values are taken as stored (no gamma unless `gamma` is
 * given): a bump_map's heights (bump != NULL, which takes bump_size) or an
 * image_pattern's values (which takes use_alpha).
 * bump_map = "bump_map" "{" image_file { bump_map_modifier } "}" ;
 * bump_map_modifier = map_modifier | "bump_size" float | "use_color" | "use_colour"
 *                   | "use_index" ;
 * image_pattern = "image_pattern" "{" image_file { map_modifier | "use_color"
 *     | "use_colour" | "use_index" | "use_alpha" } "}" ; */
static ImageMap *raw_map_block(Parse *p, Normal *bump)
{
	PTok kw = {*p->prev, NULL};
	parse_open_block(p, &kw);
	FileType type;
	bool have_gamma, premultiplied;
	Curve c;
	const ImgImage *im = image_file(p, &type, &have_gamma, &c, &premultiplied);
	(void)premultiplied;
	ImageMap *m = new_map(p, im);
	PTok k;
	while (parse_block_keyword(p, &kw, &k)) {
		if (map_modifier(p, m, im, &k, false))
			continue;
		switch (k.t.code) {
		case KW_BUMP_SIZE:
			if (!bump)
				parse_block_error(p, &kw, &k);
			bump->amount = (float)expr_float(p);
			break;
		case KW_USE_COLOR:
		case KW_USE_COLOUR:
			m->use = IMAP_USE_COLOUR;
			break;
		case KW_USE_INDEX:
			m->use = IMAP_USE_INDEX;
			break;
		case KW_USE_ALPHA:
			if (bump)
				parse_block_error(p, &kw, &k);
			m->use = IMAP_USE_ALPHA;
			break;
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
	m->img = raw_pixels(p, im, type, have_gamma, c);
	return m;
}

void parse_bump_map(Parse *p, Normal *n)
{
	n->pat.image = raw_map_block(p, n);
}

/* ---- image_pattern ----------------------------------------------------- */

void parse_image_pattern(Parse *p, Pigment *pg)
{
	pg->image = raw_map_block(p, NULL);
}

/* The image of a material_map (after its "{"), up to its first texture:
 * image_file { "once" | "map_type" float | "interpolate" float }. Its
 * values are taken as stored, as POV-Ray takes them here. */
void parse_material_image(Parse *p, Pigment *pg, const PTok *kw)
{
	FileType type;
	bool have_gamma, premultiplied;
	Curve c;
	const ImgImage *im = image_file(p, &type, &have_gamma, &c, &premultiplied);
	(void)premultiplied;
	ImageMap *m = new_map(p, im);
	for (;;) {
		const PTok *t = tok_peek(p);
		if (t->t.kind != TK_KEYWORD || t->t.code == KW_TEXTURE)
			break;
		PTok k;
		if (!parse_block_keyword(p, kw, &k))
			break;
		if (!map_modifier(p, m, im, &k, false))
			parse_block_error(p, kw, &k);
	}
	m->img = raw_pixels(p, im, type, have_gamma, c);
	pg->image = m;
}

/* ---- height_field ---------------------------------------------------------- */

/* A float into POV-Ray's 16-bit height, the way its conversion behaves on
 * this machine for values out of range (through a 32-bit integer). */
static uint16_t hf_u16(double v)
{
	if (!(v > -2147483648.0 && v < 2147483647.0))
		return 0;
	return (uint16_t)(int32_t)v;
}

/* POV-Ray's grey of a colour in an image container, in float. */
static float image_grey(float r, float g, float b)
{
	return r * 0.297f + g * 0.589f + b * 0.114f;
}

/* The height POV-Ray 3.7 reads from pixel (x, row) of an image file
 * (image_height_at): a palette index times 256; a grey image's value
 * scaled to 16 bits; an 8-bit colour image's red as the high byte and
 * green as the low; a deeper colour image's grey. Each step keeps the
 * float rounding of POV-Ray's containers, which the heights show (an
 * 8-bit grey PNG goes through a table of colours and back to grey, and
 * value 3 comes out as 2). */
static uint16_t hf_pixel(const ImgImage *im, FileType type, int x, int row, bool decode_it,
                         Curve c)
{
	size_t i = (size_t)row * im->w + x;
	if (im->index)
		return (uint16_t)(im->index[i] * 256);
	const float *s = im->pix + i * im->nch;
	if (im->nch <= 2) {
		if (type == FT_PNG && im->bits <= 8 && im->nch == 1) {
			float v = s[0];
			if (decode_it)
				v = (float)decode(c, v);
			unsigned char q = (unsigned char)(image_grey(v, v, v) * 255.0f);
			return hf_u16((float)q / 255.0f * 65535.0f);
		}
		float v = s[0];
		if (decode_it)
			v = (float)decode(c, v);
		else if (im->bits <= 16) {
			float top = im->bits > 8 ? 65535.0f : 255.0f;
			v = (float)lrintf(v * top) / top;
		}
		return hf_u16(v * 65535.0f);
	}
	float r = s[0], g = s[1], b = s[2];
	if (decode_it) {
		r = (float)decode(c, r);
		g = (float)decode(c, g);
		b = (float)decode(c, b);
	}
	if (im->bits > 8)
		return hf_u16((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0f);
	return hf_u16((r * 256.0 + g) * 255.0);
}

/* hf_function = "function" float [","] float "{" ( fn_or | "pigment" pigment_body ) "}" ;
 * POV-Ray samples the function at <column / (w - 1), row / (h - 1), 0>
 * into a 16-bit image (grey for a float, colour for a pigment), whose top
 * row is the field's far edge. */
static uint16_t *hf_function(Parse *p, int *w, int *h)
{
	PTok kw = tok_next(p);                 /* function */
	double fw = expr_float(p);
	parse_optional_comma(p);
	double fh = expr_float(p);
	*w = (int)(fw + 0.5);
	*h = (int)(fh + 0.5);
	if (*w < 0 || *h < 0 || *w > 16384 || *h > 16384)
		diag_error(kw.t.loc, "a height_field function needs a size of 0 to 16384 in each direction, "
		           "found %d, %d", *w, *h);
	if (*w < 2 || *h < 2)
		diag_warning(kw.t.loc, "a height_field of %d x %d points has no cells: it draws nothing",
		             *w, *h);
	const PTok *open = tok_peek(p);
	if (open->t.kind != TK_PUNCT || open->t.code != '{')
		parse_expected(p, open, "'{' after the function's size");
	const Token *after = tok_raw_peek(p);
	const Pigment *pg = NULL;
	const FnProg *fn = NULL;
	if (after->kind == TK_KEYWORD && after->code == KW_PIGMENT) {
		PTok ob = tok_next(p);
		tok_next(p);                       /* pigment */
		Pigment *black = scene_new_pigment(p->scene);
		black->kind = PAT_SOLID;
		pg = parse_pigment(p, black);
		parse_close_block(p, &ob);
	} else {
		fn = fnc_parse_xyz(p, &kw);
	}
	uint16_t *y = arena_alloc(&p->arena, (size_t)*w * *h * sizeof *y);
	/* sampled while parsing: a noise pattern needs its tables now */
	if (p->uses_noise)
		pattern_set_globals(p->scene->settings.noise_generator, p->scene->settings.number_of_waves);
	for (int i = 0; i < *h; i++) {
		double py = (double)i / (*h - 1);
		for (int j = 0; j < *w; j++) {
			double px = (double)j / (*w - 1);
			uint16_t v;
			if (pg) {
				Colour c = pigment_eval(pg, v3(px, py, 0));
				float r = (float)(uint16_t)hf_u16((float)c.r * 65535.0f) / 65535.0f;
				float g = (float)(uint16_t)hf_u16((float)c.g * 65535.0f) / 65535.0f;
				float b = (float)(uint16_t)hf_u16((float)c.b * 65535.0f) / 65535.0f;
				v = hf_u16((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0f);
			} else {
				float q = (float)hf_u16((float)fn_eval3(fn, px, py, 0) * 65535.0f);
				v = hf_u16(q / 65535.0f * 65535.0f);
			}
			y[(size_t)(*h - 1 - i) * *w + j] = v;
		}
	}
	return y;
}

/* height_field = "height_field" "{" ( hf_function | image_file | hf_pot ) { "water_level" float
 *     | "smooth" } object_modifiers "}" ;
 * hf_pot = "pot" string [ file_gamma ] [ "premultiplied" float ] ;
 * (object_modifiers here also take "hierarchy" [ float ]) */
Object *parse_height_field(Parse *p, const PTok *kw)
{
	int w, h;
	uint16_t *y;
	if (parse_at_kw(p, KW_FUNCTION)) {
		y = hf_function(p, &w, &h);
	} else {
		const char *name;
		SrcLoc name_at;
		FileType type = file_type_and_name(p, true, &name, &name_at);
		if (type == FT_SYS)
			diag_error(name_at, "this platform has not defined a sys file type");
		if (type == FT_IFF)
			diag_error(name_at, "an iff file cannot be a height_field (POV-Ray: \"File type not "
			           "supported here\")");
		/* snell reads bmp through OpenImageIO, which expands its palette */
		if (type == FT_BMP)
			diag_error(name_at, "a height_field from a bmp file is not supported yet");
		const ImgImage *im = load_image(p, name_at, name, type);
		Curve c = {CURVE_NONE, 1};
		bool have_gamma = false;
		if (parse_at_kw(p, KW_GAMMA)) {
			PTok g = tok_next(p);
			c = parse_gamma(p, g.t.loc);
			have_gamma = true;
		}
		if (parse_take_kw(p, KW_PREMULTIPLIED))
			expr_float(p);
		w = im->w;
		h = im->h;
		if (w < 2 || h < 2)
			diag_warning(name_at, "'%s' is %d x %d pixels: a height_field of it has no cells and "
			             "draws nothing", name, w, h);
		y = arena_alloc(&p->arena, (size_t)w * h * sizeof *y);
		for (int z = 0; z < h; z++)
			for (int x = 0; x < w; x++)
				y[(size_t)z * w + x] = hf_pixel(im, type, x, h - 1 - z, have_gamma, c);
	}
	double water = 0;
	bool smooth = false;
	for (;;) {
		if (parse_take_kw(p, KW_WATER_LEVEL)) {
			water = expr_float(p);
			if (p->version_seen && p->lang_version < 2.0)
				water /= 256.0;
		} else if (parse_take_kw(p, KW_SMOOTH)) {
			smooth = true;
		} else {
			break;
		}
	}
	(void)kw;
	return hfield_new(p->scene, w, h, y, water, smooth);
}
