"""Reading X11 PCF bitmap fonts (the format of Debian's xfonts-base and xfonts-75dpi).

The PCF layout (X.Org's pcfread.c documents it): a table of contents, then tables each starting
with its own format word that says the byte order, the bit order and the row padding of the data
after it. Only what a bitmap font needs is read: properties (names), accelerators (font ascent
and descent), metrics, bitmaps and the encoding map.
"""
import gzip
import struct

PCF_PROPERTIES = 1 << 0
PCF_ACCELERATORS = 1 << 1
PCF_METRICS = 1 << 2
PCF_BITMAPS = 1 << 3
PCF_BDF_ENCODINGS = 1 << 5
PCF_BDF_ACCELERATORS = 1 << 8
PCF_COMPRESSED_METRICS = 0x100


class Glyph:
    """One glyph: metrics in pixels (X conventions: left/right bearing from the origin, ascent
    above and descent below the baseline) and its ink as rows of 0/1, top row first."""

    def __init__(self, lsb, rsb, width, ascent, descent, rows):
        self.lsb, self.rsb, self.width, self.ascent, self.descent = lsb, rsb, width, ascent, descent
        self.rows = rows


class PcfFont:
    def __init__(self, path):
        data = gzip.open(path).read() if path.endswith(".gz") else open(path, "rb").read()
        if data[:4] != b"\x01fcp":
            raise ValueError(f"{path}: not a PCF font")
        (count,) = struct.unpack_from("<i", data, 4)
        self.tables = {}
        for i in range(count):
            kind, fmt, size, offset = struct.unpack_from("<iiii", data, 8 + 16 * i)
            self.tables[kind] = (fmt, offset, size)
        self.data = data
        self.properties = self._properties()
        self.ascent, self.descent = self._accelerators()
        metrics = self._metrics()
        bitmaps = self._bitmaps(metrics)
        self.encoding = self._encodings()
        self.glyphs = [Glyph(*m, rows) for m, rows in zip(metrics, bitmaps)]

    def glyph(self, code):
        """The glyph of character code (ISO 8859-1 for the -ISO8859-1 files), or None."""
        index = self.encoding.get(code)
        return None if index is None else self.glyphs[index]

    def _table(self, kind):
        fmt, offset, _ = self.tables[kind]
        (fmt2,) = struct.unpack_from("<i", self.data, offset)
        big = bool(fmt2 & (1 << 2))
        return fmt2, offset + 4, ">" if big else "<"

    def _properties(self):
        fmt, pos, e = self._table(PCF_PROPERTIES)
        (n,) = struct.unpack_from(e + "i", self.data, pos)
        pos += 4
        props = []
        for _ in range(n):
            name, is_string, value = struct.unpack_from(e + "iBi", self.data, pos)
            props.append((name, is_string, value))
            pos += 9
        pos += (4 - (n & 3)) & 3  # padding to a multiple of four
        (string_size,) = struct.unpack_from(e + "i", self.data, pos)
        strings = self.data[pos + 4: pos + 4 + string_size]

        def string_at(o):
            return strings[o: strings.index(b"\0", o)].decode("latin-1")

        return {string_at(n): (string_at(v) if s else v) for n, s, v in props}

    def _accelerators(self):
        kind = PCF_BDF_ACCELERATORS if PCF_BDF_ACCELERATORS in self.tables else PCF_ACCELERATORS
        fmt, pos, e = self._table(kind)
        ascent, descent = struct.unpack_from(e + "ii", self.data, pos + 8)
        return ascent, descent

    def _metrics(self):
        fmt, pos, e = self._table(PCF_METRICS)
        out = []
        if fmt & PCF_COMPRESSED_METRICS:
            (n,) = struct.unpack_from(e + "h", self.data, pos)
            pos += 2
            for i in range(n):
                out.append(tuple(b - 0x80 for b in self.data[pos + 5 * i: pos + 5 * i + 5]))
        else:
            (n,) = struct.unpack_from(e + "i", self.data, pos)
            pos += 4
            for i in range(n):
                out.append(struct.unpack_from(e + "hhhhh", self.data, pos + 12 * i))
        return out

    def _bitmaps(self, metrics):
        fmt, pos, e = self._table(PCF_BITMAPS)
        (n,) = struct.unpack_from(e + "i", self.data, pos)
        offsets = struct.unpack_from(e + f"{n}i", self.data, pos + 4)
        pos += 4 + 4 * n + 16  # the four bitmap sizes (one per padding)
        pad = 1 << (fmt & 3)
        unit = 1 << ((fmt >> 4) & 3)
        msb_bytes = bool(fmt & (1 << 2))
        msb_bits = bool(fmt & (1 << 3))
        rows_out = []
        for (lsb, rsb, _w, asc, desc), off in zip(metrics, offsets):
            w, h = rsb - lsb, asc + desc
            stride = ((w + 7) // 8 + pad - 1) // pad * pad
            rows = []
            for y in range(h):
                raw = bytearray(self.data[pos + off + y * stride: pos + off + (y + 1) * stride])
                if msb_bytes != msb_bits and unit > 1:  # the scan units are stored the other way
                    for k in range(0, len(raw), unit):
                        raw[k: k + unit] = raw[k: k + unit][::-1]
                bits = []
                for x in range(w):
                    byte = raw[x // 8]
                    bits.append((byte >> (7 - x % 8)) & 1 if msb_bits else (byte >> (x % 8)) & 1)
                rows.append(bits)
            rows_out.append(rows)
        return rows_out

    def _encodings(self):
        fmt, pos, e = self._table(PCF_BDF_ENCODINGS)
        min2, max2, min1, max1, _default = struct.unpack_from(e + "hhhhh", self.data, pos)
        pos += 10
        n2 = max2 - min2 + 1
        enc = {}
        for b1 in range(min1, max1 + 1):
            for b2 in range(min2, max2 + 1):
                (g,) = struct.unpack_from(e + "H", self.data, pos + 2 * ((b1 - min1) * n2 + b2 - min2))
                if g != 0xFFFF:
                    enc[(b1 << 8) | b2] = g
        return enc
