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
static inline RGB rgb_of(Colour c) { return rgb(c.r, c.g, c.b); }
/* POV-Ray's intensity weights, also used by .gray */
static inline double rgb_grey(RGB c) { return 0.297 * c.r + 0.589 * c.g + 0.114 * c.b; }
static inline double rgb_max(RGB c)
{
	double m = c.r > c.g ? c.r : c.g;
	return m > c.b ? m : c.b;
}

#endif
