"""PNG files decoded in pure Python for the integration tests' checks (python3 - ... <<'PY' blocks; lib.sh puts
this folder on PYTHONPATH; the tests' python3 has no numpy): 8-bit grey, RGB or RGBA, not interlaced."""
import struct
import zlib


def png_pixels(path):
    """(width, height, channels, rows): rows are bytes, `channels` bytes per pixel. Asserts a sound file."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: no PNG signature"
    pos, idat, w, h, bpp = 8, b"", 0, 0, 0
    ended = False
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8: pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body[:13])
            assert depth == 8 and colour in (0, 2, 6) and interlace == 0, \
                f"{path}: depth {depth} colour type {colour} interlace {interlace}"
            bpp = {0: 1, 2: 3, 6: 4}[colour]
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            ended = True
        pos += 12 + n
    assert ended and w > 0 and h > 0, f"{path}: cut short"
    raw, stride, rows, prev = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp)
    assert len(raw) == h * (stride + 1), f"{path}: {len(raw)} bytes of pixels for {w}x{h}"
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1: (y + 1) * (stride + 1)])
        assert f <= 4, f"{path}: row {y} filter {f}"
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


def colours(rows, bpp, step=1):
    """The distinct pixel values of every `step`-th row and column."""
    out = set()
    for row in rows[::step]:
        for i in range(0, len(row), step * bpp):
            out.add(row[i:i + bpp])
    return out
