#!/usr/bin/env python3
# Region means of Tessera renders against a Cycles render of the textured Lambertian scene
# (bench/textured.py writes scene-lambert.json; tests/peer_cycles/render_cycles.py
# --lambert-principled renders it in Cycles): the floor in front, the leather sphere, the two
# blue spheres and the whole image, as Tessera minus Cycles in per cent of Cycles' red channel.
#
#   python3 bench/cycles_regions.py CYCLES.exr TESSERA.exr [TESSERA2.exr ...]
import sys

import OpenImageIO as oiio

# Rows and columns of the 200 x 150 image: (y slice, x slice).
REGIONS = {
    "floor": (slice(110, 150), slice(None)),
    "leather": (slice(45, 85), slice(80, 120)),
    "blue left": (slice(45, 85), slice(10, 50)),
    "blue right": (slice(45, 85), slice(150, 190)),
    "image mean": (slice(None), slice(None)),
}


def red(path):
    buf = oiio.ImageBuf(path)
    if buf.has_error:
        sys.exit(f"{path}: {buf.geterror()}")
    return buf.get_pixels(oiio.FLOAT)[:, :, 0]


def main(argv):
    if len(argv) < 3:
        sys.exit("usage: cycles_regions.py CYCLES.exr TESSERA.exr [TESSERA2.exr ...]")
    cycles = red(argv[1])
    for path in argv[2:]:
        image = red(path)
        if image.shape != cycles.shape:
            sys.exit(f"{path}: {image.shape} pixels, Cycles' image has {cycles.shape}")
        cells = [f"{name} {100.0 * (image[r].mean() / cycles[r].mean() - 1.0):+.1f} %"
                 for name, r in REGIONS.items()]
        print(f"{path}: " + ", ".join(cells))


if __name__ == "__main__":
    main(sys.argv)
