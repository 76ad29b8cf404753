/* parse_media.c: `media { }` -> a Media, for interiors and the atmosphere.
 *
 * The items are POV-Ray's Parse_Media (parstxtr.cpp), in any order,
 * starting from a declared media when the block opens with its identifier,
 * else from 3.7's defaults (method 3, one interval, 10 samples; before
 * #version 3.5 method 1, 10 intervals, 1 sample). A density is a pigment
 * (its pattern, colour_map, warps and transforms); several multiply, and a
 * transform in the media moves every density given so far. What POV-Ray
 * derives when the scene is read (the extinction, the variance thresholds
 * of the confidence test) is done here, so the tracer gets final values.
 */
#include "lang/parse_api.h"
#include "base/chi2.h"

#include <math.h>
#include <string.h>

static bool is_zero(RGB c) { return c.r == 0 && c.g == 0 && c.b == 0; }

/* What POV-Ray's Media::PostProcess derives. */
static void media_finish(Parse *p, Media *m)
{
	m->extinction = rgb_add(m->absorption, rgb_scale(m->scattering, m->sc_ext));
	m->use_emission = !is_zero(m->emission);
	m->use_scattering = !is_zero(m->scattering);
	m->use_extinction = !is_zero(m->absorption) || m->use_scattering;
	double *th = arena_alloc(&p->scene->arena, (size_t)m->max_samples * sizeof *th);
	if (m->max_samples > 1) {
		double t = chi2_upper_inverse(m->max_samples - 1, m->confidence);
		t = t > 0 ? m->variance / t : m->variance * 1e-10;
		for (int i = 0; i < m->max_samples; i++)
			th[i] = t * chi2_upper_inverse(i + 1, m->confidence);
	} else {
		th[0] = 0;
	}
	m->threshold = th;
}

static void add_density(Parse *p, Media *m, const Pigment *d)
{
	const Pigment **nd = arena_alloc(&p->scene->arena, (size_t)(m->ndensity + 1) * sizeof *nd);
	/* POV-Ray keeps the newest first; the product does not care */
	if (m->ndensity)
		memcpy(nd, m->density, (size_t)m->ndensity * sizeof *nd);
	nd[m->ndensity++] = d;
	m->density = nd;
}

/* media = "media" "{" [ IDENT ] { media_item } "}" ;
 * media_item = "method" float | "intervals" float | "samples" float [ "," float ]
 *     | "jitter" float | "aa_threshold" float | "aa_level" float | "confidence" float
 *     | "variance" float | "ratio" float | "absorption" colour | "emission" colour
 *     | "scattering" "{" float [","] colour [ "eccentricity" float ] [ "extinction" float ] "}"
 *     | "density" pigment_body | "collect" [ float ] | transform_item ; */
const Media *parse_media(Parse *p)
{
	PTok kw = {*p->prev, NULL};
	parse_open_block(p, &kw);
	Media *m = arena_alloc(&p->scene->arena, sizeof *m);
	memset(m, 0, sizeof *m);
	Value *v = parse_leading_ident(p, VAL_MEDIA, "a media identifier or media item");
	if (v) {
		*m = *(const Media *)v->ptr;
	} else {
		bool v35 = p->lang_version >= 3.5 - 1e-9;
		m->method = v35 ? 3 : 1;
		m->intervals = v35 ? 1 : 10;
		m->min_samples = m->max_samples = v35 ? 10 : 1;
		m->aa_threshold = 0.1;
		m->aa_level = 3;
		m->confidence = 0.9;
		m->variance = 1.0 / 128;
		m->ratio = 0.9;
		m->type = SCATTER_ISOTROPIC;
		m->sc_ext = 1;
	}
	for (;;) {
		Transform xf;
		SrcLoc at = tok_peek(p)->t.loc;
		if (parse_transform_item(p, &xf)) {
			const Media *t = media_transformed(p->scene, m, &xf);
			if (t != m)
				*m = *t;
			continue;
		}
		PTok k;
		if (!parse_block_keyword(p, &kw, &k))
			break;
		at = k.t.loc;
		switch (k.t.code) {
		case KW_METHOD: {
			SrcLoc vat = tok_peek(p)->t.loc;
			m->method = (int)expr_float(p);
			if (m->method < 1 || m->method > 3)
				diag_error(vat, "media method must be 1, 2 or 3");
			break;
		}
		case KW_INTERVALS: {
			SrcLoc vat = tok_peek(p)->t.loc;
			m->intervals = (int)expr_float(p);
			if (m->intervals < 1)
				diag_error(vat, "media needs at least one interval");
			break;
		}
		case KW_SAMPLES: {
			SrcLoc vat = tok_peek(p)->t.loc;
			m->min_samples = (int)expr_float(p);
			m->max_samples = m->min_samples;
			if (parse_take_punct(p, ',') || parse_at_float(p))
				m->max_samples = (int)expr_float(p);
			if (m->min_samples < 1)
				diag_error(vat, "media needs at least one sample per interval");
			if (m->max_samples < m->min_samples)
				diag_error(vat, "the maximum number of media samples is below the minimum");
			break;
		}
		case KW_JITTER: m->jitter = expr_float(p); break;
		case KW_COLLECT: m->ignore_photons = parse_at_float(p) && !(expr_float(p) > 0); break;
		case KW_AA_THRESHOLD:
			m->aa_threshold = expr_float(p);
			if (m->aa_threshold <= 0)
				diag_error(at, "aa_threshold in media must be greater than zero");
			break;
		case KW_AA_LEVEL:
			m->aa_level = (int)expr_float(p);
			if (m->aa_level < 1)
				diag_error(at, "aa_level in media must be at least 1");
			break;
		case KW_CONFIDENCE:
			m->confidence = expr_float(p);
			if (m->confidence < 0 || m->confidence >= 1)
				diag_error(at, "media confidence must be at least 0 and below 1");
			break;
		case KW_VARIANCE: m->variance = expr_float(p); break;
		case KW_RATIO: m->ratio = expr_float(p); break;
		case KW_ABSORPTION: m->absorption = parse_rgb(p); break;
		case KW_EMISSION: m->emission = parse_rgb(p); break;
		case KW_SCATTERING: {
			parse_open_block(p, &k);
			SrcLoc tat = tok_peek(p)->t.loc;
			int type = (int)expr_float(p);
			if (type < 1 || type > 5)
				diag_warning(tat, "unknown scattering type %d (isotropic used)", type);
			m->type = type >= 1 && type <= 5 ? (ScatterType)type : SCATTER_ISOTROPIC;
			parse_optional_comma(p);
			m->scattering = parse_rgb(p);
			PTok s;
			while (parse_block_keyword(p, &k, &s)) {
				if (s.t.code == KW_ECCENTRICITY) {
					if (m->type != SCATTER_HENYEY_GREENSTEIN)
						diag_error(s.t.loc, "eccentricity needs scattering type 5 (Henyey-Greenstein)");
					m->eccentricity = expr_float(p);
				} else if (s.t.code == KW_EXTINCTION) {
					m->sc_ext = expr_float(p);
				} else {
					parse_block_error(p, &k, &s);
				}
			}
			parse_close_block(p, &k);
			break;
		}
		case KW_DENSITY: {
			/* POV-Ray's density starts black, not from #default */
			Pigment *black = scene_new_pigment(p->scene);
			black->kind = PAT_SOLID;
			const Pigment *d = parse_pigment(p, black);
			parse_refuse_uv(d, NULL, k.t.loc, "a density");
			add_density(p, m, d);
			break;
		}
		default:
			parse_block_error(p, &kw, &k);
		}
	}
	parse_close_block(p, &kw);
	media_finish(p, m);
	return m;
}

/* Media that absorbs, emits and scatters nothing changes no ray: it is
 * dropped, so that the scene pays nothing for it. */
static bool media_does_nothing(const Media *m)
{
	return !m->use_extinction && !m->use_emission && !m->use_scattering;
}

void parse_add_media(Parse *p, const Media *m)
{
	if (media_does_nothing(m))
		return;
	Scene *sc = p->scene;
	const Media **nm = arena_alloc(&sc->arena, (size_t)(sc->nmedia + 1) * sizeof *nm);
	if (sc->nmedia)
		memcpy(nm, sc->media, (size_t)sc->nmedia * sizeof *nm);
	nm[sc->nmedia++] = m;
	sc->media = nm;
}

void parse_interior_add_media(Parse *p, Interior *in, const Media *m)
{
	if (media_does_nothing(m))
		return;
	const Media **nm = arena_alloc(&p->scene->arena, (size_t)(in->nmedia + 1) * sizeof *nm);
	if (in->nmedia)
		memcpy(nm, in->media, (size_t)in->nmedia * sizeof *nm);
	nm[in->nmedia++] = m;
	in->media = nm;
}
