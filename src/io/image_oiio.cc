/* image_oiio.cc: image files through OpenImageIO, behind image_bridge.h.
 *
 * Built as the shared module snell-oiio.so, which image.c opens when a
 * file of a type it does not handle itself is to be written or read
 * (TGA, OpenEXR, Radiance HDR out; JPEG, TIFF, TGA, GIF, OpenEXR, HDR, IFF
 * and the rest in). PNG and PPM never come here: Debian's OpenImageIO
 * loads some 260 shared libraries, ~0.4 s, which a PNG render must not
 * pay. The module encodes into memory and reads files; putting the bytes
 * on disk atomically is image.c's job, so a writer that does not report a
 * failed write (OIIO's TGA writer does not) cannot leave a bad file.
 *
 * snell decides every stored value itself: integer formats are quantised
 * here with POV-Ray's rule and handed to OpenImageIO as ready-made
 * uint8 samples, so nothing depends on the library's own conversion,
 * dithering or alpha handling; float formats get the floats as they are.
 *
 * This is the only C++ file in snell; nothing C++ crosses the interface.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

extern "C" {
#include "io/image_bridge.h"
}

using namespace OIIO;

namespace {

/* OpenImageIO's format names, indexed by ImgType (PNG and PPM are
 * image.c's own). */
const char *const oiio_format[] = {"png", "pnm", "targa", "openexr", "hdr"};

void set_err(char *err, size_t errlen, const std::string &msg)
{
	if (err && errlen)
		snprintf(err, errlen, "%s", msg.c_str());
}

/* The header's rule, q = floor(clamp(v,0,1)*max + 0.5); NaN counts as 0 so
 * a stray bad sample cannot turn into garbage. */
unsigned quantise(float v, unsigned max)
{
	double x = v;
	if (!(x > 0.0))
		return 0;
	if (x > 1.0)
		x = 1.0;
	return (unsigned)std::floor(x * max + 0.5);
}

/* Encode w*h pixels of `och` samples of type `fmt` into `bytes` through
 * OIIO's in-memory output. */
bool oiio_encode(std::vector<unsigned char> &bytes, ImgType type, const ImageSpec &spec,
                 const void *samples, std::string &why)
{
	auto out = ImageOutput::create(oiio_format[type]);
	if (!out) {
		why = std::string("OpenImageIO has no writer for ") + oiio_format[type] + ": " +
		      OIIO::geterror();
		return false;
	}
	ImageSpec s = spec;
	Filesystem::IOVecOutput memory(bytes);
	Filesystem::IOProxy *proxy = &memory;
	s.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy);
	/* with an I/O proxy the name is only shown in OIIO's messages */
	if (!out->open("snell-image", s)) {
		why = out->geterror();
		return false;
	}
	bool ok = out->write_image(s.format, samples);
	if (!ok)
		why = out->geterror();
	if (!out->close() && ok) {
		why = out->geterror();
		ok = false;
	}
	return ok;
}

int encode(ImgType type, int bits, int w, int h, int nch, const float *pix, double gamma,
           ImgSink sink, void *ctx, char *why, size_t whylen)
{
	bool integer = type == IMG_TGA;
	/* Radiance HDR stores RGB only; TGA has no 16-bit samples. */
	int och = type == IMG_HDR ? 3 : nch;
	if (type == IMG_TGA)
		bits = 8;
	if (!integer)
		bits = 32;
	TypeDesc fmt = bits == 16 ? TypeDesc::UINT16 : bits == 8 ? TypeDesc::UINT8 : TypeDesc::FLOAT;
	ImageSpec spec(w, h, och, fmt);
	if (och == 4)
		spec.alpha_channel = 3;
	if (integer) {
		/* Our alpha is never premultiplied; keep OIIO from "un-premultiplying" it. */
		spec.attribute("oiio:UnassociatedAlpha", 1);
		spec.attribute("oiio:BitsPerSample", bits);
	}
	if (type != IMG_TGA)   /* TGA's software field wants a version number after the name */
		spec.attribute("Software", "snell " PACKAGE_VERSION);
	(void)gamma;                   /* a PNG tag; PNG is image_png.c's */
	if (type == IMG_EXR)
		spec.attribute("compression", "zip");

	size_t n = (size_t)w * h, ns = n * och;
	std::vector<unsigned char> q8;
	std::vector<unsigned short> q16;
	std::vector<float> rgb;
	const void *samples = pix;
	if (bits == 8) {
		q8.resize(ns);
		for (size_t i = 0; i < n; i++)
			for (int c = 0; c < och; c++)
				q8[i * och + c] = (unsigned char)quantise(pix[i * nch + c], 255);
		samples = q8.data();
	} else if (bits == 16) {
		q16.resize(ns);
		for (size_t i = 0; i < n; i++)
			for (int c = 0; c < och; c++)
				q16[i * och + c] = (unsigned short)quantise(pix[i * nch + c], 65535);
		samples = q16.data();
	} else if (och != nch) {
		rgb.resize(ns);
		for (size_t i = 0; i < n; i++)
			for (int c = 0; c < och; c++)
				rgb[i * och + c] = pix[i * nch + c];
		samples = rgb.data();
	}

	std::vector<unsigned char> bytes;
	std::string reason;
	if (!oiio_encode(bytes, type, spec, samples, reason)) {
		set_err(why, whylen, reason);
		return IMG_FAILED;
	}
	/* the samples are no longer needed while the file is written */
	std::vector<unsigned char>().swap(q8);
	std::vector<unsigned short>().swap(q16);
	std::vector<float>().swap(rgb);
	return sink(ctx, bytes.data(), bytes.size());
}

int encode_entry(ImgType type, int bits, int w, int h, int nch, const float *pix,
                 double gamma, ImgSink sink, void *ctx, char *why, size_t whylen)
{
	try {
		return encode(type, bits, w, h, nch, pix, gamma, sink, ctx, why, whylen);
	} catch (const std::bad_alloc &) {
		return IMG_OUT_OF_MEMORY;
	} catch (const std::exception &e) {
		set_err(why, whylen, e.what());
		return IMG_FAILED;
	}
}

float *read(const char *path, int *w, int *h, int *nch, char *err, size_t errlen)
{
	ImageSpec config;
	/* Return the samples as stored: no premultiplication by alpha. */
	config.attribute("oiio:UnassociatedAlpha", 1);
	auto in = ImageInput::open(path, &config);
	if (!in) {
		set_err(err, errlen, std::string("cannot read '") + path + "': " + OIIO::geterror());
		return nullptr;
	}
	const ImageSpec &spec = in->spec();
	size_t n = (size_t)spec.width * spec.height * spec.nchannels;
	float *buf = (float *)malloc(n * sizeof(float));
	if (!buf) {
		set_err(err, errlen, std::string("cannot read '") + path + "': out of memory");
		return nullptr;
	}
	if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, buf)) {
		set_err(err, errlen, std::string("cannot read '") + path + "': " + in->geterror());
		free(buf);
		return nullptr;
	}
	*w = spec.width;
	*h = spec.height;
	*nch = spec.nchannels;
	in->close();
	return buf;
}

float *read_entry(const char *path, int *w, int *h, int *nch, char *err, size_t errlen)
{
	try {
		return read(path, w, h, nch, err, errlen);
	} catch (const std::bad_alloc &) {
		set_err(err, errlen, std::string("cannot read '") + path + "': out of memory");
	} catch (const std::exception &e) {
		set_err(err, errlen, std::string("cannot read '") + path + "': " + e.what());
	}
	return nullptr;
}

const ImgBridge bridge = {IMG_BRIDGE_VERSION, encode_entry, read_entry};

} // namespace

/* The module's one exported name (the rest is hidden: -fvisibility=hidden). */
extern "C" __attribute__((visibility("default"))) const ImgBridge *snell_oiio_bridge(void)
{
	return &bridge;
}
