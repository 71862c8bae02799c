#!/usr/bin/env python3
# bench/raster-ratios.py: runs bench_raster (or reads its JSON) and prints,
# per triangle size and orientation, the median time per triangle and per
# texel of each traversal and the ratios scanline / constant-depth and
# scanline / on-line (above 1: the constant-depth walk is faster).
import json
import subprocess
import sys
from collections import defaultdict


def run(binary, repetitions):
    out = subprocess.run(
        [binary, '--benchmark_format=json',
         '--benchmark_repetitions=%d' % repetitions,
         '--benchmark_report_aggregates_only=true',
         '--benchmark_min_time=0.05'],
        check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def medians(report):
    rows = defaultdict(dict)
    for b in report['benchmarks']:
        if b.get('aggregate_name') != 'median':
            continue
        walk, mode, size, orientation = b['run_name'].split('/')[:4]
        key = (mode, int(size.split(':')[1]), orientation)
        rows[key][walk] = (b['cpu_time'], b['ns_per_texel'], b['divisions'],
                           b['texels'])
    return rows


def main():
    if len(sys.argv) < 2:
        sys.exit('usage: raster-ratios.py build/bin/bench_raster [reps] '
                 '| raster-ratios.py --json FILE')
    if sys.argv[1] == '--json':
        with open(sys.argv[2]) as f:
            report = json.load(f)
    else:
        reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
        report = run(sys.argv[1], reps)
    print('| fragment | size px | orientation | ns/triangle scanline / '
          'constant-depth / on-line | ns/texel scanline / constant-depth / '
          'on-line | divisions T / q | time ratio scanline / constant-depth | '
          'scanline / on-line |')
    print('|---|---:|---|---|---|---|---:|---:|')
    for key in sorted(medians(report).items(), key=lambda kv: kv[0]):
        (mode, size, orientation), walks = key
        s = walks['scanline']
        c = walks['constant-depth']
        o = walks['on-line']
        print('| %s | %d | %s | %.0f / %.0f / %.0f | %.2f / %.2f / %.2f | '
              '%d / %d | %.2f | %.2f |' % (
                  mode, size, orientation, s[0], c[0], o[0], s[1], c[1], o[1],
                  s[2], c[2], s[0] / c[0], s[0] / o[0]))


if __name__ == '__main__':
    main()
