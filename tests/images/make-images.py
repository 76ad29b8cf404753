#!/usr/bin/env python3
"""Write the small image files the image scenes read (tests/images/*.pov).

Usage: make-images.py OUTDIR

PNG (every colour type and depth the scenes need, with and without gAMA
and sRGB chunks), PPM and PGM are written here byte by byte, so what each
file holds is exactly what this script says; and so are GIF (OpenImageIO's GIFs are
refused by POV-Ray's reader), POV-Ray's pot height files and the Targa files with
palettes, grey, 16 and 32 bits and run-length coding; JPEG, TGA, TIFF, OpenEXR and Radiance HDR
are converted from the colour PNG with oiiotool, when it
is there. Every picture is small (8x6 or less) with a different colour in
each pixel, so that a wrong row, column, channel or flip shows.
"""
import os
import struct
import subprocess
import sys
import zlib

W, H = 8, 6


def colour(x, y):
    """A distinct, smooth-ish colour per pixel (0..1)."""
    return ((x + 0.5) / W, (y + 0.5) / H, ((x * 3 + y * 5) % 7) / 6.0)


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(path, w, h, depth, ctype, rows, extra=()):
    """rows: one bytes object per row, samples already packed."""
    body = b"".join(b"\0" + r for r in rows)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, 0))
    for kind, payload in extra:
        data += chunk(kind, payload)
    data += chunk(b"IDAT", zlib.compress(body)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(data)


def q(v, top):
    return int(v * top + 0.5)


def rows_rgb(depth, alpha=False):
    top = (1 << depth) - 1
    rows = []
    for y in range(H):
        r = b""
        for x in range(W):
            c = list(colour(x, y))
            if alpha:
                c.append(((x + y) % 4) / 3.0)       # 0, 1/3, 2/3, 1
            for v in c:
                r += struct.pack(">H", q(v, top)) if depth == 16 else bytes([q(v, top)])
        rows.append(r)
    return rows


def grey(x, y):
    return (x * H + y) / float(W * H - 1)


grey_of = grey


def rows_grey(depth, alpha=False):
    top = (1 << depth) - 1
    rows = []
    for y in range(H):
        if depth < 8:
            bits = "".join(format(q(grey(x, y), top), "0%db" % depth) for x in range(W))
            bits += "0" * (-len(bits) % 8)
            rows.append(bytes(int(bits[i:i + 8], 2) for i in range(0, len(bits), 8)))
            continue
        r = b""
        for x in range(W):
            vals = [grey(x, y)] + ([((x + y) % 4) / 3.0] if alpha else [])
            for v in vals:
                r += struct.pack(">H", q(v, top)) if depth == 16 else bytes([q(v, top)])
        rows.append(r)
    return rows


SRGB = (b"sRGB", b"\0")
GAMA22 = (b"gAMA", struct.pack(">I", 45455))
GAMA10 = (b"gAMA", struct.pack(">I", 100000))
GAMA18 = (b"gAMA", struct.pack(">I", 55556))

# a palette of 6 colours, index = (x + 2y) mod 6; entries 1 and 4 half and fully transparent
PALETTE = [(230, 40, 40), (40, 200, 60), (50, 70, 220), (240, 220, 30), (200, 60, 210), (250, 250, 250)]


def palette_png(path, trns):
    rows = [bytes((x + 2 * y) % 6 for x in range(W)) for y in range(H)]
    extra = [GAMA22, SRGB, (b"PLTE", b"".join(bytes(c) for c in PALETTE))]
    if trns:
        extra.append((b"tRNS", bytes([255, 128, 255, 255, 0, 255])))
    png(path, W, H, 8, 3, rows, extra)


def pnm(path, magic, depth, grey_only, plain=False):
    top = (1 << depth) - 1
    samples = []
    for y in range(H):
        for x in range(W):
            samples += [grey(x, y)] if grey_only else list(colour(x, y))
    head = "%s\n# snell test image\n%d %d\n%d\n" % (magic, W, H, top)
    with open(path, "wb") as f:
        f.write(head.encode())
        if plain:
            f.write(" ".join(str(q(v, top)) for v in samples).encode() + b"\n")
        elif depth == 16:
            f.write(b"".join(struct.pack(">H", q(v, top)) for v in samples))
        else:
            f.write(bytes(q(v, top) for v in samples))


def gif_data(w, h, idx, pal, transparent=None):
    """A GIF of palette indices idx (row by row, top first) and up to 256
    colours pal; LZW codes kept at 9 bits (a clear code before the table
    could grow); transparent: the index a graphic control extension marks."""
    pal = list(pal) + [(0, 0, 0)] * (256 - len(pal))
    codes = [256]
    for n, k in enumerate(idx):
        if n and n % 200 == 0:
            codes.append(256)
        codes.append(k)
    codes.append(257)
    acc, nbits, out = 0, 0, bytearray()
    for c in codes:
        acc |= c << nbits
        nbits += 9
        while nbits >= 8:
            out.append(acc & 0xFF)
            acc >>= 8
            nbits -= 8
    if nbits:
        out.append(acc & 0xFF)
    data = b"GIF89a" + struct.pack("<HHBBB", w, h, 0xF7, 0, 0) + b"".join(bytes(c) for c in pal)
    if transparent is not None:
        data += b"\x21\xf9\x04\x01\x00\x00" + bytes([transparent]) + b"\x00"
    data += b"\x2c" + struct.pack("<HHHHB", 0, 0, w, h, 0) + b"\x08"
    for i in range(0, len(out), 255):
        block = bytes(out[i:i + 255])
        data += bytes([len(block)]) + block
    data += b"\x00\x3b"
    return data


def gif(path):
    """The colour image as a GIF: one palette entry per pixel."""
    pal, idx = [], []
    for y in range(H):
        for x in range(W):
            c = tuple(q(v, 255) for v in colour(x, y))
            if c not in pal:
                pal.append(c)
            idx.append(pal.index(c))
    with open(path, "wb") as f:
        f.write(gif_data(W, H, idx, pal))


def tga(path, w, h, ftype, bits, pixels, cmap=None, cmbits=24, top_first=False):
    """A Targa file: pixels one tuple (index,) or (r, g, b[, a]) per pixel,
    top row first; ftype 9, 10, 11 are run-length coded, each packet
    within one row."""
    def enc(p):
        if cmap is not None or bits == 8:
            return bytes([p[0]])
        r, g, b = p[:3]
        a = p[3] if len(p) > 3 else 255
        if bits == 16:
            v = (r >> 3) << 10 | (g >> 3) << 5 | (b >> 3) | (0x8000 if a >= 128 else 0)
            return struct.pack("<H", v)
        return bytes([b, g, r]) + (bytes([a]) if bits == 32 else b"")
    rows = [pixels[y * w:(y + 1) * w] for y in range(h)]
    if not top_first:
        rows = rows[::-1]
    body = b""
    for row in rows:
        if ftype < 9:
            body += b"".join(enc(p) for p in row)
            continue
        x = 0
        while x < w:                   # runs within the row, raw packets between
            n = 1
            while x + n < w and n < 128 and row[x + n] == row[x]:
                n += 1
            if n > 1:
                body += bytes([0x80 | (n - 1)]) + enc(row[x])
                x += n
            else:
                m = 1
                while x + m < w and m < 128 and row[x + m] != row[x + m - 1]:
                    m += 1
                body += bytes([m - 1]) + b"".join(enc(p) for p in row[x:x + m])
                x += m
    cm = b""
    if cmap is not None:
        for c in cmap:
            if cmbits == 32:
                cm += bytes([c[2], c[1], c[0], c[3] if len(c) > 3 else 255])
            else:
                cm += bytes([c[2], c[1], c[0]])
    head = struct.pack("<BBBHHBHHHHBB", 0, 1 if cmap is not None else 0, ftype, 0,
                       len(cmap) if cmap is not None else 0, cmbits if cmap is not None else 0,
                       0, 0, w, h, bits, 0x20 if top_first else 0)
    with open(path, "wb") as f:
        f.write(head + cm + body)


def palette_files(p):
    """GIF and Targa with palettes: the 6-colour image of palette_png."""
    idx = [(x + 2 * y) % 6 for y in range(H) for x in range(W)]
    with open(p("palette.gif"), "wb") as f:
        f.write(gif_data(W, H, idx, PALETTE))
    with open(p("palette-alpha.gif"), "wb") as f:
        f.write(gif_data(W, H, idx, PALETTE, transparent=4))
    tga(p("palette.tga"), W, H, 1, 8, [(k,) for k in idx], cmap=PALETTE)
    alpha = [c + (a,) for c, a in zip(PALETTE, (255, 128, 255, 255, 0, 255))]
    tga(p("palette-rle.tga"), W, H, 9, 8, [(k,) for k in idx], cmap=alpha, cmbits=32, top_first=True)
    # columns of one index, so that runs form
    cols = [(x // 3) % 6 for y in range(H) for x in range(W)]
    tga(p("palette-runs.tga"), W, H, 9, 8, [(k,) for k in cols], cmap=PALETTE)
    grey = [(q(grey_of(x, y), 255),) for y in range(H) for x in range(W)]
    tga(p("grey8.tga"), W, H, 3, 8, grey)
    rgba = []
    for y in range(H):
        for x in range(W):
            rgba.append(tuple(q(v, 255) for v in colour(x, y)) + ([255, 0, 255, 128][(x + y) % 4],))
    tga(p("rgba16.tga"), W, H, 2, 16, rgba)
    tga(p("rgba32-rle.tga"), W, H, 10, 32, rgba, top_first=True)


# height fields: a 21 x 15 terrain (hills, a ridge, a flat floor that
# water_level can cut), the far row first as in any image
HW, HH = 21, 15


def terrain(x, y):
    """0..1, with a plateau of exact zeros in one corner."""
    import math
    v = 0.45 + 0.3 * math.sin(x * 0.55 + 0.3) * math.cos(y * 0.7 - 0.2) + 0.2 * math.exp(-((x - 13.3) ** 2 + (y - 6.6) ** 2) / 6.0)
    if x < 5 and y > 10:
        v = 0.0
    return min(1.0, max(0.0, v))


def hf_rows(kind):
    rows = []
    for y in range(HH):
        r = b""
        for x in range(HW):
            v = terrain(x, y)
            if kind == "grey8":
                r += bytes([q(v, 255)])
            elif kind == "grey16":
                r += struct.pack(">H", q(v, 65535))
            elif kind == "rgb8":              # red the high byte, green the low
                h = q(v, 65535)
                r += bytes([h >> 8, h & 255, (x * 11) % 256])
            elif kind == "rgb16":             # a colour whose grey is the height
                r += struct.pack(">HHH", q(v, 65535), q(v * 0.8, 65535), q(min(1, v * 1.3), 65535))
            elif kind == "index":
                r += bytes([q(v, 255)])
        rows.append(r)
    return rows


def hf_files(p):
    png(p("hf-grey8.png"), HW, HH, 8, 0, hf_rows("grey8"), [GAMA22, SRGB])
    png(p("hf-grey16.png"), HW, HH, 16, 0, hf_rows("grey16"))
    png(p("hf-rgb8.png"), HW, HH, 8, 2, hf_rows("rgb8"))
    png(p("hf-rgb16.png"), HW, HH, 16, 2, hf_rows("rgb16"))
    pal = b"".join(bytes([k, 255 - k, (k * 7) % 256]) for k in range(256))
    png(p("hf-palette.png"), HW, HH, 8, 3, hf_rows("index"), [(b"PLTE", pal)])
    hq = [q(terrain(x, y), 255) for y in range(HH) for x in range(HW)]
    greys = [(k, k, k) for k in range(256)]
    with open(p("hf.gif"), "wb") as f:
        f.write(gif_data(HW, HH, hq, greys))
    tga(p("hf-palette.tga"), HW, HH, 1, 8, [(k,) for k in hq], cmap=greys)
    tga(p("hf-grey8.tga"), HW, HH, 3, 8, [(k,) for k in hq])
    # pot: the left half the high byte of each 16-bit height, the right half the low
    pot = []
    for y in range(HH):
        hs = [q(terrain(x, y), 65535) for x in range(HW)]
        pot += [v >> 8 for v in hs] + [v & 255 for v in hs]
    with open(p("hf.pot"), "wb") as f:
        f.write(gif_data(2 * HW, HH, pot, greys))
    for name, magic, depth, kind in (("hf-grey8.pgm", "P5", 8, "grey8"), ("hf-grey16.pgm", "P5", 16, "grey16"),
                                     ("hf-rgb8.ppm", "P6", 8, "rgb8")):
        with open(p(name), "wb") as f:
            f.write(("%s\n%d %d\n%d\n" % (magic, HW, HH, (1 << depth) - 1)).encode())
            f.write(b"".join(hf_rows(kind)))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)
    p = lambda n: os.path.join(out, n)
    png(p("rgb8.png"), W, H, 8, 2, rows_rgb(8), [GAMA22, SRGB])
    png(p("rgb16.png"), W, H, 16, 2, rows_rgb(16), [GAMA22, SRGB])
    png(p("rgb8-notag.png"), W, H, 8, 2, rows_rgb(8))
    png(p("rgb8-linear.png"), W, H, 8, 2, rows_rgb(8), [GAMA10])
    png(p("rgb8-gamma18.png"), W, H, 8, 2, rows_rgb(8), [GAMA18])
    png(p("rgba8.png"), W, H, 8, 6, rows_rgb(8, alpha=True), [GAMA22, SRGB])
    png(p("rgba16.png"), W, H, 16, 6, rows_rgb(16, alpha=True), [GAMA22, SRGB])
    png(p("grey8.png"), W, H, 8, 0, rows_grey(8), [GAMA22, SRGB])
    png(p("grey16.png"), W, H, 16, 0, rows_grey(16), [GAMA22, SRGB])
    png(p("grey4.png"), W, H, 4, 0, rows_grey(4), [GAMA22, SRGB])
    png(p("greya8.png"), W, H, 8, 4, rows_grey(8, alpha=True), [GAMA22, SRGB])
    palette_png(p("palette.png"), trns=False)
    palette_png(p("palette-alpha.png"), trns=True)
    pnm(p("rgb8.ppm"), "P6", 8, False)
    pnm(p("rgb16.ppm"), "P6", 16, False)
    pnm(p("plain.ppm"), "P3", 8, False, plain=True)
    pnm(p("grey8.pgm"), "P5", 8, True)
    pnm(p("grey16.pgm"), "P5", 16, True)
    gif(p("rgb8.gif"))
    palette_files(p)
    hf_files(p)
    # the other formats from the colour PNG, through oiiotool
    conversions = [("rgb8.tga", []), ("rgb8.tif", []), ("rgb8.jpg", ["--attrib", "Compression", "jpeg:100"]),
                   ("rgb.exr", ["-d", "half"]), ("rgb.hdr", []),
                   ("hf-rgb8.tga", []), ("hf-grey8.jpg", ["--attrib", "Compression", "jpeg:100"])]
    for name, opts in conversions:
        src = p("rgb8-linear.png") if name.endswith((".exr", ".hdr")) else p("rgb8.png")
        if name.startswith("hf-"):
            src = p(name.rsplit(".", 1)[0] + ".png")
        try:
            subprocess.run(["oiiotool", src] + opts + ["-o", p(name)], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        except (OSError, subprocess.CalledProcessError):
            print("make-images: oiiotool could not write %s" % name, file=sys.stderr)
    with open(p("stamp"), "w") as f:
        f.write("written by make-images.py\n")


if __name__ == "__main__":
    main()
