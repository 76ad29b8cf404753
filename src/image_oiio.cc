/* image_oiio.cc: reading image files through OpenImageIO, behind
 * image.h's C API. snell-compare and the tests read pictures with it;
 * snell itself only writes (image.c) and so never loads OpenImageIO, whose
 * shared libraries take about a second to load.
 *
 * Samples come back as floats exactly as stored: integer formats scaled to
 * 0..1, no colour conversion and no premultiplication by alpha. Binary PPM
 * is read directly, because OpenImageIO 2.4 reads a 16-bit 65535 back as
 * 65534.
 *
 * This is the only C++ file in snell; nothing C++ crosses the interface.
 */
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

extern "C" {
#include "image.h"
}

using namespace OIIO;

namespace {

void set_err(char *err, size_t errlen, const std::string &msg)
{
	if (err && errlen)
		snprintf(err, errlen, "%s", msg.c_str());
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
	std::vector<unsigned char> raw(n * bytes);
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

} // namespace

extern "C" float *img_read(const char *path, int *w, int *h, int *nch, char *err,
                           size_t errlen)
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
