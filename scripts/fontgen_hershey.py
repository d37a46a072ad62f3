"""Reading Hershey fonts in James Hurt's .jhf format (Debian's hershey-fonts-data).

Each glyph: a 5-character glyph number (12345 where the file does not give one), a 3-character
count of coordinate pairs, then the pairs as two characters each, the value being the character
code minus ord('R'). The first pair is the glyph's left and right extent; " R" lifts the pen.
Long glyphs continue on the next line. The glyphs of a file are in ASCII order from 32.
"""


class HersheyGlyph:
    def __init__(self, number, left, right, strokes):
        self.number, self.left, self.right, self.strokes = number, left, right, strokes


def read_jhf(path):
    text = open(path, encoding="latin-1").read()
    glyphs, pos = [], 0
    while pos < len(text):
        if text[pos] == "\n":
            pos += 1
            continue
        number = int(text[pos: pos + 5])
        count = int(text[pos + 5: pos + 8])
        pos += 8
        chars = []
        while len(chars) < 2 * count:
            if text[pos] != "\n":
                chars.append(text[pos])
            pos += 1
        pairs = ["".join(chars[i: i + 2]) for i in range(0, len(chars), 2)]
        left, right = ord(pairs[0][0]) - ord("R"), ord(pairs[0][1]) - ord("R")
        strokes, current = [], []
        for p in pairs[1:]:
            if p == " R":
                strokes.append(current)
                current = []
            else:
                current.append((ord(p[0]) - ord("R"), ord(p[1]) - ord("R")))
        strokes.append(current)
        glyphs.append(HersheyGlyph(number, left, right, [s for s in strokes if s]))
    return glyphs
