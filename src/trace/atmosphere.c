/* atmosphere.c: the sky and fog, as POV-Ray 3.7's ComputeSky and
 * ComputeFog define them (pov-semantics §5.3, §5.4).
 *
 * The sky is a stack of layers seen in the ray's direction: sky_sphere
 * pigments from the last written to the first, then the background as one
 * more uniform layer, each adding its colour times its opacity through the
 * filter of the layers above. Fog is an attenuation along the ray: each fog
 * lets exp(-depth/distance) through (ground fog scales depth by the mean
 * density over the ray's height range), never less than its transmit, and
 * adds its own colour for the rest. The fogs of a scene multiply their
 * attenuations and add their colours, so their order does not matter.
 * A rainbow is a colour_map looked up by the angle between the ray and
 * the antisolar direction, faded towards the ends of its arc and blended
 * over the colour behind by how far that is; overlapping rainbows are
 * averaged.
 */
#include "trace/atmosphere.h"
#include "appearance/pigment.h"
#include "appearance/noise.h"

#include <math.h>

static double opacity(Colour c)
{
	return 1 - c.f - c.t;
}

Colour atmo_sky(const Scene *s, Vec3 d, bool alpha_bg, bool legacy)
{
	const SkySphere *sky = s->sky_sphere;
	Colour bg = s->settings.background;
	/* the direction goes back through the sky's transform as a point, so a
	 * translate moves the sky, as in POV-Ray */
	Vec3 p = d;
	if (sky && sky->have_xf)
		p = mat_point(&sky->xf.inv, d);
	if (legacy) {
		if (alpha_bg)
			return (Colour){0, 0, 0, 0, 1};
		if (!sky)
			return bg;
		double r = 0, g = 0, b = 0, trans = 1;
		Colour fc = {1, 1, 1, 1, 1};
		for (int i = sky->npigments - 1; i >= 0; i--) {
			Colour c = pigment_eval(sky->pigments[i], p);
			double att = trans * opacity(c);
			r += c.r * att;
			g += c.g * att;
			b += c.b * att;
			fc.r *= c.r; fc.g *= c.g; fc.b *= c.b; fc.f *= c.f; fc.t *= c.t;
			trans = fabs(fc.f) + fabs(fc.t);
		}
		r *= sky->emission.r;
		g *= sky->emission.g;
		b *= sky->emission.b;
		return (Colour){r + bg.r * (fc.r * fc.f + fc.t), g + bg.g * (fc.g * fc.f + fc.t),
		                b + bg.b * (fc.b * fc.f + fc.t), bg.f * fc.f, bg.t * fc.t};
	}
	double r = 0, g = 0, b = 0;
	RGB fil = rgb(1, 1, 1);
	for (int i = sky ? sky->npigments - 1 : -1; i >= 0; i--) {
		Colour c = pigment_eval(sky->pigments[i], p);
		double att = opacity(c);
		r += c.r * att * fil.r * sky->emission.r;
		g += c.g * att * fil.g * sky->emission.g;
		b += c.b * att * fil.b * sky->emission.b;
		fil = rgb(fil.r * (c.r * c.f + c.t), fil.g * (c.g * c.f + c.t), fil.b * (c.b * c.f + c.t));
	}
	if (!alpha_bg)
		bg.f = bg.t = 0;
	double att = opacity(bg);
	r += bg.r * att * fil.r;
	g += bg.g * att * fil.g;
	b += bg.b * att * fil.b;
	fil = rgb(fil.r * (bg.r * bg.f + bg.t), fil.g * (bg.g * bg.f + bg.t), fil.b * (bg.b * bg.f + bg.t));
	double t = fabs(rgb_grey(fil));
	return (Colour){r, g, b, 0, t < 1 ? t : 1};
}

/* Turbulence thins the fog: the span is shortened by up to turb_depth
 * times the turbulence at its middle, the less the thicker the span. */
static double fog_turbulent_depth(const Fog *f, const Ray *r, double depth, int generator)
{
	Vec3 m = v3add(r->o, v3scale(r->d, depth / 2));
	m = v3(m.x * f->turb.x, m.y * f->turb.y, m.z * f->turb.z);
	double k = exp(-depth / f->distance);
	double t = noise_turb(m, f->octaves, f->omega, f->lambda, generator) * f->turb_depth;
	return depth * (1 - k * (t < 1 ? t : 1));
}

/* The share of light a fog lets through over `depth` along r. */
static double fog_through(const Fog *f, const Ray *r, double depth, int generator)
{
	if (f->type != FOG_GROUND)
		return exp(-(f->turbulent ? fog_turbulent_depth(f, r, depth, generator) : depth) / f->distance);
	double y1 = v3dot(r->o, f->up);
	double y2 = v3dot(v3add(r->o, v3scale(r->d, depth)), f->up);
	double a = (y1 - f->offset) / f->alt, b = (y2 - f->offset) / f->alt;
	/* mean density over [a, b]: 1 below 0, 1/(1+h^2) above, whose integral
	 * is atan */
	double density;
	if (a <= 0)
		density = b <= 0 ? 1 : (atan(b) - a) / (b - a);
	else if (b <= 0)
		density = (atan(a) - b) / (a - b);
	else if (fabs(a - b) > 1e-10)
		density = (atan(a) - atan(b)) / (a - b);
	else
		density = 1 / (a * a + 1);
	if (f->turbulent)
		depth = fog_turbulent_depth(f, r, depth, generator);
	return exp(-depth * density / f->distance);
}

Colour atmo_fog(const Scene *s, const Ray *r, double depth, Colour col)
{
	RGB keep = rgb(1, 1, 1), add = rgb(0, 0, 0);
	for (int i = 0; i < s->nfogs; i++) {
		const Fog *f = &s->fogs[i];
		if (fabs(f->distance) <= 1e-10)
			continue;
		double att = fog_through(f, r, depth, s->settings.noise_generator);
		const Colour fc = f->colour;
		if (att < fc.t)
			att = fc.t;
		keep.r *= att * ((1 - fc.f) + fc.f * fc.r);
		keep.g *= att * ((1 - fc.f) + fc.f * fc.g);
		keep.b *= att * ((1 - fc.f) + fc.f * fc.b);
		add.r += (1 - att) * fc.r;
		add.g += (1 - att) * fc.g;
		add.b += (1 - att) * fc.b;
	}
	col.r = add.r + keep.r * col.r;
	col.g = add.g + keep.g * col.g;
	col.b = add.b + keep.b * col.b;
	col.t *= rgb_grey(keep);
	return col;
}

Colour atmo_rainbow(const Scene *s, const Ray *r, double depth, Colour col,
                    double (*u)(int k, void *user), void *user, int *nout)
{
	double cr = 0, cg = 0, cb = 0, cf = 1, ct = 1;
	int n = 0;
	for (int i = 0; i < s->nrainbows; i++) {
		const Rainbow *rb = &s->rainbows[i];
		if (!rb->pigment || rb->distance == 0 || rb->width == 0)
			continue;
		/* the angle about the antisolar direction, from up */
		double x = v3dot(r->d, rb->right), y = v3dot(r->d, rb->up);
		double l = x * x + y * y;
		if (l > 0)
			y /= sqrt(l);
		double angle = fabs(acos(y < -1 ? -1 : y > 1 ? 1 : y));
		if (angle > rb->arc_angle)
			continue;
		double d = v3dot(r->d, rb->antisolar);
		if (d < 0)
			continue;
		double index = (acos(d > 1 ? 1 : d) - rb->angle) / rb->width;
		if (rb->jitter > 0)
			index += (2 * u(i, user) - 1) * rb->jitter;
		if (!(index >= 0 && index <= 1 - 1e-10))
			continue;
		Colour c = pigment_eval(rb->pigment, v3(index, 0, 0));
		double fade = 0;
		if (rb->falloff_width > 0 && angle > rb->falloff_angle) {
			fade = (angle - rb->falloff_angle) / rb->falloff_width;
			fade = (3 - 2 * fade) * fade * fade;
		}
		/* how much of what is behind shows, never less than the map's
		 * transmit (nor than the fade towards the arc's ends) */
		double k = exp(-depth / rb->distance);
		double kmin = fade * (1 - c.t) + c.t;
		if (k < kmin)
			k = kmin;
		double ki = 1 - k, f = c.f * ki;
		cr += k * col.r * ((1 - f) + f * c.r) + ki * c.r;
		cg += k * col.g * ((1 - f) + f * c.g) + ki * c.g;
		cb += k * col.b * ((1 - f) + f * c.b) + ki * c.b;
		cf *= k * c.f;
		ct *= k * c.t;
		n++;
	}
	*nout = n;
	if (n > 0) {
		col.r = cr / n;
		col.g = cg / n;
		col.b = cb / n;
		col.f *= cf;
		col.t *= ct;
	}
	return col;
}
