/* parse_photons.c: the three `photons { }` blocks of POV-Ray 3.7.
 *
 * In global_settings the block switches photon mapping on and fills
 * Settings.photons; each block starts again from POV-Ray's defaults, as
 * its parser resets them at the keyword. In an object it sets the photon
 * flags (target, refraction, reflection, pass_through, collect), in a
 * light_source which of refraction and reflection its photons follow.
 * Refraction and reflection are three-state (on, off, unset), because an
 * object's "on" and a light's "on" each switch a path on unless the other
 * says "off". POV-Ray's rule that a pass_through target cannot refract is
 * applied where it does it, with its warnings.
 *
 * save_file and load_file name one file, relative to the working folder
 * as POV-Ray's fopen takes it (no library path search, like #fopen's
 * write); the later of the two wins, with POV-Ray's warnings. A file to
 * load is read and checked here, so that a missing or broken one is an
 * error at its name; the tracer then builds its maps from those bytes
 * and shoots nothing. The layout is POV-Ray 3.7's own (photon_file_check
 * says what it is), so either program reads the other's files.
 */
#include "lang/parse_api.h"
#include "base/file.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bool ph_bool(Parse *p)
{
	return expr_to_int(expr_float(p)) != 0;
}

/* POV-Ray's CheckPassThru: pass_through and refraction exclude each other
 * on a target; `which` is the flag just set. */
static void check_pass_through(unsigned char *fl, int which, SrcLoc at)
{
	if (!(*fl & PH_PASSTHRU) || !(*fl & PH_TARGET) || (*fl & PH_RFR_OFF))
		return;
	bool drop_refraction = which == PH_PASSTHRU || (which == PH_TARGET && !(*fl & PH_RFR_ON));
	if (drop_refraction) {
		diag_warning(at, "cannot use pass_through with refraction and target: turning off refraction");
		*fl = (unsigned char)((*fl | PH_RFR_OFF) & ~PH_RFR_ON);
	} else {
		diag_warning(at, "cannot use pass_through with refraction and target: turning off pass_through");
		*fl = (unsigned char)(*fl & ~PH_PASSTHRU);
	}
}

static void set_tristate(unsigned char *fl, bool on, int on_bit, int off_bit)
{
	if (on)
		*fl = (unsigned char)((*fl | on_bit) & ~off_bit);
	else
		*fl = (unsigned char)((*fl | off_bit) & ~on_bit);
}

/* A photon file, as POV-Ray 3.7 writes it on a little-endian machine
 * with 4-byte ints: the surface map's count, its photons, the media map's
 * count, its photons. A photon is 20 bytes: its position as three floats,
 * the colour as RGBE, the kd-tree axis (0..2), the direction's two signed
 * angle bytes and a byte of padding. The maps are stored in the order of
 * their balanced kd-trees. Bytes after the media map are ignored, as
 * POV-Ray does. */
#define PHOTON_FILE_BYTES 20

static uint32_t le32(const unsigned char *b)
{
	return (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
}

/* Whether the map of the file at `at` with its count there is whole and
 * sane; *next gets the offset after it. */
static const char *photon_map_check(const unsigned char *b, size_t len, size_t at, size_t *next)
{
	if (len - at < 4)
		return "it ends before a map's photon count";
	uint32_t n = le32(b + at);
	if (n > INT32_MAX || (len - at - 4) / PHOTON_FILE_BYTES < n)
		return "it ends inside a map (the count says more photons than the file holds)";
	at += 4;
	for (uint32_t i = 0; i < n; i++, at += PHOTON_FILE_BYTES) {
		if (b[at + 16] > 2)
			return "a photon's kd-tree axis is not 0, 1 or 2";
		for (int k = 0; k < 3; k++) {
			uint32_t u = le32(b + at + 4 * k);
			float f;
			memcpy(&f, &u, sizeof f);
			if (!isfinite(f))
				return "a photon's position is not a finite number";
		}
	}
	*next = at;
	return NULL;
}

/* The photon file `name` (given at `at`), read whole into the scene's
 * arena and checked. */
static void load_photon_file(Parse *p, PhotonSettings *s, SrcLoc at)
{
	size_t len;
	unsigned char *buf = (unsigned char *)file_read_all(s->file, &len);
	if (!buf)
		diag_error(at, "cannot load the photon map '%s': %s", s->file, file_error(errno));
	size_t media_at = 0, end = 0;
	const char *why = photon_map_check(buf, len, 0, &media_at);
	if (!why)
		why = photon_map_check(buf, len, media_at, &end);
	if (why) {
		free(buf);
		diag_error(at, "'%s' is not a photon map: %s", s->file, why);
	}
	s->loaded = arena_dup(&p->scene->arena, buf, len ? len : 1);
	s->loaded_len = len;
	free(buf);
}

/* photons = "photons" "{" { photons_item } "}" ;
 * photons_item = "spacing" float | "count" float | "gather" float "," float
 *     | "jitter" float | "max_trace_level" float | "adc_bailout" float
 *     | "autostop" float | "expand_thresholds" float "," float
 *     | "radius" [ float ] [ "," [ float ] ] [ "," [ float ] ] [ "," [ float ] ]
 *     | "media" float [ "," ] [ float ]
 *     | "save_file" string_expr | "load_file" string_expr ; */
void parse_photons(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	PhotonSettings *s = &p->scene->settings.photons;
	/* POV-Ray resets everything at the keyword but the media map's radius */
	double media_radius = s->media_radius, media_mult = s->media_radius_mult;
	if (!s->media_radius_mult) {
		media_radius = -1;
		media_mult = 1;
	}
	*s = (PhotonSettings){
		.media_spacing_factor = 1, .media_radius = media_radius, .media_radius_mult = media_mult,
		.spacing = 1, .gather_min = 20, .gather_max = 100, .jitter = 0.4,
		.max_trace_level = -1, .adc_bailout = -1, .autostop = 0.5,
		.expand_tolerance = 0.2, .expand_min = 35, .radius = -1, .radius_mult = 1};
	PTok k;
	SrcLoc gather_at = kw->t.loc;
	while (parse_block_keyword(p, kw, &k)) {
		SrcLoc at = tok_peek(p)->t.loc;
		switch (k.t.code) {
		case KW_SPACING: s->spacing = expr_float(p); break;
		case KW_COUNT: s->count = expr_to_int(expr_float(p)); break;
		case KW_GATHER:
			gather_at = at;
			s->gather_min = expr_to_int(expr_float(p));
			parse_optional_comma(p);
			s->gather_max = expr_to_int(expr_float(p));
			break;
		case KW_JITTER: s->jitter = expr_float(p); break;
		case KW_MAX_TRACE_LEVEL: s->max_trace_level = expr_to_int(expr_float(p)); break;
		case KW_ADC_BAILOUT: s->adc_bailout = expr_float(p); break;
		case KW_AUTOSTOP: s->autostop = expr_float(p); break;
		case KW_EXPAND_THRESHOLDS: {
			double tol = expr_float(p);
			parse_optional_comma(p);
			SrcLoc mat = tok_peek(p)->t.loc;
			int min = expr_to_int(expr_float(p));
			if (tol < 0) {
				diag_warning(at, "the first parameter of expand_thresholds must be at least 0: "
				             "setting it to 0");
				tol = 0;
			}
			if (min < 0) {
				diag_warning(mat, "the second parameter of expand_thresholds must be at least 0: "
				             "setting it to 0");
				min = 0;
			}
			s->expand_tolerance = tol;
			s->expand_min = min;
			break;
		}
		case KW_RADIUS: {
			/* surface radius and multiplier, then the media map's pair */
			double v[4] = {-1, 1, -1, 1};
			for (int i = 0; i < 4; i++) {
				if (i > 0 && !parse_take_punct(p, ','))
					break;
				if (parse_at_float(p))
					v[i] = expr_float(p);
			}
			s->radius = v[0];
			s->radius_mult = v[1];
			s->media_radius = v[2];
			s->media_radius_mult = v[3];
			break;
		}
		case KW_MEDIA: {
			int steps = expr_to_int(expr_float(p));
			if (steps < 0)
				diag_error(at, "max media steps must be non-negative");
			s->max_media_steps = steps;
			parse_optional_comma(p);
			if (parse_at_float(p)) {
				SrcLoc fat = tok_peek(p)->t.loc;
				s->media_spacing_factor = expr_float(p);
				if (!(s->media_spacing_factor > 0))
					diag_error(fat, "media spacing factor must be greater than zero");
			}
			break;
		}
		case KW_SAVE_FILE:
		case KW_LOAD_FILE: {
			bool load = k.t.code == KW_LOAD_FILE;
			if (s->file && s->load == load)
				diag_warning(k.t.loc, "a photon map file was already given: using the new name");
			else if (s->file)
				diag_warning(k.t.loc, "cannot both load and save the photon map: now %s it",
				             load ? "loading" : "saving");
			s->file = arena_strdup(&p->scene->arena, expr_string(p));
			s->load = load;
			s->file_at = at;
			break;
		}
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
	/* gather 0 (no photons gathered) is POV-Ray's way to switch them off */
	s->enabled = s->gather_max > 0;
	if (s->enabled) {
		if (s->gather_min < 0)
			diag_error(gather_at, "the minimum gather count cannot be negative");
		if (s->gather_min > s->gather_max)
			diag_error(gather_at, "the minimum gather count must be less than the maximum");
	}
	/* POV-Ray loads the map only where it would have shot one */
	if (s->enabled && s->file && s->load && p->opt->quality >= 9)
		load_photon_file(p, s, s->file_at);
}

/* object_photons = "photons" "{" { object_photons_item } "}" ;
 * object_photons_item = "target" [ float ] | "refraction" float | "reflection" float
 *     | "pass_through" [ float ] | "collect" [ float ] ; */
void parse_object_photons(Parse *p, Object *o, const PTok *kw)
{
	parse_open_block(p, kw);
	PTok k;
	while (parse_block_keyword(p, kw, &k)) {
		switch (k.t.code) {
		case KW_TARGET:
			o->ph_density = parse_at_float(p) ? (float)expr_float(p) : 1.0f;
			if (o->ph_density > 0) {
				o->ph_flags |= PH_TARGET;
				check_pass_through(&o->ph_flags, PH_TARGET, k.t.loc);
			} else {
				o->ph_flags &= (unsigned char)~PH_TARGET;
			}
			break;
		case KW_REFRACTION: {
			bool on = ph_bool(p);
			set_tristate(&o->ph_flags, on, PH_RFR_ON, PH_RFR_OFF);
			if (on)
				check_pass_through(&o->ph_flags, PH_RFR_ON, k.t.loc);
			break;
		}
		case KW_REFLECTION: set_tristate(&o->ph_flags, ph_bool(p), PH_RFL_ON, PH_RFL_OFF); break;
		case KW_PASS_THROUGH:
			if (!parse_at_float(p) || ph_bool(p)) {
				o->ph_flags |= PH_PASSTHRU;
				check_pass_through(&o->ph_flags, PH_PASSTHRU, k.t.loc);
			} else {
				o->ph_flags &= (unsigned char)~PH_PASSTHRU;
			}
			break;
		case KW_COLLECT: {
			bool collect = !parse_at_float(p) || expr_float(p) > 0;
			if (collect)
				o->ph_flags &= (unsigned char)~PH_IGNORE;
			else
				o->ph_flags |= PH_IGNORE;
			break;
		}
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
}

/* light_photons = "photons" "{" { light_photons_item } "}" ;
 * light_photons_item = "refraction" float | "reflection" float | "area_light" ; */
void parse_light_photons(Parse *p, Light *l, const PTok *kw)
{
	parse_open_block(p, kw);
	PTok k;
	while (parse_block_keyword(p, kw, &k)) {
		switch (k.t.code) {
		case KW_REFRACTION: set_tristate(&l->ph_flags, ph_bool(p), PH_RFR_ON, PH_RFR_OFF); break;
		case KW_REFLECTION: set_tristate(&l->ph_flags, ph_bool(p), PH_RFL_ON, PH_RFL_OFF); break;
		case KW_AREA_LIGHT: l->ph_area_light = true; break;
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
}
