#!/usr/bin/env python3
"""unit.simd_paths (issue 9, point 3): the fragment stages are compiled three
times (scalar, SSE2, AVX2) and picked at start-up by GLSHIM_SIMD; raster work
is split over GLSHIM_THREADS threads. Every variant must give the same bytes.

Renders every conformance stream whose name starts with frag_ or tex_ plus a few
others (lighting, depth, scissor) with gls-replay on our library, at the
stream's @size or the default 64x64 and 160x120, under
  GLSHIM_SIMD = scalar, sse2, avx2   x   GLSHIM_THREADS = 1, 2
and one more run with GLSHIM_THREADS=3 (avx2, else sse2), and compares the
colour image and the depth image (gls-replay --depth-out, 16 bits) of each
with the scalar single-thread run: the decoded pixels must be identical, no
tolerance. avx2 is skipped, with a message, on a CPU without it (the library
would silently run SSE2 and the test would prove nothing about AVX2).
Exit 0 when everything is identical, 1 otherwise."""
import argparse
import concurrent.futures
import glob
import os
import struct
import subprocess
import sys
import time
import zlib

EXTRA_STREAMS = [
    # lighting on the vertex side feeding the smooth / flat fragment routines
    'lighting/lighting_separate_specular.gls',
    'lighting/lighting_separate_specular_flat.gls',
    'lighting/lighting_spot.gls',
    'lighting/lighting_icosphere_smooth_level3.gls',
    'lighting/lighting_colormat_two_sided.gls',
    # depth functions, scissor and perspective: the planes anchored at the vertex
    'depth_equal.gls',
    'depth_lequal.gls',
    'scissor_draw.gls',
    'scissor_viewport.gls',
    'smooth_triangle_colours.gls',
    'house_perspective_three_point.gls',
    'perspective_grid.gls',
    'glu_sphere.gls',
]
DEFAULT_SIZES = ['64x64', '160x120']


def png_pixels(path):
    """(width, height, bytes per pixel, raw unfiltered rows) of a non-interlaced
    8/16-bit grey, RGB or RGBA PNG, with zlib only."""
    with open(path, 'rb') as f:
        data = f.read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError(f'{path}: not a PNG')
    pos, idat, w = 8, b'', None
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b'IHDR':
            w, h, depth, ctype, _, _, interlace = struct.unpack('>IIBBBBB', body)
            if interlace or ctype not in (0, 2, 6) or depth not in (8, 16):
                raise ValueError(f'{path}: unsupported PNG (type {ctype}, depth {depth}, interlace {interlace})')
            bpp = {0: 1, 2: 3, 6: 4}[ctype] * depth // 8
        elif kind == b'IDAT':
            idat += body
        elif kind == b'IEND':
            break
    raw = zlib.decompress(idat)
    stride = w * bpp
    out = bytearray()
    prev = bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 1:
                line[i] = (line[i] + a) & 255
            elif ft == 2:
                line[i] = (line[i] + b) & 255
            elif ft == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    return w, h, bpp, bytes(out)


def describe_difference(base_path, other_path):
    """Which pixels differ, for the message (x, y with y = 0 at the top row of the PNG)."""
    try:
        w, h, bpp, a = png_pixels(base_path)
        w2, h2, bpp2, b = png_pixels(other_path)
    except (OSError, ValueError, zlib.error) as e:
        return f'cannot decode: {e}'
    if (w, h, bpp) != (w2, h2, bpp2):
        return f'different formats {w}x{h}x{bpp} vs {w2}x{h2}x{bpp2}'
    diff = []
    for i in range(w * h):
        pa, pb = a[i * bpp:(i + 1) * bpp], b[i * bpp:(i + 1) * bpp]
        if pa != pb:
            diff.append((i % w, i // w, pa.hex(), pb.hex()))
    if not diff:
        return 'same pixels, different PNG bytes'
    listed = ', '.join(f'({x},{y}) {pa} vs {pb}' for x, y, pa, pb in diff[:6])
    return f'{len(diff)} of {w * h} pixels differ (x,y from the top-left): {listed}' + (' ...' if len(diff) > 6 else '')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--replay', required=True)
    ap.add_argument('--lib', required=True)
    ap.add_argument('--cases', required=True, help='conformance/cases')
    ap.add_argument('--out', required=True)
    ap.add_argument('--jobs', type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument('--timeout', type=float, default=60)
    a = ap.parse_args()
    start = time.monotonic()

    streams = sorted(glob.glob(os.path.join(a.cases, 'frag_*.gls')))
    if len(streams) < 80:
        print(f'simd paths: only {len(streams)} frag_*.gls streams in {a.cases} (issue 9 asks for 80 or more)')
        return 1
    # Issue 10: the texture streams (fused textured routines against the
    # scalar build's composed stages and sampler).
    tex_streams = sorted(glob.glob(os.path.join(a.cases, 'tex_*.gls')))
    if len(tex_streams) < 80:
        print(f'simd paths: only {len(tex_streams)} tex_*.gls streams in {a.cases} (issue 10 asks for 80 or more)')
        return 1
    streams += tex_streams
    # Streams for this test only (tests/simd/streams): the fused textured
    # routines' kinds and options the conformance corpus does not reach
    # (trilinear with LINEAR magnification, projective q, fog, blend, flat).
    own = sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), 'streams', '*.gls')))
    if not own:
        print('simd paths: tests/simd/streams/*.gls missing')
        return 1
    streams += own
    for extra in EXTRA_STREAMS:
        p = os.path.join(a.cases, extra)
        if not os.path.exists(p):
            print(f'simd paths: {p} is missing (update EXTRA_STREAMS in {__file__})')
            return 1
        streams.append(p)

    with open('/proc/cpuinfo') as f:
        has_avx2 = any(line.startswith('flags') and ' avx2' in line for line in f)
    isas = ['scalar', 'sse2'] + (['avx2'] if has_avx2 else [])
    if not has_avx2:
        print('simd paths: SKIPPING avx2: this CPU has no avx2 flag in /proc/cpuinfo; comparing scalar and sse2 only')
    variants = [(isa, t) for isa in isas for t in (1, 2)] + [(isas[-1], 3)]
    base_variant = ('scalar', 1)

    jobs = []  # (stream, size, variant)
    for s in streams:
        h = subprocess.run([a.replay, '--header', s], capture_output=True, text=True)
        if h.returncode != 0:
            print(f'FAIL {s}: gls-replay --header: {h.stderr.strip()}')
            return 1
        sizes = []
        for line in h.stdout.splitlines():
            if line.startswith('sizes='):
                sizes = line[6:].split()
        for size in sizes or DEFAULT_SIZES:
            for v in variants:
                jobs.append((s, size, v))

    os.makedirs(a.out, exist_ok=True)

    def stem(s):
        rel = os.path.relpath(s, a.cases)
        if rel.startswith('..'):
            rel = 'simd_' + os.path.basename(s)
        return os.path.splitext(rel)[0].replace('/', '_')

    def run(job):
        s, size, (isa, threads) = job
        d = os.path.join(a.out, stem(s), size)
        os.makedirs(d, exist_ok=True)
        tag = f'{isa}-t{threads}'
        color, depth = os.path.join(d, tag + '.png'), os.path.join(d, tag + '-depth.png')
        for p in (color, depth):
            if os.path.exists(p):
                os.remove(p)
        env = dict(os.environ, GLSHIM_SIMD=isa, GLSHIM_THREADS=str(threads))
        env.pop('GLSHIM_STATS', None)
        try:
            p = subprocess.run([a.replay, '--lib', a.lib, '--out', color, '--depth-out', depth, '--size', size, s],
                               capture_output=True, text=True, errors='replace', env=env, timeout=a.timeout)
            rc, err = p.returncode, p.stderr
        except subprocess.TimeoutExpired:
            rc, err = 'timeout', ''
        return job, rc, err, color, depth

    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for job, rc, err, color, depth in pool.map(run, jobs):
            results[job] = (rc, err, color, depth)

    failures = []
    failed_streams = set()
    pairs = sorted({(s, size) for s, size, _ in jobs})
    for s, size in pairs:
        brc, berr, bcolor, bdepth = results[(s, size, base_variant)]
        name = f'{stem(s)} {size}'
        if brc != 0:
            last = (berr.strip().splitlines() or [''])[-1]
            failures.append(f'{name}: scalar/1 thread: gls-replay exit {brc}: {last}')
            failed_streams.add(s)
            continue
        ok = True
        with open(bcolor, 'rb') as f:
            bc = f.read()
        with open(bdepth, 'rb') as f:
            bd = f.read()
        for v in variants:
            if v == base_variant:
                continue
            rc, err, color, depth = results[(s, size, v)]
            vname = f'{v[0]}/{v[1]} thread{"s" if v[1] > 1 else ""}'
            if rc != 0:
                last = (err.strip().splitlines() or [''])[-1]
                failures.append(f'{name}: {vname}: gls-replay exit {rc}: {last}')
                ok = False
                continue
            for what, base_bytes, base_path, path in (('colour', bc, bcolor, color), ('depth', bd, bdepth, depth)):
                with open(path, 'rb') as f:
                    if f.read() != base_bytes:
                        failures.append(f'{name}: {what} of {vname} differs from scalar/1 thread: '
                                        f'{describe_difference(base_path, path)} [{base_path} vs {path}]')
                        ok = False
        if not ok:
            failed_streams.add(s)
    # a stream counts as identical only if all its sizes are
    identical_streams = set(streams) - failed_streams

    for f in failures:
        print('FAIL ' + f)
    isa_text = '/'.join(isas)
    print(f'simd paths: {len(identical_streams)} streams identical across {isa_text} x threads 1/2/3 '
          f'({len(streams)} streams, {len(pairs)} stream x size pairs, {len(jobs)} runs, '
          f'{time.monotonic() - start:.1f} s; threads 3 with {isas[-1]})')
    if failures:
        print(f'simd paths: {len(failures)} differences; the images are in {a.out}')
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
