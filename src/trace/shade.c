/* shade.c: the lighting formulas of POV-Ray 3.7 (pov-semantics §2-§3).
 *
 * These are POV-Ray's own models, not physically based ones: Lambert
 * diffuse with a brilliance exponent, Phong about the mirror direction,
 * Blinn specular about the half vector, an empirical curve for metallic
 * tinting, and reflectivity blended between a minimum and a maximum either
 * by (1 - cos)^falloff or by the exact unpolarised Fresnel equation. The
 * only deliberate departures are guards against NaN: cosines are clamped to
 * [-1, 1] before acos and square roots never see a negative argument.
 */
#include <math.h>
#include "trace/shade.h"
#include "appearance/noise.h"

#define EPSILON 1e-10
#define HALF_PI 1.57079632679489661923
#define TWO_PI 6.28318530717958647692

static double clamp1(double c)
{
	return c > 1 ? 1 : c < -1 ? -1 : c;
}

void shade_light_geometry(const Light *l, Vec3 p, Vec3 offset, Vec3 *dir, double *depth)
{
	Vec3 centre = v3add(l->location, offset);
	Vec3 d = v3sub(centre, p);
	double len = v3len(d);
	d = len > 0 ? v3scale(d, 1.0 / len) : v3(0, 1, 0);
	if (l->parallel) {
		/* parallel rays: every point sees the light along the same line and
		 * the shadow ray ends at the plane through the light */
		bool area = l->n1 > 0 && (l->n1 > 1 || l->n2 > 1);
		Vec3 s = area ? v3norm(v3sub(centre, l->point_at))
		              : v3neg(v3norm(v3sub(l->point_at, l->location)));
		len *= v3dot(s, d);
		d = s;
	}
	*dir = d;
	*depth = len;
}

static double smooth(double lo, double hi, double p)
{
	if (p < lo)
		return 0;
	if (p >= hi)
		return 1;
	double q = (p - lo) / (hi - lo);
	return (3 - 2 * q) * q * q;
}

double shade_light_attenuation(const Light *l, Vec3 p, Vec3 dir, double depth)
{
	double att = 1;
	if (l->spotlight) {
		Vec3 s = v3norm(v3sub(l->point_at, l->location));
		double c = -v3dot(dir, s);
		if (c > 0) {
			att = l->tightness != 0 ? pow(c, l->tightness) : 1;
			if (c < l->radius_cos)
				att *= smooth(l->falloff_cos, l->radius_cos, c);
		} else {
			att = 0;
		}
	} else if (l->cylinder) {
		/* lit inside a tube about the axis through the light (not behind
		 * it): full within radius, fading to nothing at falloff */
		Vec3 s = v3norm(v3sub(l->point_at, l->location));
		Vec3 v = v3sub(p, l->location);
		double k = v3dot(v, s);
		double len = k > 0 ? v3len(v3madd(v, s, -k)) : 0;
		if (k > 0 && len < l->cyl_falloff) {
			double d = 1 - len / l->cyl_falloff;
			att = pow(d, l->tightness);
			if (l->cyl_radius > 0 && len > l->cyl_radius)
				att *= smooth(0, 1 - l->cyl_radius / l->cyl_falloff, d);
		} else {
			att = 0;
		}
	}
	if (l->fade_power > 0 && fabs(l->fade_distance) > EPSILON)
		att *= 2.0 / (1.0 + pow(depth / l->fade_distance, l->fade_power));
	return att;
}

LightRay shade_light_ray(const Light *l, Vec3 p, Vec3 offset)
{
	LightRay r;
	shade_light_geometry(l, p, offset, &r.dir, &r.depth);
	r.colour = rgb_scale(l->colour, shade_light_attenuation(l, p, r.dir, r.depth));
	return r;
}

RGB shade_diffuse(const Finish *f, Vec3 N, Vec3 L, RGB pig, RGB light, double att, bool back)
{
	double k = back ? f->diffuse_back : f->diffuse;
	if (k <= 0)
		return rgb(0, 0, 0);
	double c = fabs(v3dot(N, L));
	double i = f->brilliance != 1 ? pow(c, f->brilliance) : c;
	return rgb_scale(rgb_mul(pig, light), i * k * att);
}

double shade_irid_thickness(const Finish *f, Vec3 p, int generator)
{
	double d = f->irid_thickness;
	if (f->irid_turb != 0) {
		/* fixed octaves 5, omega 0.5, lambda 2; the noise in [0,1] becomes a
		 * factor of 1 +- irid_turb */
		double n = 2 * noise_turb(p, 5, 0.5, 2.0, generator) - 1;
		d *= 1 + n * f->irid_turb;
	}
	return d;
}

RGB shade_irid(const Finish *f, double thickness, RGB wavelength, Vec3 L, Vec3 D, Vec3 N)
{
	double phase = TWO_PI * thickness * (fabs(v3dot(N, L)) + fabs(v3dot(N, D)));
	return rgb(1 + f->irid * cos(phase / wavelength.r), 1 + f->irid * cos(phase / wavelength.g),
	           1 + f->irid * cos(phase / wavelength.b));
}

double shade_metallic_curve(double c)
{
	double x = fabs(acos(clamp1(c))) / HALF_PI;
	double F = 0.014567225 / ((x - 1.12) * (x - 1.12)) - 0.011612903;
	return F < 0 ? 0 : F > 1 ? 1 : F;
}

RGB shade_metallic_tint(double m, Vec3 N, Vec3 L, RGB pig, RGB light)
{
	double k = m * (1 - shade_metallic_curve(v3dot(N, L)));
	return rgb(light.r * (1 + k * (pig.r - 1)), light.g * (1 + k * (pig.g - 1)),
	           light.b * (1 + k * (pig.b - 1)));
}

bool shade_finish_reflects(const Finish *f)
{
	return f->refl_min.r != 0 || f->refl_min.g != 0 || f->refl_min.b != 0 ||
	       f->refl_max.r != 0 || f->refl_max.g != 0 || f->refl_max.b != 0;
}

static RGB blend(RGB mx, RGB mn, double q)
{
	return rgb(q * mx.r + (1 - q) * mn.r, q * mx.g + (1 - q) * mn.g, q * mx.b + (1 - q) * mn.b);
}

/* Exact unpolarised Fresnel reflectance, POV-Ray's form with n the ratio
 * n_t/n_i; 1 when no transmitted wave exists. */
static double fresnel_exact(double c, double n)
{
	double s = n * n + c * c - 1;
	if (!(s > 0))
		return 1;
	double g = sqrt(s);
	double a = (g - c) / (g + c);
	double num = c * (g + c) - 1, den = c * (g - c) + 1;
	double F = 0.5 * a * a * (1 + (num * num) / (den * den));
	return F < 0 ? 0 : F > 1 ? 1 : F;
}

/* Schlick's approximation with the transmitted angle when leaving a denser
 * medium, so that it agrees with the exact form at total reflection. */
static double fresnel_schlick(double c, double n)
{
	double r0 = (n - 1) / (n + 1);
	r0 *= r0;
	if (n < 1) {
		double s2 = (1 - c * c) / (n * n);
		if (s2 >= 1)
			return 1;
		c = sqrt(1 - s2);
	}
	double m = 1 - c;
	return r0 + (1 - r0) * m * m * m * m * m;
}

RGB shade_reflectivity(const Finish *f, double cos_i, double rel_ior, bool schlick,
                       double *weight)
{
	if (!f->refl_fresnel) {
		double wmax = rgb_max(f->refl_max), wmin = rgb_max(f->refl_min);
		*weight *= wmax > wmin ? wmax : wmin;
		double m = 1 - clamp1(cos_i);
		double q = fabs(f->refl_falloff - 1) > EPSILON ? pow(m, f->refl_falloff) : m;
		if (fabs(q) < EPSILON)
			return f->refl_min;
		if (fabs(q - 1) < EPSILON)
			return f->refl_max;
		return blend(f->refl_max, f->refl_min, q);
	}
	double c = clamp1(cos_i);
	double F = schlick ? fresnel_schlick(c, rel_ior) : fresnel_exact(c, rel_ior);
	RGB r = blend(f->refl_max, f->refl_min, F);
	*weight *= rgb_max(r);
	return r;
}
