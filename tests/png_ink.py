#!/usr/bin/env python3
"""png_ink.py FILE.png [ROWS] - print "WIDTH HEIGHT INK LAST_ROW": the share of
pixels that are not near-white (any channel < 240) in the first ROWS rows
(default: all) and the last of those rows holding one.  Standard library only
(no PIL), so it is slow (~1 s per 1000 rows of 1280 pixels): 8-bit
greyscale/RGB/RGBA, non-interlaced PNG, which is what headless Chromium writes."""
import struct
import sys
import zlib


def main(path, rows=None):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit("not a PNG")
    pos, idat, hdr = 8, [], None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            hdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    w, h, depth, colour, _, _, interlace = hdr
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace:
        sys.exit("unsupported PNG (depth %d, colour type %d, interlace %d)" % (depth, colour, interlace))
    raw = zlib.decompress(b"".join(idat))
    h = min(h, rows) if rows else h
    bpp, stride = channels, w * channels
    prev = bytearray(stride)
    ink, last, i = 0, -1, 0
    colour_ch = min(channels, 3) if colour != 4 else 1
    for y in range(h):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        if f == 1:
            for x in range(bpp, stride):
                line[x] = (line[x] + line[x - bpp]) & 255
        elif f == 2:
            for x in range(stride):
                line[x] = (line[x] + prev[x]) & 255
        elif f == 3:
            for x in range(stride):
                left = line[x - bpp] if x >= bpp else 0
                line[x] = (line[x] + ((left + prev[x]) >> 1)) & 255
        elif f == 4:
            for x in range(stride):
                a = line[x - bpp] if x >= bpp else 0
                b = prev[x]
                c = prev[x - bpp] if x >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[x] = (line[x] + pred) & 255
        row_ink = 0
        for x in range(0, stride, channels):
            if min(line[x:x + colour_ch]) < 240:
                row_ink += 1
        if row_ink:
            last = y
        ink += row_ink
        prev = line
    print(w, h, "%.4f" % (ink / float(w * h)), last)


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else None)
