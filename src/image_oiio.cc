/* image_oiio.cc: image files through OpenImageIO, behind image.h's C API.
 *
 * snell decides every output value itself: integer formats are quantised
 * here with POV-Ray's rounding rule and handed to OpenImageIO as ready-made
 * uint8/uint16 samples, so nothing depends on the library's own conversion,
 * dithering or alpha handling. Writes are atomic: the image goes to a
 * temporary file created beside the target (same extension, format named
 * explicitly) and is renamed over the target only once it is complete, so a
 * failed write never clobbers or truncates an existing picture. OIIO
 * encodes into memory and snell writes the bytes itself, because some of
 * OIIO's writers (PNG, TGA) do not report a failed write to the disk.
 *
 * This is the only C++ file in snell; nothing C++ crosses the interface.
 */
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

extern "C" {
#include "image.h"
}

using namespace OIIO;

namespace {

struct TypeInfo {
	const char *ext;       /* canonical extension, with the dot */
	const char *oiio;      /* OpenImageIO format name */
};

/* Indexed by ImgType. */
const TypeInfo types[] = {
	{".png", "png"}, {".ppm", "pnm"}, {".tga", "targa"},
	{".exr", "openexr"}, {".hdr", "hdr"},
};
const int ntypes = sizeof types / sizeof types[0];

void set_err(char *err, size_t errlen, const std::string &msg)
{
	if (err && errlen)
		snprintf(err, errlen, "%s", msg.c_str());
}

std::string lower(const char *s)
{
	std::string r(s);
	for (auto &c : r)
		if (c >= 'A' && c <= 'Z')
			c = (char)(c - 'A' + 'a');
	return r;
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

/* Files we create get the permissions a plain fopen() would give them. */
mode_t creation_mode()
{
	mode_t m = umask(022);
	umask(m);
	return 0666 & ~m;
}

/* Make an empty temporary file named `.<base>.tmpXXXXXX<ext>` in `dir`. */
bool make_temp(const std::string &dir, const std::string &base, const char *ext,
               std::string &out, std::string &why)
{
	std::string tmpl = dir + "." + base + ".tmpXXXXXX" + ext;
	std::vector<char> buf(tmpl.begin(), tmpl.end());
	buf.push_back('\0');
	int fd = mkstemps(buf.data(), (int)strlen(ext));
	if (fd < 0) {
		why = std::string("cannot create a file in '") + (dir.empty() ? "." : dir) +
		      "': " + strerror(errno);
		return false;
	}
	fchmod(fd, creation_mode());
	close(fd);
	out = buf.data();
	return true;
}

/* Binary PPM (P6, big-endian samples at 16 bits) written directly:
 * OpenImageIO 2.4's PNM writer scrambles 16-bit samples. */
bool write_ppm(const std::string &file, int bits, int w, int h, int nch,
               const float *pix, std::string &why)
{
	FILE *f = fopen(file.c_str(), "wb");
	if (!f) {
		why = strerror(errno);
		return false;
	}
	unsigned max = bits == 16 ? 65535u : 255u;
	fprintf(f, "P6\n# snell %s\n%d %d\n%u\n", PACKAGE_VERSION, w, h, max);
	std::vector<unsigned char> row((size_t)w * 3 * (bits == 16 ? 2 : 1));
	for (int y = 0; y < h; y++) {
		unsigned char *p = row.data();
		for (int x = 0; x < w; x++)
			for (int c = 0; c < 3; c++) {
				unsigned q = quantise(pix[((size_t)y * w + x) * nch + c], max);
				if (bits == 16)
					*p++ = (unsigned char)(q >> 8);
				*p++ = (unsigned char)(q & 0xff);
			}
		fwrite(row.data(), 1, row.size(), f);
	}
	bool ok = !ferror(f);
	if (fclose(f) != 0)
		ok = false;
	if (!ok)
		why = strerror(errno);
	return ok;
}

/* Encode into `bytes` through OIIO's in-memory I/O proxy. */
bool encode_with_oiio(std::vector<unsigned char> &bytes, const std::string &file, ImgType type,
                      int bits, int w, int h, int nch, const float *pix, double gamma,
                      std::string &why)
{
	auto out = ImageOutput::create(types[type].oiio);
	if (!out) {
		why = "OpenImageIO has no writer for " + std::string(types[type].oiio) +
		      ": " + OIIO::geterror();
		return false;
	}
	bool integer = type == IMG_PNG || type == IMG_PPM || type == IMG_TGA;
	/* Radiance HDR stores RGB only; TGA has no 16-bit samples. */
	int och = (type == IMG_HDR) ? 3 : nch;
	if (type == IMG_TGA)
		bits = 8;
	TypeDesc fmt = integer ? (bits == 16 ? TypeDesc::UINT16 : TypeDesc::UINT8)
	                       : TypeDesc::FLOAT;
	ImageSpec spec(w, h, och, fmt);
	if (och == 4)
		spec.alpha_channel = 3;
	/* Our alpha is never premultiplied; stop OIIO "un-premultiplying" it. */
	spec.attribute("oiio:UnassociatedAlpha", 1);
	if (integer)
		spec.attribute("oiio:BitsPerSample", bits);  /* the PNM writer's depth */
	if (type != IMG_TGA)  /* TGA's software field wants a number after the name */
		spec.attribute("Software", "snell " PACKAGE_VERSION);
	if (type == IMG_PNG) {
		/* POV-Ray tags sRGB output with sRGB + gAMA(1/2.2) and a power
		 * curve with gAMA alone; OIIO's PNG writer does the same from
		 * these colour-space names. */
		if (gamma <= 0.0)
			spec.attribute("oiio:ColorSpace", "sRGB");
		else if (gamma == 1.0)
			spec.attribute("oiio:ColorSpace", "linear");
		else {
			spec.attribute("oiio:ColorSpace", "GammaCorrected");
			spec.attribute("oiio:Gamma", (float)gamma);
		}
	}
	if (type == IMG_EXR)
		spec.attribute("compression", "zip");
	Filesystem::IOVecOutput memory(bytes);
	Filesystem::IOProxy *proxy = &memory;
	spec.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy);
	if (!out->open(file, spec)) {
		why = out->geterror();
		return false;
	}

	size_t n = (size_t)w * h;
	bool ok;
	if (integer) {
		unsigned max = bits == 16 ? 65535u : 255u;
		if (bits == 16) {
			std::vector<unsigned short> q(n * och);
			for (size_t i = 0; i < n; i++)
				for (int c = 0; c < och; c++)
					q[i * och + c] = (unsigned short)quantise(pix[i * nch + c], max);
			ok = out->write_image(TypeDesc::UINT16, q.data());
		} else {
			std::vector<unsigned char> q(n * och);
			for (size_t i = 0; i < n; i++)
				for (int c = 0; c < och; c++)
					q[i * och + c] = (unsigned char)quantise(pix[i * nch + c], max);
			ok = out->write_image(TypeDesc::UINT8, q.data());
		}
	} else if (och != nch) {
		std::vector<float> f(n * och);
		for (size_t i = 0; i < n; i++)
			for (int c = 0; c < och; c++)
				f[i * och + c] = pix[i * nch + c];
		ok = out->write_image(TypeDesc::FLOAT, f.data());
	} else {
		ok = out->write_image(TypeDesc::FLOAT, pix);
	}
	if (!ok)
		why = out->geterror();
	if (!out->close() && ok) {
		why = out->geterror();
		ok = false;
	}
	return ok;
}

/* Every byte reaches the disk or the caller hears about it. */
bool write_bytes(const std::string &file, const std::vector<unsigned char> &bytes,
                 std::string &why)
{
	FILE *f = fopen(file.c_str(), "wb");
	if (!f) {
		why = strerror(errno);
		return false;
	}
	bool ok = fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
	ok = fflush(f) == 0 && ok;
	if (!ok)
		why = strerror(errno);
	if (fclose(f) != 0 && ok) {
		why = strerror(errno);
		ok = false;
	}
	return ok;
}

bool write_with_oiio(const std::string &file, ImgType type, int bits, int w, int h,
                     int nch, const float *pix, double gamma, std::string &why)
{
	std::vector<unsigned char> bytes;
	bool encoded = encode_with_oiio(bytes, file, type, bits, w, h, nch, pix, gamma, why);
	return encoded && write_bytes(file, bytes, why);
}
/* "-" means standard output: write a temporary file and copy it out. */
bool copy_to_stdout(const std::string &file, std::string &why)
{
	FILE *f = fopen(file.c_str(), "rb");
	if (!f) {
		why = strerror(errno);
		return false;
	}
	char buf[65536];
	size_t k;
	bool ok = true;
	while ((k = fread(buf, 1, sizeof buf, f)) > 0)
		if (fwrite(buf, 1, k, stdout) != k) {
			why = std::string("writing standard output: ") + strerror(errno);
			ok = false;
			break;
		}
	fclose(f);
	if (ok && fflush(stdout) != 0) {
		why = std::string("writing standard output: ") + strerror(errno);
		ok = false;
	}
	return ok;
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

/* Binary PPM read directly, for the same reason as write_ppm (OIIO 2.4
 * reads 65535 back as 65534). Returns nullptr with `why` set, or with `why`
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

extern "C" int img_type_from_name(const char *path)
{
	if (!path)
		return -1;
	const char *dot = strrchr(path, '.');
	const char *slash = strrchr(path, '/');
	if (!dot || (slash && dot < slash))
		return -1;
	std::string e = lower(dot);
	for (int t = 0; t < ntypes; t++)
		if (e == types[t].ext)
			return t;
	if (e == ".pnm" || e == ".pgm")
		return IMG_PPM;
	return -1;
}

extern "C" const char *img_type_extension(ImgType t)
{
	if ((int)t < 0 || (int)t >= ntypes)
		return "";
	return types[t].ext;
}

extern "C" int img_write_gamma(const char *path, ImgType type, int bits, int w, int h,
                               int nch, const float *pix, double gamma, char *err,
                               size_t errlen)
{
	if ((int)type < 0 || (int)type >= ntypes) {
		set_err(err, errlen, "unknown image type");
		return -1;
	}
	if (w <= 0 || h <= 0 || (nch != 3 && nch != 4) || !pix || !path || !*path) {
		set_err(err, errlen, "bad image parameters");
		return -1;
	}
	if (bits != 8 && bits != 16)
		bits = 8;

	bool to_stdout = strcmp(path, "-") == 0;
	std::string target = path, dir, base;
	if (to_stdout) {
		const char *t = getenv("TMPDIR");
		dir = std::string(t && *t ? t : "/tmp") + "/";
		base = "snell-stdout";
	} else {
		size_t slash = target.rfind('/');
		dir = slash == std::string::npos ? "" : target.substr(0, slash + 1);
		base = slash == std::string::npos ? target : target.substr(slash + 1);
	}

	std::string tmp, why;
	if (!make_temp(dir, base, types[type].ext, tmp, why)) {
		set_err(err, errlen, "cannot write '" + target + "': " + why);
		return -1;
	}
	bool ok = type == IMG_PPM ? write_ppm(tmp, bits, w, h, nch, pix, why)
	                          : write_with_oiio(tmp, type, bits, w, h, nch, pix, gamma, why);
	if (ok && to_stdout)
		ok = copy_to_stdout(tmp, why);
	else if (ok && rename(tmp.c_str(), target.c_str()) != 0) {
		why = std::string("rename failed: ") + strerror(errno);
		ok = false;
	}
	if (!ok || to_stdout)
		unlink(tmp.c_str());
	if (!ok) {
		set_err(err, errlen, "cannot write '" + target + "': " + why);
		return -1;
	}
	return 0;
}

extern "C" int img_write(const char *path, ImgType type, int bits, int w, int h, int nch,
                         const float *pix, char *err, size_t errlen)
{
	return img_write_gamma(path, type, bits, w, h, nch, pix, 0.0, err, errlen);
}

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
