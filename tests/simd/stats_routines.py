#!/usr/bin/env python3
"""unit.stats_routines (issue 9, point 7): GLSHIM_STATS=1 names, for each
fragment routine that ran, its key in words with the fragment count, and a
stage the scene does not use does not change the routine.

Writes small call streams, replays them with gls-replay on our library under
GLSHIM_STATS=1 (64x64, GLSHIM_THREADS=1) and reads the "raster path ... N
fragments" lines of stderr:
  base          a full-window opaque quad (4096 fragments, depth<), then the
                left half again (2048 fragments) with SRC_ALPHA /
                ONE_MINUS_SRC_ALPHA blending and per-fragment GL_LINEAR fog;
  alpha_always  the same with GL_ALPHA_TEST enabled and glAlphaFunc(GL_ALWAYS):
                the same routine lines, the same counts, the same pixels;
  alpha_greater the same with glAlphaFunc(GL_GREATER, 0.1): another routine
                (shows that the comparison above can fail);
  fog_exp_zero  GL_EXP fog of density 0 is still fog: "fog exp/fragment".
Exit 0 when every check holds."""
import argparse
import os
import re
import subprocess
import sys

PROLOGUE = """@title GLSHIM_STATS routine names
glClearColor(0.1, 0.2, 0.3, 1)
glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glEnable(GL_DEPTH_TEST)
glDepthFunc(GL_LESS)
"""
OPAQUE = """glColor4f(0.8, 0.3, 0.2, 1)
glBegin(GL_QUADS)
  glVertex3f(-1, -1, 0)
  glVertex3f(1, -1, 0)
  glVertex3f(1, 1, 0)
  glVertex3f(-1, 1, 0)
glEnd()
"""
FOG_LINEAR = """glEnable(GL_FOG)
glHint(GL_FOG_HINT, GL_NICEST)
glFogi(GL_FOG_MODE, GL_LINEAR)
glFogf(GL_FOG_START, 0)
glFogf(GL_FOG_END, 2)
glFogfv(GL_FOG_COLOR, [0.9, 0.9, 0.9, 1])
"""
FOG_EXP_ZERO = """glEnable(GL_FOG)
glHint(GL_FOG_HINT, GL_NICEST)
glFogi(GL_FOG_MODE, GL_EXP)
glFogf(GL_FOG_DENSITY, 0)
"""
TRANSLUCENT = """glEnable(GL_BLEND)
glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
glColor4f(0.2, 0.4, 0.9, 0.5)
glBegin(GL_QUADS)
  glVertex3f(-1, -1, -0.5)
  glVertex3f(0, -1, -0.5)
  glColor4f(0.9, 0.4, 0.2, 0.6)
  glVertex3f(0, 1, -0.5)
  glVertex3f(-1, 1, -0.5)
glEnd()
"""
ALPHA_ALWAYS = "glEnable(GL_ALPHA_TEST)\nglAlphaFunc(GL_ALWAYS, 0.5)\n"
ALPHA_GREATER = "glEnable(GL_ALPHA_TEST)\nglAlphaFunc(GL_GREATER, 0.1)\n"

STREAMS = {
    'base': PROLOGUE + OPAQUE + FOG_LINEAR + TRANSLUCENT,
    'alpha_always': PROLOGUE + ALPHA_ALWAYS + OPAQUE + FOG_LINEAR + TRANSLUCENT,
    'alpha_greater': PROLOGUE + ALPHA_GREATER + OPAQUE + FOG_LINEAR + TRANSLUCENT,
    'fog_exp_zero': PROLOGUE + OPAQUE + FOG_EXP_ZERO + TRANSLUCENT,
}
PATH_LINE = re.compile(r'^\s*raster path (.*?)\s+(\d+) fragments\s*$')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--replay', required=True)
    ap.add_argument('--lib', required=True)
    ap.add_argument('--out', required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    failures = []

    def check(cond, text):
        if not cond:
            failures.append(text)
        return cond

    runs = {}
    for name, text in STREAMS.items():
        gls = os.path.join(a.out, name + '.gls')
        png = os.path.join(a.out, name + '.png')
        with open(gls, 'w') as f:
            f.write(text)
        env = dict(os.environ, GLSHIM_STATS='1', GLSHIM_THREADS='1')
        p = subprocess.run([a.replay, '--lib', a.lib, '--out', png, '--size', '64x64', gls],
                           capture_output=True, text=True, errors='replace', env=env, timeout=60)
        with open(os.path.join(a.out, name + '.stderr'), 'w') as f:
            f.write(p.stderr)
        if not check(p.returncode == 0, f'{name}: gls-replay exit {p.returncode}: {p.stderr.strip()[-500:]}'):
            continue
        paths = [(m.group(1), int(m.group(2))) for m in map(PATH_LINE.match, p.stderr.splitlines()) if m]
        with open(png, 'rb') as f:
            runs[name] = (paths, f.read(), p.stderr)
        print(f'{name}:')
        for route, n in paths:
            print(f'  {n:6d} fragments  {route}')

    if 'base' in runs:
        paths, _, err = runs['base']
        check(paths, 'base: no "raster path" line in the GLSHIM_STATS=1 output:\n' + err)
        blended = [(r, n) for r, n in paths if 'blend src_alpha/1-src_alpha' in r]
        if check(len(blended) == 1, f'base: expected one routine with "blend src_alpha/1-src_alpha", got {paths}'):
            r, n = blended[0]
            check('fog linear/fragment' in r, f'base: the blended routine does not say "fog linear/fragment": {r}')
            check('depth<' in r, f'base: the blended routine does not say "depth<": {r}')
            check(n == 2048, f'base: the blended, fogged half window is 32x64 = 2048 fragments, stats say {n}')
        opaque = [(r, n) for r, n in paths if 'blend' not in r]
        if check(len(opaque) == 1, f'base: expected one routine without blending, got {paths}'):
            r, n = opaque[0]
            check('depth<' in r and 'fog' not in r, f'base: the opaque routine should be depth< without fog: {r}')
            check(n == 4096, f'base: the opaque quad covers 64x64 = 4096 fragments, stats say {n}')
        check(sum(n for _, n in paths) == 4096 + 2048, f'base: {sum(n for _, n in paths)} fragments in all, not 6144')
    if 'base' in runs and 'alpha_always' in runs:
        check(runs['alpha_always'][0] == runs['base'][0],
              'GL_ALPHA_TEST with GL_ALWAYS changed the routines:\n  without: %s\n  with:    %s'
              % (runs['base'][0], runs['alpha_always'][0]))
        check(runs['alpha_always'][1] == runs['base'][1], 'GL_ALPHA_TEST with GL_ALWAYS changed the image')
    if 'base' in runs and 'alpha_greater' in runs:
        g = runs['alpha_greater'][0]
        check(g != runs['base'][0] and any('alpha>' in r for r, _ in g),
              f'glAlphaFunc(GL_GREATER) should name an alpha stage ("alpha>"): {g}')
    if 'fog_exp_zero' in runs:
        z = runs['fog_exp_zero'][0]
        check(any('fog exp/fragment' in r and 'blend src_alpha/1-src_alpha' in r for r, _ in z),
              f'GL_EXP fog of density 0 is still fog ("fog exp/fragment"): {z}')

    for f in failures:
        print('FAIL ' + f)
    print(f'stats routines: {len(failures)} failures' if failures else 'stats routines: all checks pass')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
