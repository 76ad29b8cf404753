/* parse_radiosity.c: `radiosity { }` in global_settings and in objects.
 *
 * The global block fills Settings.radiosity with POV-Ray 3.7's items and
 * range checks (Parse_Global_Settings, parse.cpp); the checks that need
 * the whole scene (pretrace_end against pretrace_start, minimum_reuse
 * against maximum_reuse) run once the scene is read, in
 * parse_radiosity_finish. In an object the block carries `importance`.
 * `load_file` and `save_file` are POV-Ray 3.5's: 3.7 takes the radiosity
 * cache file from the command line (+RF, +RFI, +RFO) and ignores them here
 * with a warning, and so does snell.
 */
#include "lang/parse_api.h"

#include <math.h>

static bool rad_bool(Parse *p)
{
	return expr_to_int(expr_float(p)) != 0;
}

static double positive(Parse *p, const char *what)
{
	SrcLoc at = tok_peek(p)->t.loc;
	double v = expr_float(p);
	if (v <= 0)
		diag_error(at, "radiosity %s must be a positive number", what);
	return v;
}

static double unit_range(Parse *p, const char *what)
{
	SrcLoc at = tok_peek(p)->t.loc;
	double v = expr_float(p);
	if (v <= 0 || v > 1)
		diag_error(at, "radiosity %s must be greater than 0 and no higher than 1", what);
	return v;
}

/* radiosity = "radiosity" "{" { radiosity_item } "}" ;
 * radiosity_item = "count" float [ "," float ] | "error_bound" float
 *     | "gray_threshold" float | "low_error_factor" float
 *     | "minimum_reuse" float | "maximum_reuse" float
 *     | "nearest_count" float [ "," float ] | "pretrace_start" float
 *     | "pretrace_end" float | "recursion_limit" float | "adc_bailout" float
 *     | "brightness" float | "always_sample" float | "max_sample" float
 *     | "load_file" string_expr | "save_file" string_expr ;
 * (`normal`, `media` and `subsurface` take a float too; they are named in
 * the grammar by the rules of normals, media and subsurface.) */
void parse_radiosity(Parse *p, const PTok *kw)
{
	parse_open_block(p, kw);
	RadiositySettings *r = &p->scene->settings.radiosity;
	r->enabled = true;
	PTok k;
	while (parse_block_keyword(p, kw, &k)) {
		SrcLoc at = tok_peek(p)->t.loc;
		switch (k.t.code) {
		case KW_ALWAYS_SAMPLE: r->always_sample = rad_bool(p); break;
		case KW_PRETRACE_START: r->pretrace_start = unit_range(p, "pretrace start"); break;
		case KW_PRETRACE_END: r->pretrace_end = unit_range(p, "pretrace end"); break;
		case KW_BRIGHTNESS: r->brightness = positive(p, "brightness"); break;
		case KW_COUNT: {
			int n = expr_to_int(expr_float(p));
			if (n <= 0)
				diag_error(at, "radiosity count must be a positive number");
			r->count = n;
			r->directions = n > 1600 ? n : 1600;
			parse_optional_comma(p);
			if (parse_at_float(p)) {
				SrcLoc dat = tok_peek(p)->t.loc;
				int d = expr_to_int(expr_float(p));
				if (d < n)
					diag_error(dat, "radiosity count can not be more than the direction pool size "
					           "(count's second value)");
				/* below 1600 POV-Ray draws from its legacy table of directions */
				if (d < 1600)
					diag_error(dat, "a radiosity direction pool smaller than 1600 (POV-Ray's "
					           "legacy direction table) is not supported yet");
				r->directions = d;
			}
			break;
		}
		case KW_ERROR_BOUND: r->error_bound = positive(p, "error bound"); break;
		case KW_GRAY_THRESHOLD: {
			double v = expr_float(p);
			if (v < 0 || v > 1)
				diag_error(at, "radiosity gray threshold must be from 0.0 to 1.0");
			r->gray_threshold = v;
			break;
		}
		case KW_LOW_ERROR_FACTOR: r->low_error_factor = positive(p, "low error factor"); break;
		case KW_MAXIMUM_REUSE:
			p->rad_max_reuse_set = true;
			r->maximum_reuse = positive(p, "maximum reuse");
			break;
		case KW_MINIMUM_REUSE: {
			p->rad_min_reuse_set = true;
			double v = expr_float(p);
			if (v < 0)
				diag_error(at, "radiosity minimum reuse can not be a negative number");
			r->minimum_reuse = v;
			break;
		}
		case KW_NEAREST_COUNT: {
			int n = expr_to_int(expr_float(p));
			if (n < 1 || n > 20)
				diag_error(at, "radiosity nearest count must be a value from 1 to 20");
			r->nearest_count = n;
			parse_optional_comma(p);
			r->nearest_count_apt = 0;
			if (parse_at_float(p)) {
				SrcLoc aat = tok_peek(p)->t.loc;
				int a = expr_to_int(expr_float(p));
				if (a < 0 || a >= n)
					diag_error(aat, "radiosity nearest count for adaptive pretrace must be "
					           "non-negative and smaller than general nearest count");
				r->nearest_count_apt = a;
			}
			break;
		}
		case KW_RECURSION_LIMIT: {
			int n = expr_to_int(expr_float(p));
			if (n < 1 || n > 20)
				diag_error(at, "radiosity recursion limit must be in the range 1 to 20");
			r->recursion_limit = n;
			break;
		}
		case KW_MAX_SAMPLE: r->max_sample = expr_float(p); break;
		case KW_ADC_BAILOUT: {
			double v = expr_float(p);
			if (v <= 0)
				diag_error(at, "ADC bailout must be a positive number");
			r->adc_bailout = v;
			break;
		}
		case KW_NORMAL: r->normal = rad_bool(p); break;
		case KW_MEDIA: r->media = rad_bool(p); break;
		case KW_SUBSURFACE: r->subsurface = rad_bool(p); break;
		case KW_LOAD_FILE:
		case KW_SAVE_FILE:
			/* POV-Ray 3.7's PossibleError: the string is read and dropped */
			diag_warning(k.t.loc, "in POV-Ray 3.7 the radiosity %s is given on the command line "
			             "(%s); this one is ignored", k.t.code == KW_LOAD_FILE ? "file to load" :
			             "file to save", k.t.code == KW_LOAD_FILE ? "+RFI" : "+RFO");
			(void)expr_string(p);
			break;
		default:
			parse_block_error(p, kw, &k);
		}
	}
	parse_close_block(p, kw);
}

/* object_radiosity = "radiosity" "{" { "importance" float } "}" ; */
void parse_object_radiosity(Parse *p, Object *o, const PTok *kw)
{
	parse_open_block(p, kw);
	PTok k;
	while (parse_block_keyword(p, kw, &k)) {
		if (k.t.code != KW_IMPORTANCE)
			parse_block_error(p, kw, &k);
		SrcLoc at = tok_peek(p)->t.loc;
		double v = expr_float(p);
		if (v <= 0 || v > 1)
			diag_error(at, "radiosity importance must be greater than 0.0 and at most 1.0");
		o->rad_importance = (float)v;
	}
	parse_close_block(p, kw);
}

/* POV-Ray's checks at the end of the scene (Parse_Frame's end). */
void parse_radiosity_finish(Parse *p, SrcLoc at)
{
	RadiositySettings *r = &p->scene->settings.radiosity;
	if (r->pretrace_end > r->pretrace_start)
		diag_error(at, "radiosity pretrace end must be smaller than or equal to pretrace start");
	if (r->minimum_reuse > r->maximum_reuse * 0.5) {
		if (!p->rad_min_reuse_set) {
			r->minimum_reuse = r->maximum_reuse * 0.5;
			diag_warning(at, "radiosity maximum_reuse should be significantly larger than "
			             "minimum_reuse; decreasing minimum_reuse to %f instead of the default",
			             r->minimum_reuse);
		} else if (!p->rad_max_reuse_set) {
			r->maximum_reuse = r->minimum_reuse * 2;
			diag_warning(at, "radiosity maximum_reuse should be significantly larger than "
			             "minimum_reuse; increasing maximum_reuse to %f instead of the default",
			             r->maximum_reuse);
		} else if (r->minimum_reuse >= r->maximum_reuse) {
			diag_error(at, "radiosity maximum_reuse must be larger than minimum_reuse");
		} else {
			diag_warning(at, "radiosity maximum_reuse should be significantly larger than "
			             "minimum_reuse");
		}
	}
}
