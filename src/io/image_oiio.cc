/* image_oiio.cc: image files through OpenImageIO, behind image_bridge.h.
 *
 * Built as the shared module snell-oiio.so, which image.c opens when a
 * picture is to be written or read (Debian's OpenImageIO loads some 260
 * shared libraries, ~0.4 s, which snell must not pay before it starts).
 * The module encodes into memory and reads files; putting the bytes on disk
 * atomically is image.c's job, so a writer that does not report a failed
 * write (OIIO's PNG and TGA writers do not) cannot leave a bad file.
 *
 * snell decides every stored value itself: integer formats are quantised
 * here with POV-Ray's rule and handed to OpenImageIO as ready-made
 * uint8/uint16 samples, so nothing depends on the library's own
 * conversion, dithering or alpha handling; float formats get the floats as
 * they are. The one exception is binary PPM, a header line and raw
 * samples, which OpenImageIO 2.4 gets wrong at 16 bits both ways: its
 * writer scrambles them and its reader turns 65535 into 65534, so 16-bit
 * PPM is written and any P6 file read here directly.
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

/* OpenImageIO's format names, indexed by ImgType. */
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

/* 16-bit binary PPM (P6, big-endian samples), written here: OpenImageIO
 * 2.4's PNM writer turns a uint16 image into uint8 before writing it with
 * a 65535 header, whatever it is given (8 bits it writes correctly). */
void encode_ppm16(std::vector<unsigned char> &bytes, int w, int h, int nch, const float *pix)
{
	char head[64];
	int k = snprintf(head, sizeof head, "P6\n%d %d\n65535\n", w, h);
	size_t n = (size_t)w * h;
	bytes.reserve((size_t)k + n * 6);
	bytes.assign(head, head + k);
	for (size_t i = 0; i < n; i++)
		for (int c = 0; c < 3; c++) {
			unsigned q = quantise(pix[i * nch + c], 65535);
			bytes.push_back((unsigned char)(q >> 8));
			bytes.push_back((unsigned char)(q & 0xff));
		}
}

int encode(ImgType type, int bits, int w, int h, int nch, const float *pix, double gamma,
           ImgSink sink, void *ctx, char *why, size_t whylen)
{
	bool integer = type == IMG_PNG || type == IMG_PPM || type == IMG_TGA;
	/* PPM and Radiance HDR store RGB only; TGA has no 16-bit samples. */
	int och = type == IMG_HDR || type == IMG_PPM ? 3 : nch;
	if (type == IMG_TGA)
		bits = 8;
	if (!integer)
		bits = 32;
	if (type == IMG_PPM && bits == 16) {
		std::vector<unsigned char> bytes;
		encode_ppm16(bytes, w, h, nch, pix);
		return sink(ctx, bytes.data(), bytes.size());
	}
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
	if (type == IMG_PNG) {
		/* POV-Ray tags sRGB output with sRGB and gAMA 1/2.2 chunks and a
		 * power curve with gAMA alone; OIIO's PNG writer does the same from
		 * these colour-space names (adding, for sRGB, the sRGB primaries
		 * in a cHRM chunk). */
		if (gamma <= 0.0) {
			spec.attribute("oiio:ColorSpace", "sRGB");
		} else if (gamma == 1.0) {
			spec.attribute("oiio:ColorSpace", "linear");
		} else {
			spec.attribute("oiio:ColorSpace", "GammaCorrected");
			spec.attribute("oiio:Gamma", (float)gamma);
		}
	}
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

/* One header field of a PNM file: skips white space and # comments. */
bool pnm_field(FILE *f, unsigned &v)
{
	int c = getc(f);
	for (;;) {
		while (c == ' ' || c == '\t' || c == '\n' || c == '\r')
			c = getc(f);
		if (c != '#')
			break;
		while (c != '\n' && c != EOF)
			c = getc(f);
	}
	if (c < '0' || c > '9')
		return false;
	v = 0;
	while (c >= '0' && c <= '9') {
		if (v > 100000000)
			return false;
		v = v * 10 + (unsigned)(c - '0');
		c = getc(f);
	}
	/* exactly one white-space byte separates the header from the samples */
	return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* Binary PPM, read directly. Returns nullptr with `why` set, or with `why`
 * empty when the file is not a P6 file at all. */
float *read_ppm(const char *path, int *w, int *h, int *nch, std::string &why)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return nullptr;
	unsigned W, H, max;
	float *buf = nullptr;
	if (getc(f) != 'P' || getc(f) != '6') {
		fclose(f);
		return nullptr;
	}
	if (!pnm_field(f, W) || !pnm_field(f, H) || !pnm_field(f, max) || W == 0 || H == 0 ||
	    max == 0 || max > 65535 || (size_t)W * H > ((size_t)1 << 28)) {
		why = "bad PPM header";
		fclose(f);
		return nullptr;
	}
	size_t n = (size_t)W * H * 3, bytes = max > 255 ? 2 : 1;
	std::vector<unsigned char> raw;
	try {
		raw.resize(n * bytes);
	} catch (...) {
		fclose(f);
		throw;
	}
	if (fread(raw.data(), 1, raw.size(), f) != raw.size())
		why = "PPM file is truncated";
	else if (!(buf = (float *)malloc(n * sizeof(float))))
		why = "out of memory";
	else
		for (size_t i = 0; i < n; i++) {
			unsigned q = bytes == 2 ? (raw[2 * i] << 8 | raw[2 * i + 1]) : raw[i];
			buf[i] = (float)q / (float)max;
		}
	fclose(f);
	*w = (int)W;
	*h = (int)H;
	*nch = 3;
	return buf;
}

float *read(const char *path, int *w, int *h, int *nch, char *err, size_t errlen)
{
	std::string why;
	float *ppm = read_ppm(path, w, h, nch, why);
	if (ppm)
		return ppm;
	if (!why.empty()) {
		set_err(err, errlen, std::string("cannot read '") + path + "': " + why);
		return nullptr;
	}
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
