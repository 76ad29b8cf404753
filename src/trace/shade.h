/* shade.h: POV-Ray 3.7's local lighting formulas, free of ray tracing.
 * trace.c decides which terms are live and feeds them; everything here is
 * a pure function of its arguments (pov-semantics §2, §3). */
#ifndef SNELL_SHADE_H
#define SNELL_SHADE_H

#include <math.h>
#include <stdbool.h>
#include "geometry/scene.h"

/* Direction to the light from p (unit), the shadow-ray length and the
 * light's colour after spotlight and distance attenuation. `offset` moves
 * the emitting point (area-light samples); pass <0,0,0> for the centre. */
typedef struct { Vec3 dir; double depth; RGB colour; } LightRay;
LightRay shade_light_ray(const Light *l, Vec3 p, Vec3 offset);
/* The same at the light's centre, with the common case inline: a point
 * light without spotlight, cylinder or fade is its direction, distance and
 * colour (the same values shade_light_ray gives, without the calls and the
 * structs through memory that a hit's every light paid). */
static inline LightRay shade_light_ray_centre(const Light *l, Vec3 p)
{
	if (!l->parallel && !l->spotlight && !l->cylinder &&
	    !(l->fade_power > 0 && fabs(l->fade_distance) > 1e-10)) {
		LightRay r;
		Vec3 d = v3sub(v3add(l->location, v3(0, 0, 0)), p);
		double len = v3len(d);
		r.dir = len > 0 ? v3scale(d, 1.0 / len) : v3(0, 1, 0);
		r.depth = len;
		r.colour = l->colour;
		return r;
	}
	return shade_light_ray(l, p, v3(0, 0, 0));
}
/* The spotlight, cylinder and distance attenuation alone, for the unit
 * direction dir toward the light and the distance depth (POV-Ray's
 * Attenuate_Light: a cylinder light's depends on p only). */
double shade_light_attenuation(const Light *l, Vec3 p, Vec3 dir, double depth);
/* Only the geometry (for area-light samples): dir and depth. */
void shade_light_geometry(const Light *l, Vec3 p, Vec3 offset, Vec3 *dir, double *depth);

/* The terms of §3.2 for one light. N faces the viewer, D is the incoming
 * direction, L the unit direction to the light, att the layer opacity. */
RGB shade_diffuse(const Finish *f, Vec3 N, Vec3 L, RGB pig, RGB light, double att, bool back);
/* phong and specular are inline: out of line, their five structs went
 * through memory at every call (shade_specular was 5% of noise.pov's time). */
RGB shade_metallic_tint(double m, Vec3 N, Vec3 L, RGB pig, RGB light);

/* c^e (c > 0) for the highlight exponents (phong_size, 1/roughness),
 * which are mostly whole numbers: those by repeated squaring (a few
 * multiplications instead of pow's log and exp, within a few ulps of it),
 * others by pow. Past e (1 - c) = 40 the result is below exp(-40) (c^e <=
 * exp(-e (1 - c)), as ln c <= c - 1) and is 0: nothing against any colour
 * it is added to; a glass's roughness 0.003 skips pow for most of its hits
 * so. */
static inline double shade_pow_exponent(double c, double e)
{
	if (e * (1 - c) > 40)
		return 0;
	if (e >= 1 && e <= 1024 && e == (double)(int)e) {
		unsigned n = (unsigned)e;
		double r = 1, x = c;
		for (;;) {
			if (n & 1)
				r *= x;
			n >>= 1;
			if (!n)
				return r;
			x *= x;
		}
	}
	return pow(c, e);
}

/* The same from c2 = c^2: (c^2)^(e/2) for an even whole e, with the bound
 * (c^e <= exp(-(e/2) (1 - c^2))) taken on c^2; any other e takes the
 * square root and the above. */
static inline double shade_pow_exponent_sq(double c2, double e)
{
	double h = 0.5 * e;
	if (h * (1 - c2) > 40)
		return 0;
	if (h >= 1 && h <= 512 && h == (double)(int)h)
		return shade_pow_exponent(c2, h);
	return shade_pow_exponent(sqrt(c2), e);
}

/* Phong about the mirror direction R: (R.L)^phong_size, the exponent's
 * cut-off below 0.0008 as POV-Ray's (for phong_size >= 60). */
static inline RGB shade_phong(const Finish *f, Vec3 D, Vec3 N, Vec3 L, RGB pig, RGB light)
{
	Vec3 R = v3madd(D, N, -2 * v3dot(D, N));
	double c = v3dot(R, L);
	if (!(c > 0))
		return rgb(0, 0, 0);
	double i = (f->phong_size < 60 || c > 0.0008) ? f->phong * shade_pow_exponent(c, f->phong_size) : 0;
	RGB col = f->metallic > 0 ? shade_metallic_tint(f->metallic, N, L, pig, light) : light;
	return rgb_scale(col, i);
}

/* Blinn about the half vector H = L - D: c = H.N / |H| raised to
 * 1/roughness, taken as c^2 = (H.N)^2 / H.H: no square root on the chain. */
static inline RGB shade_specular(const Finish *f, Vec3 D, Vec3 N, Vec3 L, RGB pig, RGB light)
{
	Vec3 H = v3sub(L, D);
	double hh = v3dot(H, H), hn = v3dot(H, N);
	if (!(hh > 0) || !(hn > 0))
		return rgb(0, 0, 0);
	double i = f->specular * shade_pow_exponent_sq(hn * hn / hh, f->roughness_exp);
	RGB col = f->metallic > 0 ? shade_metallic_tint(f->metallic, N, L, pig, light) : light;
	return rgb_scale(col, i);
}

/* Iridescence (ComputeIridColour): the film thickness at world point p
 * (thickness, varied by irid turbulence), and the factor per channel that
 * a light's terms, or a reflected colour, are multiplied by, for light
 * direction L, incoming direction D and normal N. */
double shade_irid_thickness(const Finish *f, Vec3 p, int generator);
RGB shade_irid(const Finish *f, double thickness, RGB wavelength, Vec3 L, Vec3 D, Vec3 N);

/* POV-Ray's empirical metallic Fresnel curve for a cosine c. */
double shade_metallic_curve(double c);

/* Reflectivity of a finish (§3.4) at incidence cosine cos_i. rel_ior is
 * POV-Ray's ratio for the Fresnel form (ignored otherwise). *weight is
 * multiplied by the reflected ray's share. schlick selects the snell-only
 * approximation instead of the exact unpolarised Fresnel equation. */
RGB shade_reflectivity(const Finish *f, double cos_i, double rel_ior, bool schlick,
                       double *weight);

/* Does the finish reflect at all (min or max nonzero)? */
bool shade_finish_reflects(const Finish *f);

#endif
