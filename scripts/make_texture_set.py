#!/usr/bin/env python3
# Texture-set generator for scenes/texture-set.json: a small procedural
# tile set, named as Poly Haven names its downloads, written to
# scenes/assets/texture-sets/worn_tiles/.
"""Writes the "worn_tiles" texture set: 256 x 256 PNGs (4 x 4 glazed tiles
with grout, per-tile colour and wear from a seeded value noise) under the
names a Poly Haven download uses: worn_tiles_diff_256.png (sRGB colour),
worn_tiles_nor_gl_256.png and worn_tiles_nor_dx_256.png (tangent-space
normals from the height, OpenGL and DirectX green), worn_tiles_rough_256.png,
worn_tiles_arm_256.png (AO, roughness, metal in R, G, B),
worn_tiles_disp_256.png (height) and a README.txt that no map name matches.
Pure Python (zlib PNG writer), deterministic.

    python3 scripts/make_texture_set.py [OUT_DIR]
"""
import math
import os
import struct
import sys
import zlib

N = 256          # texels per side
TILES = 4        # tiles per side
GROUT = 0.06     # grout half-width, in tile units
NAME = "worn_tiles"
DEFAULT_OUT = os.path.join("scenes", "assets", "texture-sets",
                           NAME)


def hash01(i, j, seed):
    """A repeatable pseudo-random number in [0, 1) for lattice point i, j."""
    h = (i * 374761393 + j * 668265263 + seed * 2147483647)
    h &= 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFFFF) / float(1 << 24)


def value_noise(x, y, period, seed):
    """Smooth lattice noise in [0, 1), periodic with `period` cells."""
    i, j = math.floor(x), math.floor(y)
    fx, fy = x - i, y - j
    sx, sy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)

    def at(a, b):
        return hash01(a % period, b % period, seed)
    top = at(i, j) + (at(i + 1, j) - at(i, j)) * sx
    bottom = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * sx
    return top + (bottom - top) * sy


def fractal(x, y, seed):
    """Three octaves of value noise over the unit square, periodic."""
    total, amplitude, frequency = 0.0, 0.5, 8
    for octave in range(3):
        total += amplitude * value_noise(x * frequency, y * frequency,
                                         frequency, seed + octave)
        amplitude *= 0.5
        frequency *= 2
    return total / 0.875


def texel(x, y):
    """Height, tile index, distance to the grout and wear at x, y."""
    tx, ty = x * TILES, y * TILES
    i, j = int(tx), int(ty)
    edge = min(tx - i, i + 1 - tx, ty - j, j + 1 - ty)
    bevel = max(0.0, min(1.0, (edge - GROUT) / 0.05))
    wear = fractal(x, y, 11)
    if edge > GROUT:
        height = 0.25 + 0.7 * bevel * (0.9 + 0.1 * wear)
    else:
        height = 0.2 * wear
    return height, (i, j), edge, wear


def maps():
    """Every map as rows of channel tuples in [0, 1]."""
    height = [[0.0] * N for _ in range(N)]
    colour, rough, arm = [], [], []
    for row in range(N):
        crow, rrow, arow = [], [], []
        for col in range(N):
            h, (i, j), edge, wear = texel((col + 0.5) / N, (row + 0.5) / N)
            height[row][col] = h
            if edge > GROUT:
                tint = hash01(i, j, 5)
                base = (0.55 + 0.2 * tint, 0.24 + 0.1 * tint,
                        0.14 + 0.05 * tint)
                shade = 0.8 + 0.3 * wear
                c = tuple(min(1.0, v * shade) for v in base)
                r = 0.25 + 0.45 * wear * wear
            else:
                c = (0.42 + 0.1 * wear,) * 3
                r = 0.9
            ao = 0.55 + 0.45 * min(1.0, edge / (GROUT + 0.08))
            crow.append(c)
            rrow.append((r,))
            arow.append((ao, r, 0.0))
        colour.append(crow)
        rough.append(rrow)
        arm.append(arow)
    return height, colour, rough, arm


def normals(height, directx):
    """Tangent-space normals of the height field, with the OpenGL (green =
    up the image) or DirectX (green = down) convention, as (n + 1) / 2."""
    out = []
    strength = 4.0 * N / TILES / 16.0
    for row in range(N):
        line = []
        for col in range(N):
            right, left = height[row][(col + 1) % N], height[row][col - 1]
            down, up = height[(row + 1) % N][col], height[row - 1][col]
            dx = (right - left) * 0.5 * strength
            dy = (down - up) * 0.5 * strength
            n = (-dx, -dy if directx else dy, 1.0)
            length = math.sqrt(sum(v * v for v in n))
            line.append(tuple(0.5 + 0.5 * v / length for v in n))
        out.append(line)
    return out


def write_png(path, rows):
    """8-bit PNG (grey or RGB, from the tuple length), rows top first."""
    channels = len(rows[0][0])
    raw = bytearray()
    for line in rows:
        raw.append(0)
        for px in line:
            raw.extend(max(0, min(255, int(round(v * 255)))) for v in px)

    def chunk(kind, data):
        body = kind + data
        return (struct.pack(">I", len(data)) + body +
                struct.pack(">I", zlib.crc32(body)))
    colour_type = 0 if channels == 1 else 2
    header = struct.pack(">IIBBBBB", N, N, 8, colour_type, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
                chunk(b"IDAT", zlib.compress(bytes(raw), 9)) +
                chunk(b"IEND", b""))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_OUT
    os.makedirs(out, exist_ok=True)
    height, colour, rough, arm = maps()
    files = {
        "diff": colour, "rough": rough, "arm": arm,
        "disp": [[(h,) for h in line] for line in height],
        "nor_gl": normals(height, False), "nor_dx": normals(height, True),
    }
    for suffix, rows in files.items():
        name = "%s_%s_%d.png" % (NAME, suffix, N)
        write_png(os.path.join(out, name), rows)
    with open(os.path.join(out, "README.txt"), "w") as f:
        f.write("Procedural tiles by scripts/make_texture_set.py (CC0).\n")


if __name__ == "__main__":
    main()
