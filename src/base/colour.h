/* colour.h: POV-Ray's five-channel colours and three-channel light values.
 *
 * A pigment colour carries red, green, blue, filter and transmit; light,
 * ambient and reflection values are plain RGB. Values are never clipped
 * while tracing: only the image writer clamps.
 */
#ifndef SNELL_COLOUR_H
#define SNELL_COLOUR_H

typedef struct { double r, g, b; } RGB;
typedef struct { double r, g, b, f, t; } Colour;

static inline RGB rgb(double r, double g, double b) { RGB c = {r, g, b}; return c; }
static inline RGB rgb_add(RGB a, RGB b) { return rgb(a.r + b.r, a.g + b.g, a.b + b.b); }
static inline RGB rgb_mul(RGB a, RGB b) { return rgb(a.r * b.r, a.g * b.g, a.b * b.b); }
static inline RGB rgb_scale(RGB a, double s) { return rgb(a.r * s, a.g * s, a.b * s); }

/* A colour a call has just returned, read again one channel at a time.
 * The callee writes it as five 8-byte stores; a copy made with 16-byte
 * loads (as GCC copies structs) waits until those stores have left the
 * store buffer, where single loads are forwarded from it at once (the
 * noise scene: docs/performance.md, run 11e). The volatile reads keep
 * them single. */
static inline Colour colour_reread(const Colour *c)
{
	const volatile Colour *v = c;
	return (Colour){v->r, v->g, v->b, v->f, v->t};
}
static inline RGB rgb_of(Colour c) { return rgb(c.r, c.g, c.b); }
/* POV-Ray's intensity weights, also used by .gray */
static inline double rgb_grey(RGB c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }
static inline double rgb_max(RGB c)
{
	double m = c.r > c.g ? c.r : c.g;
	return m > c.b ? m : c.b;
}

#endif
