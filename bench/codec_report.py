# Quality/size table of the map codecs (`tessera texture encode --report
# --json`) on the example textures in scenes/: the height maps of scenes/assets
# (and normal maps derived from them) and the images embedded in
# scenes/gltf/showcase.glb. Prints a Markdown table.
#
#   python3 bench/codec_report.py build/bin/tessera [--json FILE]
#
# Needs oiiotool (Debian: openimageio-tools) to split channels and to convert
# to and from PNM.
import argparse
import json
import math
import os
import struct
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(args):
    done = subprocess.run(args, check=True, capture_output=True, text=True)
    return done.stdout


def extract_glb_images(glb, out_dir):
    """Writes each image embedded in a GLB file as NAME.png (paths by name)."""
    data = open(glb, 'rb').read()
    json_length = struct.unpack('<I', data[12:16])[0]
    doc = json.loads(data[20:20 + json_length])
    binary = 20 + json_length + 8
    paths = {}
    for image in doc.get('images', []):
        view = doc['bufferViews'][image['bufferView']]
        start = binary + view.get('byteOffset', 0)
        path = os.path.join(out_dir, image['name'] + '.png')
        with open(path, 'wb') as f:
            f.write(data[start:start + view['byteLength']])
        paths[image['name']] = path
    return paths


def read_pgm(path):
    """An 8- or 16-bit binary PGM (P5) as (width, height, maxval, values)."""
    data = open(path, 'rb').read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b'#':
            pos = data.index(b'\n', pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    pos += 1
    width, height, maxval = int(fields[1]), int(fields[2]), int(fields[3])
    if maxval < 256:
        values = list(data[pos:pos + width * height])
    else:
        values = list(struct.unpack('>%dH' % (width * height),
                                    data[pos:pos + 2 * width * height]))
    return width, height, maxval, values


def normal_map_from_height(height_png, out_png, work, bits, strength=4.0):
    """A tangent-space normal map (OpenGL, green up) of a height map, by
    central differences."""
    pgm = os.path.join(work, 'height.pgm')
    run(['oiiotool', height_png, '--ch', '0', '-d', 'uint8', '-o', pgm])
    w, h, maxval, hv = read_pgm(pgm)
    top = (1 << bits) - 1
    out = bytearray()
    for y in range(h):
        for x in range(w):
            def at(i, j):
                return hv[(j % h) * w + (i % w)] / maxval
            dx = (at(x + 1, y) - at(x - 1, y)) * 0.5 * strength
            # image up is +y
            dy = (at(x, y - 1) - at(x, y + 1)) * 0.5 * strength
            length = math.sqrt(dx * dx + dy * dy + 1.0)
            for c in (-dx / length, -dy / length, 1.0 / length):
                code = round((c + 1.0) * 0.5 * top)
                if bits == 8:
                    out += bytes([code])
                else:
                    out += struct.pack('>H', code)
    ppm = os.path.join(work, 'normal.ppm')
    with open(ppm, 'wb') as f:
        f.write(b'P6\n%d %d\n%d\n' % (w, h, top))
        f.write(out)
    run(['oiiotool', ppm, '-d', 'uint%d' % bits, '-o', out_png])
    return out_png


def channel(png, index, out_png):
    run(['oiiotool', png, '--ch', str(index), '-d', 'uint8', '-o', out_png])
    return out_png


def cases(work):
    assets = os.path.join(REPO, 'scenes', 'assets')
    bricks = os.path.join(assets, 'bricks_height.png')
    stones = os.path.join(assets, 'stones_height.png')
    glb = extract_glb_images(
        os.path.join(REPO, 'scenes', 'gltf', 'showcase.glb'), work)
    mr = glb['brushed-metal-mr']
    p = os.path.join
    rows = []
    for name, height in (('bricks', bricks), ('stones', stones)):
        n8 = normal_map_from_height(
            height, p(work, name + '-normal8.png'), work, 8)
        n16 = normal_map_from_height(
            height, p(work, name + '-normal16.png'), work, 16)
        rows.append(('normal-xy', [], [n8],
                     name + ' normal (from height), 8-bit'))
        rows.append(('normal-xy', ['--bits', '16'], [n16],
                     name + ' normal (from height), 16-bit'))
    for name in ('uv-grid', 'glowing-sign', 'perforated-screen'):
        rows.append(('ycbcr420', [], [glb[name]], name + ', BT.709 full'))
        rows.append(('ycbcr420', ['--matrix', 'bt601', '--range', 'limited'],
                     [glb[name]], name + ', BT.601 limited'))
        rows.append(('ycbcr420',
                     ['--luma-levels', '64', '--chroma-levels', '32'],
                     [glb[name]], name + ', BT.709 full, 64/32 levels'))
    occlusion = channel(mr, 0, p(work, 'mr-r.png'))
    roughness = channel(mr, 1, p(work, 'mr-roughness.png'))
    metal = channel(mr, 2, p(work, 'mr-metal.png'))
    rows.append(('pack44', [], [roughness, metal],
                 'brushed-metal roughness + metal'))
    rows.append(('pack44', [], [bricks, stones], 'bricks + stones heights'))
    rows.append(('orm', [], [occlusion, roughness, metal],
                 'brushed-metal R, G, B as ORM'))
    return rows


def fmt(value, digits):
    return '—' if value is None else ('%.' + str(digits) + 'f') % value


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('tessera', help='the tessera binary')
    parser.add_argument('--json', help='also write the reports to this file')
    args = parser.parse_args()
    reports = []
    with tempfile.TemporaryDirectory() as work:
        for i, (codec, params, inputs, label) in enumerate(cases(work)):
            out = os.path.join(work, 'encoded-%d.png' % i)
            text = run([args.tessera, 'texture', 'encode', '--codec', codec] +
                       params + inputs + ['-o', out, '--report', '--json'])
            report = json.loads(text)
            report['label'] = label
            report['inputs'] = [os.path.basename(f)
                                for f in report['inputs']]
            report['output'] = os.path.basename(report['output'])
            reports.append(report)
    print('| codec | map | size | disk: source → encoded (ratio) | '
          'memory: source → encoded (ratio) | PSNR dB | max error | '
          'mean / max angle ° | mean / max ΔE76 |')
    print('|---|---|---|---|---|---:|---:|---:|---:|')
    for r in reports:
        angle = ('%s / %s' % (fmt(r['mean_angular_error_deg'], 3),
                              fmt(r['max_angular_error_deg'], 3))
                 if 'mean_angular_error_deg' in r else '—')
        delta_e = ('%s / %s' % (fmt(r['mean_delta_e76'], 2),
                                fmt(r['max_delta_e76'], 2))
                   if 'mean_delta_e76' in r else '—')
        psnr = 'exact' if r['psnr_db'] is None else fmt(r['psnr_db'], 1)
        row = '| %s | %s | %d×%d | %d → %d (%.2f) | %d → %d (%.2f) | %s | %s |'
        print(row % (r['codec'], r['label'], r['width'], r['height'],
                     r['source_bytes_on_disk'], r['bytes_on_disk'],
                     r['disk_ratio'], r['source_bytes_in_memory'],
                     r['bytes_in_memory'], r['memory_ratio'], psnr,
                     fmt(r['max_error'], 4)) + ' %s | %s |' % (angle, delta_e))
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(reports, f, indent=2)
    return 0


if __name__ == '__main__':
    sys.exit(main())
