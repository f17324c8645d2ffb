# pngread.py: a small PNG reader for the tests (8-bit RGB or RGBA, not interlaced), so pictures
# gmlrun or a browser wrote can be checked pixel by pixel with no imaging library.
import struct
import zlib

import numpy as np


def read_png(path):
    """The pixels as an (h, w, channels) int array (3 for RGB, 4 for RGBA): PNG chunks (CRC
    checked), zlib, and the five row filters."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, w, bpp = 8, b"", None, 3
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if zlib.crc32(kind + body) != struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]:
            raise ValueError("bad CRC in " + kind.decode())
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and interlace == 0, "expected 8-bit RGB or RGBA, not interlaced"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = bpp * w
    out = np.zeros((h, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=y * (stride + 1) + 1).astype(np.int32)
        if f == 0:
            cur = line
        elif f == 2:
            cur = (line + prev) & 255
        else:  # Sub, Average, Paeth need the pixel to the left: done in Python
            cur = np.zeros(stride, dtype=np.int32)
            for i in range(stride):
                a = cur[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                if f == 1:
                    pr = a
                elif f == 3:
                    pr = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[i] = (line[i] + pr) & 255
        out[y] = cur
        prev = cur
    return out.reshape(h, w, bpp)


def preview_classes(img):
    """Masks of a preview's three colours: orange (base), blue (summit), ivory (artefact)."""
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    orange = (r > b + 60) & (r > g + 15) & (g > b + 20)
    blue = (b > r + 60) & (b > g + 15)
    ivory = (r > 110) & (g > 110) & (b > 95) & (abs(r - g) < 25) & (r - b < 45) & (r - b >= -5)
    return orange, blue, ivory
