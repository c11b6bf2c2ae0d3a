#!/usr/bin/env python3
"""Writes the texture streams conformance/cases/tex_*.gls (issue 10 point 4).

Run from anywhere: python3 conformance/scripts/gen_tex_cases.py [NAME-PREFIX ...]
The generated streams are committed; this script is how they were written
(images and pixel-exact quads are tedious by hand). Each case's comment says
what it checks and why its geometry samples where it does.
"""
import sys

from texgen_lib import (Stream, arr, clear, pixel_ortho, quad, tex_params, teximage2d, palette4x4, checker, flat,
                        repeat_checker, solid, fmt_num)

ALL = []


def case(fn):
    ALL.append(fn)
    return fn


def bind_new(s, target='GL_TEXTURE_2D', name=1):
    if name == 1:
        s('glGenTextures(1, _)')
    s('glBindTexture(%s, %d)' % (target, name))


def distinct16():
    # texel (i, j): r = 17 i, g = 17 j, b = 255 on odd i + j: neighbours differ by 255 in blue.
    return [(17 * i, 17 * j, 255 if (i + j) % 2 else 0, 255) for j in range(16) for i in range(16)]


def distinct32():
    return [(8 * i, 8 * j, 255 if (i + j) % 2 else 0, 255) for j in range(32) for i in range(32)]


# ---------------------------------------------------------------- filters ---

@case
def filter_mag():
    for mag, other in (('NEAREST', 'LINEAR'), ('LINEAR', 'NEAREST')):
        s = Stream('tex_filter_mag_' + mag.lower(), 'a 4x4 texture magnified 8x with GL_%s (min filter %s)' % (mag, other), f'''
            GL 1.5 section 3.8.9 (magnification): a 4x4 texture on a quad covering exactly
            32x32 pixels, so each texel covers 8x8 pixels and pixel centres sit at
            texel coordinates i + (k + 0.5)/8, never on a texel boundary. With NEAREST
            every pixel shows one texel's colour; LINEAR blends neighbours (weights
            (k + 0.5)/8 - 0.5). The min filter is the other one, so using it instead
            shows. CLAMP_TO_EDGE keeps the outer texels from blending with the far side.
            Beside it, the same texture 1:1 (4x4 pixels, texel centres on pixel centres).''')
        clear(s)
        pixel_ortho(s)
        bind_new(s)
        tex_params(s, min_f='GL_' + other, mag_f='GL_' + mag, wrap_s='GL_CLAMP_TO_EDGE', wrap_t='GL_CLAMP_TO_EDGE')
        teximage2d(s, 4, 4, flat(palette4x4()))
        s('glEnable(GL_TEXTURE_2D)')
        quad(s, 8, 16, 40, 48)
        quad(s, 48, 30, 52, 34)
        s.write()


@case
def filter_min():
    s = Stream('tex_filter_min_nearest', 'a 16x16 texture minified 3x and 5x with GL_NEAREST (mag filter LINEAR)', '''
        GL 1.5 section 3.8.8 (minification), NEAREST: 16x16 texels of distinct colours
        (red 17 i, green 17 j, blue 255 where i + j is odd), texture coordinates 0..3 and
        0..5 over 16 pixels (REPEAT), so pixel x samples texel coordinate 3x + 1.5 or
        5x + 2.5: a texel centre. Every pixel must be exactly one texel; a LINEAR
        mistake blends blue to 127, a wrong texel flips blue.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_LINEAR', wrap_s='GL_REPEAT', wrap_t='GL_REPEAT')
    teximage2d(s, 16, 16, flat(distinct16()))
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 8, 8, 24, 24, 0, 0, 3, 3)
    quad(s, 32, 32, 48, 48, 0, 0, 5, 5)
    quad(s, 32, 8, 48, 24, 0, 0, 3, 5)
    s.write()

    s = Stream('tex_filter_min_linear', 'textures minified 2x with GL_LINEAR: pixel centres on texel corners (mag filter NEAREST)', '''
        GL 1.5 section 3.8.8, LINEAR minification at exactly 2x: a texture of 2N texels
        on N pixels puts every pixel centre on the corner of four texels, so LINEAR
        gives their mean exactly (weights 1/2, 1/2). Left: a 64x64 one-texel
        black/white checkerboard on 32x32 pixels becomes uniform grey (NEAREST would
        keep a checkerboard). Right: 32x32 distinct texels (red 8 i, green 8 j, blue 255
        on odd i + j) on 16x16 pixels: blue 127.5 everywhere, red and green ramps.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    tex_params(s, min_f='GL_LINEAR', mag_f='GL_NEAREST')
    teximage2d(s, 64, 64, repeat_checker(64, 64, 1, (255, 255, 255, 255), (0, 0, 0, 255)))
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 4, 16, 36, 48)
    s('glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_LINEAR', mag_f='GL_NEAREST')
    teximage2d(s, 32, 32, flat(distinct32()))
    quad(s, 42, 24, 58, 40)
    s.write()


@case
def filter_switchover():
    s = Stream('tex_filter_switchover_c', 'the minification/magnification switch-over c = 0.5 for MAG LINEAR with MIN NEAREST_MIPMAP_NEAREST', xfail=[
        'Mesa 22.3.6 (llvmpipe and softpipe) switches to minification at lambda > 0 for every filter pair: at lambda 0.32 the left '
        'quad shows what MIN_FILTER NEAREST shows (measured), where GL 1.5 section 3.8.9 sets c = 0.5 for MAG_FILTER LINEAR with '
        'MIN_FILTER NEAREST_MIPMAP_NEAREST, so the quad is magnified: LINEAR on level 0'], comment='''
        GL 1.5 section 3.8.9: lambda <= c is magnification, and c = 0.5 when the mag
        filter is LINEAR and the min filter NEAREST_MIPMAP_NEAREST (else c = 0). Left:
        a 16x16 texture (distinct texels) scaled by 1/1.25 (lambda = log2 1.25 = 0.32):
        0 < lambda <= 0.5, so magnification: LINEAR on level 0. With c = 0 it would be
        NEAREST on level 0. Pixel centres fall at texel fractions .125/.375/.625/.875.
        Right: lambda = 1.32 (scale 1/2.5): minification, level 1 (NEAREST, solid
        level colours). Lower left: magnified 1.25x, LINEAR.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST_MIPMAP_NEAREST', mag_f='GL_LINEAR')
    teximage2d(s, 16, 16, flat(distinct16()))
    for lvl, (w, c) in enumerate(((8, (255, 128, 0, 255)), (4, (0, 200, 255, 255)), (2, (255, 0, 200, 255)),
                                  (1, (255, 255, 255, 255))), start=1):
        teximage2d(s, w, w, solid(w, w, c), level=lvl)
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 4, 32, 20, 48, 0, 0, 1.25, 1.25)
    quad(s, 36, 32, 52, 48, 0, 0, 2.5, 2.5)
    quad(s, 4, 4, 24, 24, 0, 0, 1, 1)
    s.write()


# ------------------------------------------------------------------ wraps ---

WRAPS = [('repeat', 'GL_REPEAT'), ('clamp', 'GL_CLAMP'), ('clamp_to_edge', 'GL_CLAMP_TO_EDGE'),
         ('clamp_to_border', 'GL_CLAMP_TO_BORDER'), ('mirrored_repeat', 'GL_MIRRORED_REPEAT')]


@case
def wraps():
    for short, wrap in WRAPS:
        for filt in ('NEAREST', 'LINEAR'):
            for border_colour in ((False, True) if short in ('clamp', 'clamp_to_border') else (False,)):
                name = 'tex_wrap_%s_%s%s' % (short, filt.lower(), '_bordercolor' if border_colour else '')
                s = Stream(name, '%s with %s, texture coordinates -1..2%s' % (wrap, filt, ', border colour (0.2, 0.4, 0.9, 0.6)' if border_colour else ''), f'''
                    GL 1.5 section 3.8.7 (texture wrap modes) with the {filt} filter (3.8.8): a 4x4
                    texture of 16 distinct colours on a 48x48-pixel quad with s and t from -1 to
                    2, so each texel covers 4x4 pixels and pixel centres never fall on a texel
                    boundary. The mode applies outside [0, 1]: REPEAT tiles, MIRRORED_REPEAT
                    mirrors every other tile, CLAMP_TO_EDGE stretches the edge texels, CLAMP
                    clamps to [0, 1] so LINEAR blends the edge with the border colour,
                    CLAMP_TO_BORDER shows the border colour outside.''' + (
                    ' The border colour is set, and blending shows its alpha.' if border_colour else
                    ' The border colour is the initial (0, 0, 0, 0).'))
                clear(s, 0.3, 0.3, 0.3)
                pixel_ortho(s)
                bind_new(s)
                tex_params(s, min_f='GL_' + filt, mag_f='GL_' + filt, wrap_s=wrap, wrap_t=wrap)
                if border_colour:
                    s('glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [0.2 0.4 0.9 0.6])')
                    s('glEnable(GL_BLEND)', 'glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)')
                teximage2d(s, 4, 4, flat(palette4x4()))
                s('glEnable(GL_TEXTURE_2D)')
                quad(s, 8, 8, 56, 56, -1, -1, 2, 2)
                s.write()
    # Different modes in s and t.
    s = Stream('tex_wrap_mixed_s_t', 'wrap modes differ in s and t: MIRRORED_REPEAT in s, CLAMP_TO_EDGE in t', '''
        GL 1.5 section 3.8.7: TEXTURE_WRAP_S and TEXTURE_WRAP_T apply separately. A 4x4
        texture, coordinates -1..2 in both, NEAREST; then the other way round (REPEAT in
        s, CLAMP_TO_BORDER in t with a border colour) in a second texture.''')
    clear(s, 0.3, 0.3, 0.3)
    pixel_ortho(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST', wrap_s='GL_MIRRORED_REPEAT', wrap_t='GL_CLAMP_TO_EDGE')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 4, 8, 28, 56, -1, -1, 2, 2)
    s('glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST', wrap_s='GL_REPEAT', wrap_t='GL_CLAMP_TO_BORDER')
    s('glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [1 0.5 0 1])')
    teximage2d(s, 4, 4, flat(palette4x4()))
    quad(s, 36, 8, 60, 56, -1, -1, 2, 2)
    s.write()


BORDER_RING = (40, 200, 90, 255)
MESA_BORDER = ('Mesa 22.3.6 (st/mesa strips texture borders at upload for its gallium drivers, llvmpipe and softpipe alike) '
               'discards the border texels of a border-1 image and samples the border colour (magenta here) in their '
               'place, where GL 1.5 sections 3.8.7 and 3.8.8 make CLAMP and CLAMP_TO_BORDER sample the border texels')


def bordered_6x6():
    pal = palette4x4()
    rows = []
    for j in range(6):
        for i in range(6):
            if 0 < i < 5 and 0 < j < 5:
                rows.append(pal[(j - 1) * 4 + (i - 1)])
            else:
                rows.append((220, 220, 40 * ((i + j) % 2), 255) if (i, j) in ((0, 0), (5, 0), (0, 5), (5, 5)) else BORDER_RING)
    return rows


@case
def borders():
    for short, wrap, filt in (('clamp_linear', 'GL_CLAMP', 'GL_LINEAR'), ('clamp_to_border_nearest', 'GL_CLAMP_TO_BORDER', 'GL_NEAREST'),
                              ('clamp_to_border_linear', 'GL_CLAMP_TO_BORDER', 'GL_LINEAR'),
                              ('clamp_to_edge_linear', 'GL_CLAMP_TO_EDGE', 'GL_LINEAR'), ('repeat_linear', 'GL_REPEAT', 'GL_LINEAR')):
        xf = [MESA_BORDER] if short in ('clamp_linear', 'clamp_to_border_nearest', 'clamp_to_border_linear') else None
        s = Stream('tex_border_' + short, 'a texture with a one-texel border (border = 1), %s, %s, coordinates -1..2' % (wrap, filt), xfail=xf, comment=f'''
            GL 1.5 section 3.8.1 and 3.8.7: glTexImage2D with border 1 takes a 6x6 image whose
            outer ring is the border (green, corners yellow) around the 4x4 image. The border
            texels stand in for the border colour (which is set to magenta and must not
            show): CLAMP with LINEAR blends the edge texels with the border texels,
            CLAMP_TO_BORDER samples the border texels outside [0, 1], CLAMP_TO_EDGE and
            REPEAT never reach the border.''')
        clear(s, 0.3, 0.3, 0.3)
        pixel_ortho(s)
        bind_new(s)
        tex_params(s, min_f=filt, mag_f=filt, wrap_s=wrap, wrap_t=wrap)
        s('glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, [1 0 1 1])')
        teximage2d(s, 6, 6, flat(bordered_6x6()), border=1)
        s('glEnable(GL_TEXTURE_2D)')
        quad(s, 8, 8, 56, 56, -1, -1, 2, 2)
        s.write()



# ---------------------------------------------------------------- mipmaps ---

LEVEL_COLOURS = [(255, 0, 0), (255, 160, 0), (255, 255, 0), (0, 220, 0), (0, 200, 255), (0, 0, 255), (200, 0, 255)]


def level_image(level, size=64, cells=True):
    """Level `level` of a size x size chain: 4x4 cells of its colour and 60% of it."""
    w = size >> level
    c = LEVEL_COLOURS[level]
    dark = tuple(int(v * 0.6) for v in c)
    if not cells or w < 4:
        return solid(w, w, c + (255,)) if (w < 2 or not cells) else flat(checker(w, w, 1, c + (255,), dark + (255,)))
    return repeat_checker(w, w, w // 4, c + (255,), dark + (255,))


def mip_chain(s, size=64, levels=None, cells=True, target='GL_TEXTURE_2D'):
    n = size.bit_length()
    for lvl in (levels if levels is not None else range(n)):
        w = size >> lvl
        teximage2d(s, w, w, level_image(lvl, size, cells), level=lvl, target=target)


LEVEL_NOTE = ('levels 0..6 of a 64x64 texture in distinct colours (red, orange, yellow, green, cyan, blue, '
              'purple), each in 4x4 cells of the colour and 60% of it')


def receding_plane(s, tex_scale=4.3, half_width=60, far=-12):
    s('glMatrixMode(GL_PROJECTION)', 'glLoadIdentity()', 'glFrustum(-0.5*$ASPECT, 0.5*$ASPECT, -0.5, 0.5, 1, 60)',
      'glMatrixMode(GL_MODELVIEW)', 'glLoadIdentity()')
    s('glBegin(GL_QUADS)')
    w = half_width
    for (x, z, u, v) in ((-w, -1.5, -3, 0), (w, -1.5, 3, 0), (w, far, 3, tex_scale), (-w, far, -3, tex_scale)):
        s('  glTexCoord2f(%s, %s)' % (fmt_num(u), fmt_num(v)), '  glVertex3f(%s, -1.2, %s)' % (fmt_num(x), fmt_num(z)))
    s('glEnd()')


# Measured with screen-aligned quads at rho = 1.1, 1.25, 1.5, 1.75 between a black level 0 and
# a white level 1 (LINEAR_MIPMAP_LINEAR): llvmpipe gives 26, 72, 143, 195, softpipe 36, 82, 149,
# 206, 255 * log2(rho) = 35, 82, 149, 206.
LLVMPIPE_LOG2 = ('Mesa 22.3.6 llvmpipe computes lambda with a piecewise approximation of log2: between two mipmap levels '
                 'it blends up to 11/255 less of the smaller level than log2(rho) gives (at rho = 1.1, 1.25, 1.5, 1.75 '
                 'it blends 26, 72, 143, 195 of 255 where 255 log2(rho) is 35, 82, 149, 206; softpipe gives 36, 82, 149, '
                 '206), i.e. a scale factor below max(m_u, m_v), the least GL 1.5 section 3.8.8 allows; the '
                 'tex_mip_select_* and tex_mip_*lod* cases check MIPMAP_LINEAR at exact lambdas instead')

MIN_FILTERS = ['NEAREST_MIPMAP_NEAREST', 'LINEAR_MIPMAP_NEAREST', 'NEAREST_MIPMAP_LINEAR', 'LINEAR_MIPMAP_LINEAR']


@case
def mip_planes():
    for f in MIN_FILTERS:
        # *_MIPMAP_NEAREST pass: the level of detail from the differences over
        # each 2x2 quad, whole quads computed (fragment/routine.cpp), as llvmpipe.
        xf = [LLVMPIPE_LOG2] if f.endswith('MIPMAP_LINEAR') else []
        s = Stream('tex_mip_plane_' + f.lower(), 'a receding plane mipmapped with GL_%s' % f, xfail=xf, comment=f'''
            GL 1.5 section 3.8.8 (mipmapping): a floor plane from z = -1.5 to -12 under a
            perspective projection, wider than the view (x -60..60, s -3..3) and t 0..4.3 along
            it, with {LEVEL_NOTE}.
            The level of detail grows with distance, so the bands of level colours show
            which level each pixel uses; {f} picks the nearest level or blends two,
            filtering within a level with NEAREST or LINEAR. s changes slowly across the
            plane, so the t derivatives dominate and the formulas for rho the spec allows
            (the exact one and its approximations within the bounds of 3.8.8) agree within a
            pixel of the level boundaries.''')
        clear(s)
        bind_new(s)
        tex_params(s, min_f='GL_' + f, mag_f='GL_NEAREST')
        mip_chain(s)
        s('glEnable(GL_TEXTURE_2D)')
        receding_plane(s)
        s.write()


def scaled_quads(s, rhos, size=64, n=12, y=4, x0=4, gap=3, per_row=4, **kw):
    """Quads of n x n pixels showing a texture of `size` texels at scale factor rho each."""
    for k, rho in enumerate(rhos):
        x = x0 + (k % per_row) * (n + gap)
        yy = y + (k // per_row) * (n + gap)
        span = n * rho / size
        quad(s, x, yy, x + n, yy + n, 0, 0, span, span)


@case
def mip_select():
    for f in MIN_FILTERS:
        linear_mip = f.endswith('MIPMAP_LINEAR')
        if linear_mip:
            rhos = [1, 2, 4, 8, 16, 32, 0.5, 64]
            why = ('The scale factors are exact powers of two (rho = 1, 2 ... 32, lambda an integer) and '
                   'TEXTURE_LOD_BIAS is 0.5, so every quad blends levels k and k+1 with weights exactly '
                   '1/2 (lambda = k + 0.5). The quad at rho 1/2 is magnified (level 0 only); at rho 64, lambda 6.5 '
                   'clamps to the last level.')
        else:
            rhos = [1.2, 2.4, 4.8, 9.6, 19.2, 38.4, 0.5, 76.8]
            why = ('The scale factors are rho = 1.2 * 2^k (lambda = k + 0.26), well inside level k\'s '
                   'interval, so each quad shows level k only. The quad at rho 1/2 is magnified (level 0); '
                   'at rho 76.8 the last level.')
        s = Stream('tex_mip_select_' + f.lower(), 'level selection at exact scale factors with GL_%s' % f, f'''
            GL 1.5 section 3.8.8: screen-aligned quads of 12x12 pixels showing the {LEVEL_NOTE} at
            known scale factors, the same in x and y, so every formula for rho the spec allows gives
            the same lambda. {why}''')
        clear(s)
        pixel_ortho(s)
        bind_new(s)
        tex_params(s, min_f='GL_' + f, mag_f='GL_NEAREST')
        if linear_mip:
            s('glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.5)')
        mip_chain(s)
        s('glEnable(GL_TEXTURE_2D)')
        scaled_quads(s, rhos)
        s.write()


POW2_RHOS = [0.5, 1, 2, 4, 8, 16, 32, 64]


@case
def mip_lod_controls():
    def base(name, title, comment, params, rhos=POW2_RHOS, filt='GL_NEAREST_MIPMAP_NEAREST', levels=None, extra=None):
        s = Stream(name, title, comment)
        clear(s)
        pixel_ortho(s)
        bind_new(s)
        tex_params(s, min_f=filt, mag_f='GL_NEAREST')
        for p in params:
            s(p)
        mip_chain(s, levels=levels)
        s('glEnable(GL_TEXTURE_2D)')
        if extra:
            for e in extra:
                s(e)
        scaled_quads(s, rhos)
        s.write()

    common = ('Screen-aligned 12x12-pixel quads at scale factors rho = 1/2, 1, 2, 4 ... 64 (lambda = -1, 0, 1 ... 6, '
              'exact in every rho formula the spec allows), ' + LEVEL_NOTE + '.')
    base('tex_mip_min_lod', 'GL_TEXTURE_MIN_LOD 2.5 and MAX_LOD 4 clamp lambda (NEAREST_MIPMAP_NEAREST)', f'''
        GL 1.5 section 3.8.8 (1.2 LOD clamping): lambda is clamped to [MIN_LOD, MAX_LOD] =
        [2.3, 4]. {common} The clamped lambda also decides minification (lambda <= c is
        magnification), so even the rho = 1/2 quad is minified. Levels by quad
        (d = ceil(lambda + 1/2) - 1): 2, 2, 2, 2, 3, 4, 4, 4.''', ['glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 2.3)',
                              'glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 4)'])
    base('tex_mip_max_lod_linear', 'GL_TEXTURE_MAX_LOD 1.5 with LINEAR_MIPMAP_LINEAR: an even blend of levels 1 and 2', f'''
        GL 1.5 section 3.8.8: MAX_LOD 1.5 clamps lambda of the far quads to 1.5, an even blend of
        levels 1 and 2; MIN_LOD 0.5 lifts the rho = 1 quad to lambda 0.5 (levels 0 and 1 evenly).
        {common}''', ['glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.5)',
                     'glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.5)'], filt='GL_LINEAR_MIPMAP_LINEAR')
    base('tex_mip_base_level', 'GL_TEXTURE_BASE_LEVEL 2: lambda counts from level 2, levels 0 and 1 unused', f'''
        GL 1.5 section 3.8.8 (1.2): with BASE_LEVEL 2 the scale factor is measured against
        level 2 (16x16), lambda 0 selects level 2 and higher lambda count from there: with
        rho measured in level-0 texels as below (1/2 ... 64, so 1/8 ... 16 in level-2 texels),
        the quads show levels 2, 2, 2, 2 (magnified: the base level), 3, 4, 5, 6. Levels 0 and 1 are never used. {common}''',
         ['glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2)'])
    base('tex_mip_max_level', 'GL_TEXTURE_MAX_LEVEL 3: the chain ends at level 3 (levels 4..6 undefined)', f'''
        GL 1.5 sections 3.8.8 and 3.8.10 (1.2): with MAX_LEVEL 3 only levels 0..3 must exist for
        completeness (levels 4 to 6 are never specified) and lambda beyond 3 uses level 3.
        {common}''', ['glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3)'], levels=range(4))
    base('tex_mip_base_max_level_linear', 'BASE_LEVEL 1, MAX_LEVEL 4 with LINEAR_MIPMAP_LINEAR, only levels 1..4 specified', f'''
        GL 1.5 sections 3.8.8 and 3.8.10: levels below BASE_LEVEL need not exist; with
        BASE_LEVEL 1 and MAX_LEVEL 4 only levels 1..4 are given and the texture is complete.
        LOD_BIAS 0.5 makes every minified quad an even blend of two levels (1+2, 2+3, 3+4) and
        beyond 4 level 4 alone. {common}''',
         ['glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1)', 'glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 4)',
          'glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.5)'], filt='GL_LINEAR_MIPMAP_LINEAR', levels=range(1, 5))
    base('tex_mip_lod_bias_object', 'the texture object\'s GL_TEXTURE_LOD_BIAS 2 (1.4) shifts the level by two', f'''
        GL 1.4/1.5 section 3.8.8: lambda' = log2(rho) + TEXTURE_LOD_BIAS of the object; bias 2
        moves each minified quad two levels further (the rho = 1 quad, lambda 0 without bias, now
        shows level 2; the magnified rho 1/2 quad becomes minified too, lambda 1). {common}''',
         ['glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 2)'])
    base('tex_mip_lod_bias_env', 'the texture unit\'s bias glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1)', f'''
        GL 1.4/1.5 section 3.8.8: the unit's TEXTURE_LOD_BIAS (texture environment target
        TEXTURE_FILTER_CONTROL) adds to lambda like the object's: every quad one level further.
        {common}''', [], extra=['glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1)'])
    base('tex_mip_lod_bias_sum', 'object bias -1 plus unit bias 2.5 with LINEAR_MIPMAP_LINEAR: lambda + 1.5', f'''
        GL 1.4/1.5 section 3.8.8: both biases add: -1 (object) + 2.5 (unit) = 1.5, so each quad
        blends levels k+1 and k+2 evenly. {common}''', ['glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -1)'],
         filt='GL_LINEAR_MIPMAP_LINEAR', extra=['glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 2.5)'])


@case
def mip_generate():
    s = Stream('tex_generate_mipmap', 'GL_GENERATE_MIPMAP (1.4): levels made from level 0, again after glTexSubImage2D', f'''
        GL 1.4/1.5 section 3.8.8 (automatic mipmap generation): with GENERATE_MIPMAP true, a
        change of level 0 recomputes levels 1..6. Level 0 is 64x64 in four solid quadrants, so
        every reasonable reduction (the spec suggests a box filter) gives the same quadrants at
        every level down to 2x2. Then glTexSubImage2D rewrites the upper-right quadrant
        (white): the levels follow. Quads at rho = 1.2 * 2^k (levels 0..5, NEAREST_MIPMAP_NEAREST).
        A second texture without GENERATE_MIPMAP and only level 0 is incomplete (the quad on the
        right shows its untextured orange).''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST_MIPMAP_NEAREST', mag_f='GL_NEAREST')
    s('glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE)')
    q = [(200, 30, 30, 255), (30, 200, 30, 255), (30, 30, 200, 255), (200, 200, 30, 255)]
    img = '[repeat(32, repeat(32, %s) repeat(32, %s))\n repeat(32, repeat(32, %s) repeat(32, %s))]' % tuple(
        ' '.join(map(str, c)) for c in q)
    teximage2d(s, 64, 64, img)
    s('glTexSubImage2D(GL_TEXTURE_2D, 0, 32, 32, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, [repeat(1024, 255 255 255 255)])')
    s('glEnable(GL_TEXTURE_2D)')
    scaled_quads(s, [1.2, 2.4, 4.8, 9.6, 19.2, 38.4], per_row=3, n=16, gap=4)
    s('glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_NEAREST_MIPMAP_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 64, 64, img)
    s('glColor3f(1, 0.5, 0)')
    quad(s, 4, 46, 16, 58)
    s.write()


@case
def incomplete():
    cases = [
        ('tex_incomplete_default_min_filter', 'only level 0 with the initial min filter NEAREST_MIPMAP_LINEAR: texturing is off',
         '''A texture with only level 0 and the initial TEXTURE_MIN_FILTER (NEAREST_MIPMAP_LINEAR)
         is not mipmap complete (3.8.10), so the unit behaves as if texturing were disabled
         (3.8.15): the quad shows its own colour (orange). The second quad, with MIN_FILTER LINEAR,
         is textured.''', None),
        ('tex_incomplete_missing_level', 'a mipmap chain missing its 1x1 level: the unit is disabled',
         '''Levels 0..5 of a 64x64 texture but no level 6: not complete (3.8.10), texturing disabled
         for the unit (3.8.15): orange quads. The second texture has every level.''', range(6)),
        ('tex_incomplete_wrong_level_size', 'a mipmap level of the wrong size: the unit is disabled',
         '''Level 2 is 8x8 instead of 16x16: the chain is not complete (3.8.10), texturing is
         disabled for the unit (3.8.15): orange quads; the second, complete texture is drawn.''', 'size'),
        ('tex_incomplete_format_mismatch', 'a mipmap level of another internal format: the unit is disabled',
         '''Level 3 is GL_LUMINANCE while the others are GL_RGBA: the levels must share an
         internal format (3.8.10), so the texture is incomplete and the unit disabled (3.8.15):
         orange quads; the second, complete texture is drawn.''', 'format'),
    ]
    for name, title, comment, how in cases:
        s = Stream(name, title, 'GL 1.5 sections 3.8.10 and 3.8.15. ' + comment)
        clear(s)
        pixel_ortho(s)
        s('glGenTextures(2, _)', 'glBindTexture(GL_TEXTURE_2D, 1)')
        if how is None:
            teximage2d(s, 4, 4, flat(palette4x4()))
        else:
            tex_params(s, min_f='GL_NEAREST_MIPMAP_NEAREST', mag_f='GL_NEAREST')
            if how == 'size' or how == 'format':
                for lvl in range(7):
                    w = 64 >> lvl
                    if how == 'size' and lvl == 2:
                        teximage2d(s, 8, 8, level_image(3), level=2)
                    elif how == 'format' and lvl == 3:
                        teximage2d(s, 8, 8, '[repeat(64, 128)]', level=3, internal='GL_LUMINANCE', fmt='GL_LUMINANCE')
                    else:
                        teximage2d(s, w, w, level_image(lvl), level=lvl)
            else:
                mip_chain(s, levels=how)
        s('glEnable(GL_TEXTURE_2D)', 'glColor3f(1, 0.5, 0)')
        scaled_quads(s, [1.2, 4.8, 19.2] if how is not None else [0.5], n=14, y=8)
        s('glBindTexture(GL_TEXTURE_2D, 2)', 'glColor3f(1, 1, 1)')
        if how is None:
            tex_params(s, min_f='GL_LINEAR')
            teximage2d(s, 4, 4, flat(palette4x4()))
            scaled_quads(s, [0.5], n=14, y=36)
        else:
            tex_params(s, min_f='GL_NEAREST_MIPMAP_NEAREST', mag_f='GL_NEAREST')
            mip_chain(s)
            scaled_quads(s, [1.2, 4.8, 19.2], n=14, y=36)
        s.write()


# ---------------------------------------------------------------- formats ---

def alpha_backdrop(s):
    """A backdrop of four vertical bars under blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA), so alpha shows."""
    for k, c in enumerate(('0.9 0.9 0.9', '0.1 0.1 0.1', '0.2 0.6 0.2', '0.6 0.2 0.6')):
        s('glColor3f(%s)' % c.replace(' ', ', '), 'glRectf(%d, 0, %d, $H)' % (16 * k, 16 * k + 16))
    s('glColor3f(1, 1, 1)', 'glEnable(GL_BLEND)', 'glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)')


# 16 texel values 0..255 in steps of 17 (exact at 4 bits and more), per component, different per channel.
def vals(k, n):
    return [[(17 * ((3 * i + 5 * c + k) % 16)) for c in range(n)] for i in range(16)]


BASE_FORMATS = [('alpha', 'GL_ALPHA', 1), ('luminance', 'GL_LUMINANCE', 1), ('luminance_alpha', 'GL_LUMINANCE_ALPHA', 2),
                ('intensity', 'GL_INTENSITY', 1), ('rgb', 'GL_RGB', 3), ('rgba', 'GL_RGBA', 4)]


@case
def formats_base():
    for short, fmt, n in BASE_FORMATS:
        ext = 'GL_LUMINANCE' if fmt == 'GL_INTENSITY' else fmt
        s = Stream('tex_fmt_' + short, 'base internal format %s (4x4 texels, MODULATE, blended over bars)' % fmt, f'''
            GL 1.5 section 3.8.1, table 3.15: how the components of the external data become the
            texture's R, G, B, A for internal format {fmt} (INTENSITY is given as LUMINANCE data:
            I = the luminance, used for R, G, B and A). 16 texels of distinct values in steps of
            17, NEAREST on 32x32 pixels (8x8 per texel), MODULATE with the colour (1, 0.8, 0.6, 0.9):
            table 3.18 (Cf * Ct, Af * At; a format without alpha keeps Af, one without colour keeps Cf).
            Blending over light, dark and coloured bars makes the resulting alpha visible.''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        bind_new(s)
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        data = [c for px in vals(1, n) for c in px]
        teximage2d(s, 4, 4, data, internal=fmt, fmt=ext)
        s('glEnable(GL_TEXTURE_2D)', 'glColor4f(1, 0.8, 0.6, 0.9)')
        quad(s, 16, 16, 48, 48)
        s.write()


def exact_bits(bits, k):
    """An 8-bit value exactly representable with `bits` bits (round trip 8 -> bits -> 8 within 1)."""
    m = (1 << bits) - 1
    return int(round((k % (m + 1)) * 255.0 / m))


SIZED = [('rgb5', 'GL_RGB5', 'GL_RGB', (5, 5, 5)), ('rgba4', 'GL_RGBA4', 'GL_RGBA', (4, 4, 4, 4)),
         ('r3_g3_b2', 'GL_R3_G3_B2', 'GL_RGB', (3, 3, 2)), ('rgb5_a1', 'GL_RGB5_A1', 'GL_RGBA', (5, 5, 5, 1)),
         ('rgb10_a2', 'GL_RGB10_A2', 'GL_RGBA', (8, 8, 8, 2)), ('rgba8', 'GL_RGBA8', 'GL_RGBA', (8, 8, 8, 8)),
         ('rgb4', 'GL_RGB4', 'GL_RGB', (4, 4, 4)), ('luminance4_alpha4', 'GL_LUMINANCE4_ALPHA4', 'GL_LUMINANCE_ALPHA', (4, 4)),
         ('alpha8_luminance8_intensity8', None, None, None)]


@case
def formats_sized():
    for short, internal, fmt, bits in SIZED:
        if internal is None:
            s = Stream('tex_fmt_sized_' + short, 'sized internal formats GL_ALPHA8, GL_LUMINANCE8, GL_INTENSITY8, GL_LUMINANCE8_ALPHA8', '''
                GL 1.5 section 3.8.1, table 3.16: the sized variants of the one- and two-component
                base formats behave as their base formats (ALPHA, LUMINANCE, INTENSITY,
                LUMINANCE_ALPHA). Four 4x4 textures on 16x16-pixel quads, MODULATE with
                (1, 0.8, 0.6, 0.9), blended over bars.''')
            clear(s)
            pixel_ortho(s)
            alpha_backdrop(s)
            s('glGenTextures(4, _)', 'glEnable(GL_TEXTURE_2D)', 'glColor4f(1, 0.8, 0.6, 0.9)')
            for k, (intf, ext, n) in enumerate((('GL_ALPHA8', 'GL_ALPHA', 1), ('GL_LUMINANCE8', 'GL_LUMINANCE', 1),
                                                ('GL_INTENSITY8', 'GL_LUMINANCE', 1), ('GL_LUMINANCE8_ALPHA8', 'GL_LUMINANCE_ALPHA', 2))):
                s('glBindTexture(GL_TEXTURE_2D, %d)' % (k + 1))
                tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
                teximage2d(s, 4, 4, [c for px in vals(k, n) for c in px], internal=intf, fmt=ext)
                x, y = 8 + 28 * (k % 2), 8 + 28 * (k // 2)
                quad(s, x, y, x + 16, y + 16)
            s.write()
            continue
        s = Stream('tex_fmt_sized_' + short, 'sized internal format %s (values exact at its component sizes)' % internal, f'''
            GL 1.5 section 3.8.1, table 3.16: {internal} asks for components of {', '.join(map(str, bits))} bits;
            the GL may store more. The texel values are chosen exactly representable at those
            sizes (k * 255 / (2^bits - 1)), so any storage of at least the requested resolution
            gives the same colours (to rounding). NEAREST, 8x8 pixels per texel, MODULATE with
            (1, 1, 1, 0.9), blended over bars.''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        bind_new(s)
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        n = len(fmt_components(fmt))
        data = [exact_bits(bits[c], 3 * i + 5 * c + 1) for i in range(16) for c in range(n)]
        teximage2d(s, 4, 4, data, internal=internal, fmt=fmt)
        s('glEnable(GL_TEXTURE_2D)', 'glColor4f(1, 1, 1, 0.9)')
        quad(s, 16, 16, 48, 48)
        s.write()


def fmt_components(fmt):
    return {'GL_RGB': 'RGB', 'GL_RGBA': 'RGBA', 'GL_BGR': 'BGR', 'GL_BGRA': 'BGRA', 'GL_LUMINANCE_ALPHA': 'LA',
            'GL_LUMINANCE': 'L', 'GL_ALPHA': 'A'}[fmt]


# Packed types: (name, GL type, format, field widths from the most significant bit, component order of the fields).
PACKED = [
    ('ubyte_3_3_2', 'GL_UNSIGNED_BYTE_3_3_2', 'GL_RGB', 8, [(7, 3), (4, 3), (1, 2)]),
    ('ubyte_2_3_3_rev', 'GL_UNSIGNED_BYTE_2_3_3_REV', 'GL_RGB', 8, [(2, 3), (5, 3), (7, 2)]),
    ('ushort_5_6_5', 'GL_UNSIGNED_SHORT_5_6_5', 'GL_RGB', 16, [(15, 5), (10, 6), (4, 5)]),
    ('ushort_5_6_5_rev', 'GL_UNSIGNED_SHORT_5_6_5_REV', 'GL_RGB', 16, [(4, 5), (10, 6), (15, 5)]),
    ('ushort_4_4_4_4', 'GL_UNSIGNED_SHORT_4_4_4_4', 'GL_RGBA', 16, [(15, 4), (11, 4), (7, 4), (3, 4)]),
    ('ushort_4_4_4_4_rev', 'GL_UNSIGNED_SHORT_4_4_4_4_REV', 'GL_RGBA', 16, [(3, 4), (7, 4), (11, 4), (15, 4)]),
    ('ushort_5_5_5_1', 'GL_UNSIGNED_SHORT_5_5_5_1', 'GL_RGBA', 16, [(15, 5), (10, 5), (5, 5), (0, 1)]),
    ('ushort_1_5_5_5_rev_bgra', 'GL_UNSIGNED_SHORT_1_5_5_5_REV', 'GL_BGRA', 16, [(4, 5), (9, 5), (14, 5), (15, 1)]),
    ('uint_8_8_8_8', 'GL_UNSIGNED_INT_8_8_8_8', 'GL_RGBA', 32, [(31, 8), (23, 8), (15, 8), (7, 8)]),
    ('uint_8_8_8_8_rev_bgra', 'GL_UNSIGNED_INT_8_8_8_8_REV', 'GL_BGRA', 32, [(7, 8), (15, 8), (23, 8), (31, 8)]),
    ('uint_10_10_10_2', 'GL_UNSIGNED_INT_10_10_10_2', 'GL_RGBA', 32, [(31, 10), (21, 10), (11, 10), (1, 2)]),
    ('uint_2_10_10_10_rev', 'GL_UNSIGNED_INT_2_10_10_10_REV', 'GL_RGBA', 32, [(9, 10), (19, 10), (29, 10), (31, 2)]),
]


@case
def formats_packed():
    for short, typ, fmt, size, fields in PACKED:
        comps = fmt_components(fmt)
        s = Stream('tex_type_' + short, 'packed pixel type %s with format %s' % (typ, fmt), f'''
            GL 1.5 section 3.6.4 (packed pixels, tables 3.8-3.11) as used by glTexImage2D (3.8.1):
            each texel is one {size}-bit value whose bit fields, from the most significant, are the
            components of {fmt} in order (the _REV types from the least significant). 16 texels
            of distinct field values (every field takes values spread over its range), NEAREST on
            32x32 pixels, internal format RGBA, MODULATE with (1, 1, 1, 0.9) blended over bars
            (alpha shows). A wrong field order or width changes the colours.''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        bind_new(s)
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        words = []
        for i in range(16):
            w = 0
            for c, (hi_or_lo, width) in enumerate(fields):
                m = (1 << width) - 1
                v = (3 * i + 5 * c + 1) * (m + 1) // 16 % (m + 1) if width > 4 else (3 * i + 5 * c + 1) % (m + 1)
                if 'REV' in typ:
                    shift = hi_or_lo - width + 1  # fields listed by their top bit
                else:
                    shift = hi_or_lo - width + 1
                w |= v << shift
            words.append(w)
        teximage2d(s, 4, 4, words, internal='GL_RGBA', fmt=fmt, typ=typ, per_line=8)
        s('glEnable(GL_TEXTURE_2D)', 'glColor4f(1, 1, 1, 0.9)')
        quad(s, 16, 16, 48, 48)
        s.write()


PLAIN_TYPES = [('byte', 'GL_BYTE', lambda k: [-128, 127, 64, -1, 0, 32, 100, 96][k % 8]),
               ('ubyte_bgr', 'GL_UNSIGNED_BYTE', None), ('ubyte_bgra', 'GL_UNSIGNED_BYTE', None),
               ('short', 'GL_SHORT', lambda k: [-32768, 32767, 16384, -100, 0, 8192, 24575, 4096][k % 8]),
               ('ushort', 'GL_UNSIGNED_SHORT', lambda k: [0, 65535, 32768, 16384, 49151, 4369, 61166, 21845][k % 8]),
               ('int', 'GL_INT', lambda k: [-2147483648, 2147483647, 1073741824, -5, 0, 536870912, 1610612735, 268435456][k % 8]),
               ('uint', 'GL_UNSIGNED_INT', lambda k: [0, 4294967295, 2147483648, 1073741824, 3221225471, 286331153, 4008636142, 1431655765][k % 8]),
               ('float', 'GL_FLOAT', lambda k: [0.0, 1.0, 0.5, 0.25, 0.75, -0.5, 1.5, 0.125][k % 8])]


@case
def formats_types():
    for short, typ, f in PLAIN_TYPES:
        fmt = 'GL_BGR' if short.endswith('bgr') else ('GL_BGRA' if short.endswith('bgra') else 'GL_RGBA')
        if f is None:
            n = len(fmt_components(fmt))
            data = [c for px in vals(2, n) for c in px]
            what = ('%s: the components arrive blue, green, red%s (3.6.4, table 3.6), unsigned bytes.' %
                    (fmt, ', alpha' if n == 4 else ''))
        else:
            data = [f(3 * i + 5 * c) for i in range(16) for c in range(4)]
            what = ('%s components (3.6.4, table 3.5) converted to [0, 1] by table 2.9 (signed types: (2c + 1) / (2^b - 1), '
                    'negative values clamp to 0 in the texture, 3.8.1); FLOAT values outside [0, 1] are clamped.' % typ)
        s = Stream('tex_type_' + short, 'glTexImage2D with %s data, format %s' % (typ, fmt), f'''
            GL 1.5 sections 3.6.4 and 3.8.1: {what} 16 texels, NEAREST on 32x32 pixels,
            internal format RGBA, MODULATE with (1, 1, 1, 0.9) blended over bars.''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        bind_new(s)
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        teximage2d(s, 4, 4, data, internal='GL_RGBA', fmt=fmt, typ=typ, per_line=8)
        s('glEnable(GL_TEXTURE_2D)', 'glColor4f(1, 1, 1, 0.9)')
        quad(s, 16, 16, 48, 48)
        s.write()


@case
def formats_unpack():
    # Alignment: a 2x2 RGB texture has 6-byte rows.
    s = Stream('tex_unpack_alignment', 'glPixelStorei(GL_UNPACK_ALIGNMENT) 1, 2, 4 and 8 with 2x2 RGB texels (6-byte rows)', '''
        GL 1.5 section 3.6.4 (unpacking): each row starts at a multiple of UNPACK_ALIGNMENT
        bytes. A 2x2 RGB texture (6 bytes a row) given four times: tightly packed with
        alignment 1, rows padded to 8 bytes with alignment 4 and 8 (and 2: no padding), the
        padding bytes filled with 255 so a wrong alignment shows white or shifted colours.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(4, _)', 'glEnable(GL_TEXTURE_2D)')
    px = [(200, 40, 40), (40, 200, 40), (40, 40, 200), (220, 200, 40)]
    for k, align in enumerate((1, 2, 4, 8)):
        s('glBindTexture(GL_TEXTURE_2D, %d)' % (k + 1))
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        s('glPixelStorei(GL_UNPACK_ALIGNMENT, %d)' % align)
        pad = (-6) % align
        data = list(px[0] + px[1]) + [255] * pad + list(px[2] + px[3]) + [255] * pad
        teximage2d(s, 2, 2, data, internal='GL_RGB', fmt='GL_RGB', per_line=len(data))
        x, y = 8 + 28 * (k % 2), 8 + 28 * (k // 2)
        quad(s, x, y, x + 20, y + 20)
    s.write()

    s = Stream('tex_unpack_row_length_skip', 'GL_UNPACK_ROW_LENGTH, SKIP_PIXELS and SKIP_ROWS select a 4x4 window of an 8x6 image', '''
        GL 1.5 section 3.6.4: with ROW_LENGTH 8, SKIP_PIXELS 3 and SKIP_ROWS 2 the 4x4
        texture is read from columns 3..6 of rows 2..5 of an 8-pixel-wide image. Every pixel of
        the 8x6 image is distinct; the ones outside the window are grey, so reading them
        shows grey. Then glTexSubImage2D with ROW_LENGTH 8 and SKIP_PIXELS 1 rewrites the
        upper-right 2x2 texels from another window.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    pal = palette4x4()
    img = []
    for y in range(6):
        for x in range(8):
            if 3 <= x < 7 and 2 <= y < 6:
                img.append(pal[(y - 2) * 4 + (x - 3)])
            else:
                img.append((128, 128, 128, 255))
    s('glPixelStorei(GL_UNPACK_ROW_LENGTH, 8)', 'glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3)', 'glPixelStorei(GL_UNPACK_SKIP_ROWS, 2)')
    teximage2d(s, 4, 4, flat(img), per_line=32)
    s('glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1)', 'glPixelStorei(GL_UNPACK_SKIP_ROWS, 0)')
    sub = []
    for y in range(2):
        for x in range(8):
            sub.append((255, 255, 255, 255) if x in (1, 2) and y == 0 else ((0, 0, 0, 255) if x in (1, 2) else (128, 128, 128, 255)))
    s('glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE,')
    s('             ' + arr(flat(sub), 32, indent=' ') + ')')
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 16, 16, 48, 48)
    s.write()

    s = Stream('tex_unpack_swap_bytes', 'GL_UNPACK_SWAP_BYTES with UNSIGNED_SHORT_5_6_5 data', '''
        GL 1.5 section 3.6.4: with UNPACK_SWAP_BYTES the bytes of each 2-byte element are
        swapped before the element is interpreted (for packed types too). Left: 5_6_5 values
        written byte-swapped, unpacked with SWAP_BYTES true: the same colours as the right
        quad, the values written normally with SWAP_BYTES false.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glEnable(GL_TEXTURE_2D)')
    words = []
    for i in range(16):
        r, g, b = (3 * i + 1) * 2 % 32, (5 * i + 3) * 4 % 64, (7 * i + 5) * 2 % 32
        words.append((r << 11) | (g << 5) | b)
    for k, swap in enumerate((True, False)):
        s('glBindTexture(GL_TEXTURE_2D, %d)' % (k + 1))
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        s('glPixelStorei(GL_UNPACK_SWAP_BYTES, %s)' % ('GL_TRUE' if swap else 'GL_FALSE'))
        data = [((w & 0xFF) << 8) | (w >> 8) for w in words] if swap else words
        teximage2d(s, 4, 4, data, internal='GL_RGB', fmt='GL_RGB', typ='GL_UNSIGNED_SHORT_5_6_5', per_line=8)
        quad(s, 4 + 30 * k, 16, 28 + 30 * k, 40)
    s.write()


# ----------------------------------------------------------- environments ---

ENV_COLOUR = '[0.2 0.5 0.9 0.4]'


def six_format_quads(s, formats=BASE_FORMATS, colour='glColor4f(0.9, 0.7, 0.3, 0.8)'):
    s('glGenTextures(%d, _)' % len(formats), 'glEnable(GL_TEXTURE_2D)', colour)
    for k, (short, fmt, n) in enumerate(formats):
        ext = 'GL_LUMINANCE' if fmt == 'GL_INTENSITY' else fmt
        s('glBindTexture(GL_TEXTURE_2D, %d)' % (k + 1))
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        teximage2d(s, 4, 4, [c for px in vals(k + 3, n) for c in px], internal=fmt, fmt=ext)
        x, y = 4 + 20 * (k % 3), 8 + 28 * (k // 3)
        quad(s, x, y, x + 16, y + 16)


@case
def envs():
    table = {
        'modulate': 'C = Cf Ct, A = Af At (Cf or Af alone where the format has no such component)',
        'decal': 'C = Cf (1 - At) + Ct At for RGBA, C = Ct for RGB, A = Af (DECAL is undefined for the other base formats, so only RGB and RGBA are drawn)',
        'blend': 'C = Cf (1 - Ct) + Cc Ct with the environment colour Cc = (0.2, 0.5, 0.9, 0.4); for INTENSITY also A = Af (1 - It) + Ac It',
        'replace': 'C = Ct, A = At where the format has them, else the fragment\'s',
        'add': 'C = Cf + Ct (clamped), A = Af At, for INTENSITY A = Af + It (1.3)',
    }
    for env, rule in table.items():
        s = Stream('tex_env_' + env, 'GL_%s texture environment with each base format' % env.upper(), f'''
            GL 1.5 section 3.8.13, tables 3.18 and 3.19: the texture function {env.upper()} for the
            base formats ALPHA, LUMINANCE, LUMINANCE_ALPHA (top row), INTENSITY, RGB, RGBA (bottom):
            {rule}. Fragment colour (0.9, 0.7, 0.3, 0.8), 4x4 textures NEAREST on 16x16 pixels,
            blended over bars so the alpha shows.''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_%s)' % env.upper())
        if env == 'blend':
            s('glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, %s)' % ENV_COLOUR)
        six_format_quads(s, BASE_FORMATS[4:] if env == 'decal' else BASE_FORMATS)
        s.write()


def combine_setup(s, rgb=None, alpha=None, sources_rgb=('GL_TEXTURE', 'GL_PRIMARY_COLOR', 'GL_CONSTANT'),
                  sources_alpha=('GL_TEXTURE', 'GL_PRIMARY_COLOR', 'GL_CONSTANT'), operands_rgb=None, operands_alpha=None,
                  constant='[0.3 0.6 0.9 0.5]'):
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE)')
    if rgb:
        s('glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_%s)' % rgb)
        for k, src in enumerate(sources_rgb):
            s('glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE%d_RGB, %s)' % (k, src))
    if alpha:
        s('glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_%s)' % alpha)
        for k, src in enumerate(sources_alpha):
            s('glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE%d_ALPHA, %s)' % (k, src))
    for k, op in enumerate(operands_rgb or ()):
        s('glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND%d_RGB, %s)' % (k, op))
    for k, op in enumerate(operands_alpha or ()):
        s('glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND%d_ALPHA, %s)' % (k, op))
    s('glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, %s)' % constant)


def smooth_quad(s, x0, y0, x1, y1):
    # Affine in x and y (c11 = c10 + c01 - c00), so every split of the quad into triangles gives the same colours.
    cols = ('0.9, 0.2, 0.3, 1', '0.2, 0.9, 0.3, 0.6', '0.1, 1, 0.9, 0.1', '0.8, 0.3, 0.9, 0.5')
    s('glBegin(GL_QUADS)')
    for (x, y, u, v), c in zip(((x0, y0, 0, 0), (x1, y0, 1, 0), (x1, y1, 1, 1), (x0, y1, 0, 1)), cols):
        s('  glColor4f(%s)' % c, '  glTexCoord2f(%s, %s)' % (fmt_num(u), fmt_num(v)), '  glVertex2f(%s, %s)' % (fmt_num(x), fmt_num(y)))
    s('glEnd()')


def rgba_texture(s, k=7, name=None):
    if name:
        s('glBindTexture(GL_TEXTURE_2D, %d)' % name)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, [c for px in vals(k, 4) for c in px])


COMBINE_RGB = {
    'replace': 'Arg0', 'modulate': 'Arg0 Arg1', 'add': 'Arg0 + Arg1', 'add_signed': 'Arg0 + Arg1 - 0.5',
    'interpolate': 'Arg0 Arg2 + Arg1 (1 - Arg2)', 'subtract': 'Arg0 - Arg1',
    'dot3_rgb': '4 ((Arg0r - 0.5)(Arg1r - 0.5) + (Arg0g - 0.5)(Arg1g - 0.5) + (Arg0b - 0.5)(Arg1b - 0.5)) in R, G and B',
    'dot3_rgba': 'the DOT3 value in R, G, B and A',
}


@case
def combines():
    for fn, formula in COMBINE_RGB.items():
        s = Stream('tex_combine_' + fn, 'GL_COMBINE with COMBINE_RGB %s: texture, primary colour, constant' % fn.upper(), f'''
            GL 1.5 section 3.8.13, table 3.20 (1.3): COMBINE_RGB {fn.upper()} computes {formula}, clamped to
            [0, 1], with Arg0 = the texture (SOURCE0 TEXTURE), Arg1 = the primary colour (SOURCE1
            PRIMARY_COLOR, smooth across the quad) and Arg2 = the constant (0.3, 0.6, 0.9, 0.5)
            (SOURCE2 CONSTANT), all OPERANDn SRC_COLOR. COMBINE_ALPHA is REPLACE of the
            texture's alpha{' (DOT3_RGBA replaces it with the DOT3 value)' if fn == 'dot3_rgba' else ''}. Left: a 4x4
            texture on 32x32 pixels; right: the same with blending over bars, so the alpha shows.''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        s('glDisable(GL_BLEND)')
        bind_new(s)
        rgba_texture(s)
        combine_setup(s, rgb=fn.upper(), alpha='REPLACE', sources_alpha=('GL_TEXTURE',))
        s('glEnable(GL_TEXTURE_2D)')
        smooth_quad(s, 2, 16, 30, 44)
        s('glEnable(GL_BLEND)')
        smooth_quad(s, 34, 16, 62, 44)
        s.write()
    alpha_fns = {'replace': 'Arg0', 'modulate': 'Arg0 Arg1', 'add': 'Arg0 + Arg1', 'add_signed': 'Arg0 + Arg1 - 0.5',
                 'interpolate': 'Arg0 Arg2 + Arg1 (1 - Arg2)', 'subtract': 'Arg0 - Arg1'}
    for fn, formula in alpha_fns.items():
        s = Stream('tex_combine_alpha_' + fn, 'GL_COMBINE with COMBINE_ALPHA %s, shown by blending' % fn.upper(), f'''
            GL 1.5 section 3.8.13, table 3.21 (1.3): COMBINE_ALPHA {fn.upper()} computes {formula} on
            alphas: Arg0 = the texture's alpha, Arg1 = the primary colour's (smooth, affine across the quad:
            1, 0.6, 0.1, 0.5 at the corners), Arg2 = the constant's 0.5 (SOURCEn_ALPHA TEXTURE, PRIMARY_COLOR,
            CONSTANT; OPERANDn_ALPHA SRC_ALPHA). COMBINE_RGB REPLACE shows the texture's colour; the
            result alpha blends it over bars (SRC_ALPHA, ONE_MINUS_SRC_ALPHA).''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        bind_new(s)
        rgba_texture(s)
        combine_setup(s, rgb='REPLACE', alpha=fn.upper(), sources_rgb=('GL_TEXTURE',))
        s('glEnable(GL_TEXTURE_2D)')
        smooth_quad(s, 8, 8, 56, 56)
        s.write()

    s = Stream('tex_combine_operands', 'COMBINE operands ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA', '''
        GL 1.5 section 3.8.13, table 3.22: OPERANDn_RGB takes SRC_COLOR, ONE_MINUS_SRC_COLOR,
        SRC_ALPHA or ONE_MINUS_SRC_ALPHA of its source; OPERANDn_ALPHA SRC_ALPHA or
        ONE_MINUS_SRC_ALPHA. COMBINE_RGB MODULATE of the texture and the primary colour with, left
        quad: OPERAND0 ONE_MINUS_SRC_COLOR, OPERAND1 SRC_ALPHA; right quad: OPERAND0
        ONE_MINUS_SRC_ALPHA, OPERAND1 SRC_COLOR. COMBINE_ALPHA ADD with OPERAND0_ALPHA
        ONE_MINUS_SRC_ALPHA, shown by blending over bars.''')
    clear(s)
    pixel_ortho(s)
    alpha_backdrop(s)
    bind_new(s)
    rgba_texture(s)
    combine_setup(s, rgb='MODULATE', alpha='ADD', operands_rgb=('GL_ONE_MINUS_SRC_COLOR', 'GL_SRC_ALPHA'),
                  operands_alpha=('GL_ONE_MINUS_SRC_ALPHA', 'GL_SRC_ALPHA'))
    s('glEnable(GL_TEXTURE_2D)')
    smooth_quad(s, 2, 16, 30, 44)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_ALPHA)', 'glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR)')
    smooth_quad(s, 34, 16, 62, 44)
    s.write()

    s = Stream('tex_combine_scale', 'COMBINE with RGB_SCALE and ALPHA_SCALE 1, 2 and 4', '''
        GL 1.5 section 3.8.13: the combiner result is multiplied by RGB_SCALE (colour) and
        ALPHA_SCALE (alpha), 1, 2 or 4, then clamped to [0, 1]. COMBINE_RGB MODULATE and
        COMBINE_ALPHA MODULATE of the texture and the primary colour; three quads with scales 1,
        2 and 4 (both), blended over bars. The constant colour is dim (0.25) so that
        scaling by 4 of a constant-only quad (the fourth, REPLACE of CONSTANT) reaches 1.''')
    clear(s)
    pixel_ortho(s)
    alpha_backdrop(s)
    bind_new(s)
    rgba_texture(s)
    combine_setup(s, rgb='MODULATE', alpha='MODULATE', constant='[0.25 0.125 0.2 0.25]')
    s('glEnable(GL_TEXTURE_2D)')
    for k, sc in enumerate((1, 2, 4)):
        s('glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, %d)' % sc, 'glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, %d)' % sc)
        x, y = 4 + 30 * (k % 2), 4 + 30 * (k // 2)
        smooth_quad(s, x, y, x + 26, y + 26)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE)', 'glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT)',
      'glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE)', 'glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_CONSTANT)')
    smooth_quad(s, 34, 34, 60, 60)
    s.write()

    s = Stream('tex_combine_previous_two_units', 'two units: unit 1 COMBINE ADD_SIGNED of PREVIOUS (unit 0 MODULATE) and its texture', '''
        GL 1.5 sections 3.8.13 and 3.8.15 (1.3): unit 0 MODULATEs its texture with the primary
        colour; unit 1 COMBINE_RGB ADD_SIGNED of PREVIOUS (unit 0's result) and its own texture
        (a luminance ramp), COMBINE_ALPHA MODULATE of PREVIOUS and CONSTANT (0.8). Texture
        coordinates per unit by glMultiTexCoord2f (unit 1's run 0..2 with REPEAT).''')
    clear(s)
    pixel_ortho(s)
    alpha_backdrop(s)
    s('glGenTextures(2, _)', 'glActiveTexture(GL_TEXTURE0)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    rgba_texture(s)
    s('glEnable(GL_TEXTURE_2D)', 'glActiveTexture(GL_TEXTURE1)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, [0, 85, 170, 255, 34, 119, 204, 17, 68, 153, 238, 51, 102, 187, 0, 136], internal='GL_LUMINANCE', fmt='GL_LUMINANCE')
    combine_setup(s, rgb='ADD_SIGNED', alpha='MODULATE', sources_rgb=('GL_PREVIOUS', 'GL_TEXTURE'),
                  sources_alpha=('GL_PREVIOUS', 'GL_CONSTANT'), constant='[0 0 0 0.8]')
    s('glEnable(GL_TEXTURE_2D)')
    mquad(s, 8, 8, 56, 56, [(0, 1), (0, 2)])
    s.write()

    s = Stream('tex_combine_crossbar', 'the texture crossbar (1.4): unit 0 combines GL_TEXTURE1 with GL_TEXTURE0', '''
        GL 1.4/1.5 section 3.8.13: SOURCEn may name TEXTUREi, the texture of unit i, on any unit.
        Unit 0: COMBINE_RGB SUBTRACT of GL_TEXTURE1 (unit 1's texture) minus GL_TEXTURE0 (its own),
        COMBINE_ALPHA REPLACE of GL_TEXTURE1. Unit 1 (enabled, so its texture is defined):
        COMBINE_RGB INTERPOLATE of PREVIOUS and GL_TEXTURE0 by CONSTANT 0.75, alpha PREVIOUS.
        Unit 1's texture coordinates are flipped in s.''')
    clear(s)
    pixel_ortho(s)
    alpha_backdrop(s)
    s('glGenTextures(2, _)', 'glActiveTexture(GL_TEXTURE0)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    rgba_texture(s, 7)
    combine_setup(s, rgb='SUBTRACT', alpha='REPLACE', sources_rgb=('GL_TEXTURE1', 'GL_TEXTURE0'), sources_alpha=('GL_TEXTURE1',))
    s('glEnable(GL_TEXTURE_2D)', 'glActiveTexture(GL_TEXTURE1)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    rgba_texture(s, 11)
    combine_setup(s, rgb='INTERPOLATE', alpha='REPLACE', sources_rgb=('GL_PREVIOUS', 'GL_TEXTURE0', 'GL_CONSTANT'),
                  sources_alpha=('GL_PREVIOUS',), constant='[0.75 0.75 0.75 0.75]')
    s('glEnable(GL_TEXTURE_2D)')
    mquad(s, 8, 8, 56, 56, [(0, 1), (1, 0)])
    s.write()


def mquad(s, x0, y0, x1, y1, ranges, colour=None):
    """A quad with glMultiTexCoord2f for each unit: ranges[u] = (s at x0, s at x1); t runs 0..1 (or the same range)."""
    s('glBegin(GL_QUADS)')
    for (x, y, fx, fy) in ((x0, y0, 0, 0), (x1, y0, 1, 0), (x1, y1, 1, 1), (x0, y1, 0, 1)):
        for u, (a, b) in enumerate(ranges):
            if (a, b) is None:
                continue
            sv = a + (b - a) * fx
            tv = min(a, b) + abs(b - a) * fy
            s('  glMultiTexCoord2f(GL_TEXTURE%d, %s, %s)' % (u, fmt_num(sv), fmt_num(tv)))
        s('  glVertex2f(%s, %s)' % (fmt_num(x), fmt_num(y)))
    s('glEnd()')


# ----------------------------------------------------------- multitexture ---

def lightmap(s):
    tex_params(s, min_f='GL_LINEAR', mag_f='GL_LINEAR', wrap_s='GL_CLAMP_TO_EDGE', wrap_t='GL_CLAMP_TO_EDGE')
    s('glPixelStorei(GL_UNPACK_ALIGNMENT, 1)')  # 2-byte rows
    teximage2d(s, 2, 2, [255, 64, 128, 200], internal='GL_LUMINANCE', fmt='GL_LUMINANCE', per_line=4)


@case
def multitexture():
    s = Stream('tex_multi_two_units', 'two texture units: a base texture MODULATEd by a luminance light map', '''
        GL 1.5 sections 2.7, 3.8.15 (1.3 multitexture): glActiveTexture selects the unit for
        glBindTexture, glTexParameter, glTexEnv and glEnable; glMultiTexCoord2f gives each unit
        its coordinates. Unit 0: a 4x4 RGBA texture NEAREST, REPLACE; unit 1: a 2x2 luminance
        light map, LINEAR, MODULATE, with its coordinates running 0..1 while unit 0's repeat
        the base texture twice.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glActiveTexture(GL_TEXTURE0)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    rgba_texture(s)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)', 'glEnable(GL_TEXTURE_2D)')
    s('glActiveTexture(GL_TEXTURE1)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    lightmap(s)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)', 'glEnable(GL_TEXTURE_2D)')
    mquad(s, 8, 8, 56, 56, [(0, 2), (0, 1)])
    s.write()

    s = Stream('tex_multi_four_units', 'four texture units, each adding its own colour stripe texture', '''
        GL 1.5 section 3.8.15: GL_MAX_TEXTURE_UNITS is at least 4 here; the units apply in
        order, each to the previous unit's result. Unit 0 REPLACE of a 4x1 red ramp, units 1..3
        ADD 1x4 / 2x2 / 4x4 textures of green, blue and grey steps, each with its own coordinate
        range (glMultiTexCoord2f to GL_TEXTURE0..3). Every unit's contribution is visible.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(4, _)')
    imgs = [(4, 1, [(0, 0, 0, 255), (80, 0, 0, 255), (160, 0, 0, 255), (240, 0, 0, 255)]),
            (1, 4, [(0, 0, 0, 255), (0, 60, 0, 255), (0, 120, 0, 255), (0, 180, 0, 255)]),
            (2, 2, [(0, 0, 0, 255), (0, 0, 200, 255), (0, 0, 100, 255), (0, 0, 0, 255)]),
            (4, 4, [(g, g, g, 255) for g in (0, 40, 0, 40, 40, 0, 40, 0, 0, 40, 0, 40, 40, 0, 40, 0)])]
    for u, (w, h, px) in enumerate(imgs):
        s('glActiveTexture(GL_TEXTURE%d)' % u, 'glBindTexture(GL_TEXTURE_2D, %d)' % (u + 1))
        tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
        teximage2d(s, w, h, flat(px))
        s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_%s)' % ('REPLACE' if u == 0 else 'ADD'), 'glEnable(GL_TEXTURE_2D)')
    mquad(s, 8, 8, 56, 56, [(0, 1), (0, 1), (0, 2), (0, 3)])
    s.write()

    s = Stream('tex_multi_texture_matrices', 'per-unit texture matrices: unit 0 rotated 90 degrees, unit 1 scaled and translated', '''
        GL 1.5 sections 2.10.2 and 3.8.15: each unit has its own texture matrix stack, selected
        by glActiveTexture under glMatrixMode(GL_TEXTURE). Unit 0 (REPLACE, 4x4 texture): rotated
        90 degrees about the texture centre; unit 1 (MODULATE, 2x2 light map, NEAREST): scaled by 2
        and translated by 0.25 in s; then unit 0's matrix is pushed, changed and popped again
        (no effect). The same coordinates go to both units.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glActiveTexture(GL_TEXTURE0)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    rgba_texture(s)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)', 'glEnable(GL_TEXTURE_2D)')
    s('glMatrixMode(GL_TEXTURE)', 'glTranslatef(0.5, 0.5, 0)', 'glRotatef(90, 0, 0, 1)', 'glTranslatef(-0.5, -0.5, 0)',
      'glPushMatrix()', 'glScalef(5, 5, 1)', 'glPopMatrix()')
    s('glActiveTexture(GL_TEXTURE1)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    s('glPixelStorei(GL_UNPACK_ALIGNMENT, 1)')  # 2-byte rows
    teximage2d(s, 2, 2, [255, 100, 160, 220], internal='GL_LUMINANCE', fmt='GL_LUMINANCE', per_line=4)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)', 'glEnable(GL_TEXTURE_2D)')
    s('glTranslatef(0.25, 0, 0)', 'glScalef(2, 2, 1)', 'glMatrixMode(GL_MODELVIEW)')
    mquad(s, 8, 8, 56, 56, [(0, 1), (0, 1)])
    s.write()

    s = Stream('tex_multi_client_arrays', 'texture coordinate arrays per unit (glClientActiveTexture) with glDrawArrays', '''
        GL 1.5 sections 2.8 and 3.8.15: glClientActiveTexture selects the unit whose texture
        coordinate array glTexCoordPointer and glEnableClientState(GL_TEXTURE_COORD_ARRAY) set.
        Two quads from glDrawArrays(GL_QUADS): unit 0's array maps the 4x4 texture once, unit 1's
        array maps the light map flipped. Unit 1's array is then disabled and a third quad drawn
        with glDrawArrays uses unit 1's current coordinate (glMultiTexCoord2f(GL_TEXTURE1, 0.9, 0.9)).''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glActiveTexture(GL_TEXTURE0)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    rgba_texture(s)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)', 'glEnable(GL_TEXTURE_2D)')
    s('glActiveTexture(GL_TEXTURE1)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    s('glPixelStorei(GL_UNPACK_ALIGNMENT, 1)')  # 2-byte rows
    teximage2d(s, 2, 2, [255, 60, 140, 200], internal='GL_LUMINANCE', fmt='GL_LUMINANCE', per_line=4)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)', 'glEnable(GL_TEXTURE_2D)')
    s('glVertexPointer(2, GL_FLOAT, 0, [4 4  28 4  28 28  4 28  36 4  60 4  60 28  36 28])',
      'glEnableClientState(GL_VERTEX_ARRAY)',
      'glClientActiveTexture(GL_TEXTURE0)',
      'glTexCoordPointer(2, GL_FLOAT, 0, [0 0  1 0  1 1  0 1  0 0  1 0  1 1  0 1])',
      'glEnableClientState(GL_TEXTURE_COORD_ARRAY)',
      'glClientActiveTexture(GL_TEXTURE1)',
      'glTexCoordPointer(2, GL_FLOAT, 0, [1 1  0 1  0 0  1 0  0 0  0 1  1 1  1 0])',
      'glEnableClientState(GL_TEXTURE_COORD_ARRAY)',
      'glDrawArrays(GL_QUADS, 0, 8)',
      'glDisableClientState(GL_TEXTURE_COORD_ARRAY)',
      'glMultiTexCoord2f(GL_TEXTURE1, 0.9, 0.9)',
      'glVertexPointer(2, GL_FLOAT, 0, [20 36  44 36  44 60  20 60])',
      'glDrawArrays(GL_QUADS, 0, 4)',
      'glClientActiveTexture(GL_TEXTURE0)',
      'glDisableClientState(GL_TEXTURE_COORD_ARRAY)',
      'glDisableClientState(GL_VERTEX_ARRAY)')
    s.write()

    s = Stream('tex_multi_unit0_disabled', 'unit 0 disabled, unit 1 enabled: unit 1 applies to the primary colour', '''
        GL 1.5 section 3.8.15: a disabled unit passes its input on unchanged; unit 1 (MODULATE
        of a 4x4 texture) then works on the primary colour (smooth). Right: unit 0 enabled with an
        incomplete texture (no levels beyond 0 with a mipmap filter) behaves as disabled too.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glActiveTexture(GL_TEXTURE1)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    rgba_texture(s)
    s('glEnable(GL_TEXTURE_2D)')
    smooth_quad_multi(s, 4, 16, 30, 42)
    s('glActiveTexture(GL_TEXTURE0)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    tex_params(s, min_f='GL_LINEAR_MIPMAP_LINEAR')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glEnable(GL_TEXTURE_2D)')
    smooth_quad_multi(s, 34, 16, 60, 42)
    s.write()


def smooth_quad_multi(s, x0, y0, x1, y1):
    cols = ('0.9, 0.2, 0.3, 1', '0.2, 0.9, 0.3, 1', '0.1, 1, 0.9, 1', '0.8, 0.3, 0.9, 1')  # affine in x, y
    s('glBegin(GL_QUADS)')
    for (x, y, u, v), c in zip(((x0, y0, 0, 0), (x1, y0, 1, 0), (x1, y1, 1, 1), (x0, y1, 0, 1)), cols):
        s('  glColor4f(%s)' % c, '  glMultiTexCoord2f(GL_TEXTURE0, %s, %s)' % (u, v),
          '  glMultiTexCoord2f(GL_TEXTURE1, %s, %s)' % (u, v), '  glVertex2f(%s, %s)' % (x, y))
    s('glEnd()')


# ---------------------------------------------------------------- texgen ---

def perspective_camera(s, eye='0, 0, 4', fov=40):
    s('glMatrixMode(GL_PROJECTION)', 'glLoadIdentity()', 'gluPerspective(%s, $ASPECT, 1, 20)' % fov,
      'glMatrixMode(GL_MODELVIEW)', 'glLoadIdentity()', 'gluLookAt(%s, 0, 0, 0, 0, 1, 0)' % eye)


CUBE_FACES = [('GL_TEXTURE_CUBE_MAP_POSITIVE_X', (220, 40, 40)), ('GL_TEXTURE_CUBE_MAP_NEGATIVE_X', (40, 220, 220)),
              ('GL_TEXTURE_CUBE_MAP_POSITIVE_Y', (40, 220, 40)), ('GL_TEXTURE_CUBE_MAP_NEGATIVE_Y', (220, 40, 220)),
              ('GL_TEXTURE_CUBE_MAP_POSITIVE_Z', (40, 40, 220)), ('GL_TEXTURE_CUBE_MAP_NEGATIVE_Z', (220, 220, 40))]


def cube_map(s, name=1, marked=True):
    s('glBindTexture(GL_TEXTURE_CUBE_MAP, %d)' % name)
    tex_params(s, target='GL_TEXTURE_CUBE_MAP', min_f='GL_NEAREST', mag_f='GL_NEAREST', wrap_s='GL_CLAMP_TO_EDGE',
               wrap_t='GL_CLAMP_TO_EDGE')
    for face, c in CUBE_FACES:
        dark = tuple(v // 3 for v in c)
        # 4x4: the face colour with a dark texel in the (s, t) = (0, 0) corner quadrant, so orientation shows.
        px = [(dark if (i < 2 and j < 2 and marked) else c) + (255,) for j in range(4) for i in range(4)]
        teximage2d(s, 4, 4, flat(px), target=face)


@case
def texgen():
    s = Stream('tex_gen_object_linear', 'glTexGen OBJECT_LINEAR in s and t: the texture follows the object', '''
        GL 1.5 section 2.11.4: with TEXTURE_GEN_MODE OBJECT_LINEAR, s = p1 x0 + p2 y0 + p3 z0 +
        p4 w0 in object coordinates (planes s = (0.5, 0, 0, 0.5), t = (0, 0.5, 0, 0.5)). Two
        squares of side 2 centred at the origin, the second rotated 30 degrees and moved by the
        modelview: the texture rotates with it. No glTexCoord is given.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    rgba_texture(s)
    s('glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)', 'glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)',
      'glTexGenfv(GL_S, GL_OBJECT_PLANE, [0.5 0 0 0.5])', 'glTexGenfv(GL_T, GL_OBJECT_PLANE, [0 0.5 0 0.5])',
      'glEnable(GL_TEXTURE_GEN_S)', 'glEnable(GL_TEXTURE_GEN_T)', 'glEnable(GL_TEXTURE_2D)')
    s('glPushMatrix()', 'glTranslatef(18, 32, 0)', 'glScalef(12, 12, 1)', 'glRectf(-1, -1, 1, 1)', 'glPopMatrix()')
    s('glPushMatrix()', 'glTranslatef(46, 32, 0)', 'glRotatef(30, 0, 0, 1)', 'glScalef(10, 10, 1)', 'glRectf(-1, -1, 1, 1)', 'glPopMatrix()')
    s.write()

    s = Stream('tex_gen_eye_linear', 'glTexGen EYE_LINEAR: planes fixed in eye space by the modelview at the glTexGen call', '''
        GL 1.5 section 2.11.4: EYE_LINEAR planes are transformed by the inverse of the modelview
        matrix in effect when glTexGen is called, then s = p'.(eye coordinates). The planes are
        given under a modelview that scales by 1/32 and translates, so in eye (= window)
        coordinates s = x/32 - 0.25 ... The two squares drawn under other modelviews show the
        texture fixed to the screen (it does not move or rotate with them).''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    rgba_texture(s)
    s('glPushMatrix()', 'glScalef(2, 2, 1)',
      'glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)', 'glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)',
      'glTexGenfv(GL_S, GL_EYE_PLANE, [0.0625 0 0 -0.25])', 'glTexGenfv(GL_T, GL_EYE_PLANE, [0 0.0625 0 -0.125])',
      'glPopMatrix()',
      'glEnable(GL_TEXTURE_GEN_S)', 'glEnable(GL_TEXTURE_GEN_T)', 'glEnable(GL_TEXTURE_2D)')
    s('glPushMatrix()', 'glTranslatef(18, 32, 0)', 'glScalef(12, 12, 1)', 'glRectf(-1, -1, 1, 1)', 'glPopMatrix()')
    s('glPushMatrix()', 'glTranslatef(46, 32, 0)', 'glRotatef(30, 0, 0, 1)', 'glScalef(10, 10, 1)', 'glRectf(-1, -1, 1, 1)', 'glPopMatrix()')
    s.write()

    s = Stream('tex_gen_sphere_map', 'glTexGen SPHERE_MAP on a lit-free sphere (gluSphere normals)', '''
        GL 1.5 section 2.11.4: SPHERE_MAP computes s, t from the reflection of the eye vector
        about the eye-space normal: m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), s = rx/m + 1/2,
        t = ry/m + 1/2. A sphere of 24 slices and 16 stacks (smooth normals) with a 4x4 RGBA
        texture, LINEAR; the rim shows the texture's outer texels.''')
    clear(s, depth=True)
    s('glEnable(GL_DEPTH_TEST)', 'glEnable(GL_CULL_FACE)')
    perspective_camera(s)
    bind_new(s)
    tex_params(s, min_f='GL_LINEAR', mag_f='GL_LINEAR', wrap_s='GL_CLAMP_TO_EDGE', wrap_t='GL_CLAMP_TO_EDGE')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)', 'glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)',
      'glEnable(GL_TEXTURE_GEN_S)', 'glEnable(GL_TEXTURE_GEN_T)', 'glEnable(GL_TEXTURE_2D)',
      'glRotatef(20, 1, 0, 0)', 'gluSphere(1.2, 24, 16)')
    s.write()

    for mode in ('NORMAL_MAP', 'REFLECTION_MAP'):
        s = Stream('tex_gen_%s_sphere' % mode.lower(), 'glTexGen %s with a cube map of six coloured faces on a sphere' % mode, f'''
            GL 1.5 sections 2.11.4 and 3.8.6 (1.3): {mode} generates (s, t, r) from the eye-space
            {'normal' if mode == 'NORMAL_MAP' else 'reflection vector r = u - 2 n (n . u)'}; the cube map
            face is chosen by the coordinate of largest magnitude (table 3.19). Faces: +x red,
            -x cyan, +y green, -y magenta, +z blue, -z yellow, each with a dark corner quadrant at
            (s, t) = (0, 0). A sphere turned so several faces show.''')
        clear(s, depth=True)
        s('glEnable(GL_DEPTH_TEST)', 'glEnable(GL_CULL_FACE)')
        perspective_camera(s)
        s('glGenTextures(1, _)')
        cube_map(s)
        for c in 'STR':
            s('glTexGeni(GL_%s, GL_TEXTURE_GEN_MODE, GL_%s)' % (c, mode), 'glEnable(GL_TEXTURE_GEN_%s)' % c)
        s('glEnable(GL_TEXTURE_CUBE_MAP)', 'glRotatef(25, 1, 0, 0)', 'glRotatef(-35, 0, 1, 0)', 'gluSphere(1.2, 32, 20)')
        s.write()

    s = Stream('tex_gen_q_projective', 'glTexGen OBJECT_LINEAR in s, t and q: a projected texture (division by q)', '''
        GL 1.5 sections 2.11.4 and 3.8.8: texture coordinates are divided by q before lookup (s/q,
        t/q). OBJECT_LINEAR planes s = (0.5, 0, 0, 0.5), t = (0, 0.5, 0, 0.5), q = (0.3, 0.2, 0, 1)
        make a projective warp of the 4x4 texture over a square; CLAMP_TO_EDGE, NEAREST.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    rgba_texture(s)
    tex_params(s, wrap_s='GL_CLAMP_TO_EDGE', wrap_t='GL_CLAMP_TO_EDGE')
    s('glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)', 'glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)',
      'glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)',
      'glTexGenfv(GL_S, GL_OBJECT_PLANE, [0.5 0 0 0.5])', 'glTexGenfv(GL_T, GL_OBJECT_PLANE, [0 0.5 0 0.5])',
      'glTexGenfv(GL_Q, GL_OBJECT_PLANE, [0.3 0.2 0 1])',
      'glEnable(GL_TEXTURE_GEN_S)', 'glEnable(GL_TEXTURE_GEN_T)', 'glEnable(GL_TEXTURE_GEN_Q)', 'glEnable(GL_TEXTURE_2D)')
    s('glTranslatef(32, 32, 0)', 'glScalef(24, 24, 1)', 'glRectf(-1, -1, 1, 1)')
    s.write()


# -------------------------------------------------------------- cube maps ---

def normal_cube(s, half=1, texcoords=False):
    """A cube of side 2*half, faces counter-clockwise from outside, one normal per face."""
    faces = [((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
             ((0, 0, -1), [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)]),
             ((1, 0, 0), [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)]),
             ((-1, 0, 0), [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)]),
             ((0, 1, 0), [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)]),
             ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)])]
    s('glBegin(GL_QUADS)')
    for n, vs in faces:
        s('  glNormal3f(%d, %d, %d)' % n)
        for k, v in enumerate(vs):
            if texcoords:
                s('  glTexCoord2f(%d, %d)' % ((0, 0), (1, 0), (1, 1), (0, 1))[k])
            s('  glVertex3f(%s, %s, %s)' % tuple(fmt_num(half * c) for c in v))
    s('glEnd()')


@case
def cubes():
    s = Stream('tex_cube_faces_explicit', 'a cube map sampled with explicit (s, t, r) through each of the six faces', '''
        GL 1.5 section 3.8.6 (1.3), table 3.19: the face is the one of the coordinate of largest
        magnitude, and (s, t) on it are sc/|ma|, tc/|ma| mapped to [0, 1]. Six quads, one per
        face, each given glTexCoord3f that sweep across the face (|ma| = 1, the others -0.9..0.9),
        so every texel of each 4x4 face shows, with the dark quadrant where the table puts
        (s, t) = (0, 0).''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(1, _)')
    cube_map(s)
    s('glEnable(GL_TEXTURE_CUBE_MAP)')
    faces = [lambda a, b: (1, -b, -a), lambda a, b: (-1, -b, a), lambda a, b: (a, 1, b), lambda a, b: (a, -1, -b),
             lambda a, b: (a, -b, 1), lambda a, b: (-a, -b, -1)]
    for k, f in enumerate(faces):
        x, y = 4 + 20 * (k % 3), 8 + 28 * (k // 3)
        s('glBegin(GL_QUADS)')
        for (px_, py_, a, b) in ((x, y, -0.9, -0.9), (x + 16, y, 0.9, -0.9), (x + 16, y + 16, 0.9, 0.9), (x, y + 16, -0.9, 0.9)):
            c = f(a, b)
            s('  glTexCoord3f(%s, %s, %s)' % tuple(fmt_num(float(v)) for v in c), '  glVertex2f(%d, %d)' % (px_, py_))
        s('glEnd()')
    s.write()

    s = Stream('tex_cube_reflection_cube', 'a cube with REFLECTION_MAP texgen and a cube map, seen in perspective', xfail=[
        '160x120 at 4 pixels of the top edge row of the cube (x 81-84, y 15 from the top) the boundary between two faces of '
        'the environment runs along the row: Mesa 22.3.6 llvmpipe selects the yellow face (its dark corner quadrant), we the '
        'green one, 2 of them beyond the edge tolerance. Not the tie rule of the face-selection table of 3.8.6 (checked: '
        'breaking ties z over y over x as llvmpipe does, instead of our x over y over z, changes no pixel), not a seam or '
        'the level of detail (NEAREST, one level): the face follows the largest component of the interpolated reflection '
        'vector (2.11.4, interpolated with the precision 3.5.1 leaves to the implementation), and where two components '
        'are nearly equal along a whole row the last bits decide'], comment='''
        GL 1.5 sections 2.11.4 and 3.8.6: a unit cube (flat faces, one normal each) rotated in
        front of the camera with REFLECTION_MAP in s, t, r: each face reflects a varying part of
        the environment cube (six coloured faces with dark corner quadrants). The reflection
        vector varies across each face with the eye vector.''')
    clear(s, depth=True)
    s('glEnable(GL_DEPTH_TEST)', 'glEnable(GL_CULL_FACE)')
    perspective_camera(s, eye='0, 0, 5')
    s('glGenTextures(1, _)')
    cube_map(s)
    for c in 'STR':
        s('glTexGeni(GL_%s, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)' % c, 'glEnable(GL_TEXTURE_GEN_%s)' % c)
    s('glEnable(GL_TEXTURE_CUBE_MAP)', 'glRotatef(30, 1, 0, 0)', 'glRotatef(40, 0, 1, 0)')
    normal_cube(s)
    s.write()


# -------------------------------------------------------------- 3D / 1D -----

SLICES = [(230, 40, 40), (40, 200, 40), (40, 60, 230), (230, 220, 40)]


def tex3d(s, filt):
    s('glBindTexture(GL_TEXTURE_3D, 1)')
    tex_params(s, target='GL_TEXTURE_3D', min_f=filt, mag_f=filt, wrap_s='GL_REPEAT', wrap_t='GL_REPEAT', wrap_r='GL_CLAMP_TO_EDGE')
    data = []
    for k, c in enumerate(SLICES):
        dark = tuple(v // 2 for v in c)
        for j in range(2):
            for i in range(2):
                data += list((c if (i + j) % 2 == 0 else dark) + (255,))
    s('glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE,')
    s('             ' + arr(data, 16, indent=' ') + ')')


@case
def textures_3d():
    for filt in ('NEAREST', 'LINEAR'):
        s = Stream('tex_3d_%s_r' % filt.lower(), 'a 2x2x4 3D texture (1.2): four slices of distinct colours, %s in r' % filt, f'''
            GL 1.5 sections 3.8.1 (glTexImage3D) and 3.8.8: a 2x2x4 texture whose four slices have
            distinct colours (red, green, blue, yellow, each a 2x2 checker with half its
            colour). Eight quads at constant r = 0.125, 0.25, 0.375 ... 1 (slice centres are
            0.125, 0.375, 0.625, 0.875): with {filt}, r between two centres
            {'takes the nearer slice' if filt == 'NEAREST' else 'blends the two slices linearly (at 0.25: half and half; at 1.0: CLAMP_TO_EDGE, the last slice)'}.
            s and t repeat the 2x2 checker twice, {filt} too.''')
        clear(s)
        pixel_ortho(s)
        s('glGenTextures(1, _)')
        tex3d(s, 'GL_' + filt)
        s('glEnable(GL_TEXTURE_3D)')
        for k in range(8):
            r = 0.125 * (k + 1)
            x, y = 4 + 15 * (k % 4), 8 + 26 * (k // 4)
            s('glBegin(GL_QUADS)')
            for (px_, py_, u, v) in ((x, y, 0, 0), (x + 12, y, 2, 0), (x + 12, y + 12, 2, 2), (x, y + 12, 0, 2)):
                s('  glTexCoord3f(%d, %d, %s)' % (u, v, fmt_num(r)), '  glVertex2f(%d, %d)' % (px_, py_))
            s('glEnd()')
        s.write()

    s = Stream('tex_3d_slanted_r', 'a 3D texture sampled along a quad whose r runs -0.5..1.5 (REPEAT in r)', '''
        GL 1.5 sections 3.8.7 and 3.8.8: r varies across the quad from -0.5 to 1.5 with
        TEXTURE_WRAP_R REPEAT, so the four slices appear twice side by side, NEAREST (slice
        borders fall between pixel centres: 48 pixels for 8 slices, 6 per slice).''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(1, _)')
    tex3d(s, 'GL_NEAREST')
    tex_params(s, target='GL_TEXTURE_3D', wrap_r='GL_REPEAT')
    s('glEnable(GL_TEXTURE_3D)', 'glBegin(GL_QUADS)')
    for (px_, py_, u, v, r) in ((8, 16, 0, 0, -0.5), (56, 16, 0, 0, 1.5), (56, 48, 0, 4, 1.5), (8, 48, 0, 4, -0.5)):
        s('  glTexCoord3f(%d, %d, %s)' % (u, v, fmt_num(r)), '  glVertex2f(%d, %d)' % (px_, py_))
    s('glEnd()')
    s.write()

    s = Stream('tex_1d', 'a 1D texture (glTexImage1D) with NEAREST and LINEAR, REPEAT and CLAMP_TO_EDGE', '''
        GL 1.5 sections 3.8.1 and 3.8.8: a 1D texture of 8 texels indexed by s only (t ignored).
        Top: NEAREST, s 0..2 REPEAT (6 pixels a texel over 48 pixels: 3 per texel... pixel
        centres never on a texel edge); bottom: a second 1D texture LINEAR, s -0.5..1.5 with
        CLAMP_TO_EDGE. With GL_TEXTURE_2D also enabled, 2D wins (3.8.15): a 2D texture on the
        middle strip.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(3, _)', 'glBindTexture(GL_TEXTURE_1D, 1)')
    tex_params(s, target='GL_TEXTURE_1D', min_f='GL_NEAREST', mag_f='GL_NEAREST')
    ramp = flat([(255 * (i % 2), 32 * i, 255 - 32 * i, 255) for i in range(8)])
    s('glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, %s)' % arr(ramp, 32))
    s('glEnable(GL_TEXTURE_1D)')
    quad(s, 8, 44, 56, 56, 0, 0, 2, 1, tc='glTexCoord2f')
    s('glBindTexture(GL_TEXTURE_1D, 2)')
    tex_params(s, target='GL_TEXTURE_1D', min_f='GL_LINEAR', mag_f='GL_LINEAR', wrap_s='GL_CLAMP_TO_EDGE')
    s('glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, %s)' % arr(ramp, 32))
    quad(s, 8, 8, 56, 20, -0.5, 0, 1.5, 1)
    s('glBindTexture(GL_TEXTURE_2D, 3)')
    rgba_texture(s)
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 8, 26, 56, 38)
    s.write()


# ---------------------------------------------------------- depth textures --

def depth_texture(s, compare=None, func=None, mode=None):
    s('glBindTexture(GL_TEXTURE_2D, 1)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST', wrap_s='GL_CLAMP_TO_EDGE', wrap_t='GL_CLAMP_TO_EDGE')
    depths = [0.1, 0.3, 0.5, 0.7, 0.2, 0.4, 0.6, 0.8, 0.15, 0.35, 0.55, 0.75, 0.25, 0.45, 0.65, 0.85]
    s('glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT,')
    s('             ' + arr(depths, 4, indent=' ') + ')')
    if compare:
        s('glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)')
    if func:
        s('glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_%s)' % func)
    if mode:
        s('glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_%s)' % mode)


def r_quads(s, rs=(0.05, 0.33, 0.52, 0.9)):
    for k, r in enumerate(rs):
        x, y = 4 + 30 * (k % 2), 4 + 30 * (k // 2)
        s('glBegin(GL_QUADS)')
        for (px_, py_, u, v) in ((x, y, 0, 0), (x + 26, y, 1, 0), (x + 26, y + 26, 1, 1), (x, y + 26, 0, 1)):
            s('  glTexCoord3f(%d, %d, %s)' % (u, v, fmt_num(r)), '  glVertex2f(%d, %d)' % (px_, py_))
        s('glEnd()')


@case
def depth_textures():
    DEPTH_NOTE = ('a 4x4 DEPTH_COMPONENT texture (FLOAT depths 0.1 ... 0.85, no two within 0.02 of the r values used), '
                  'NEAREST, on four quads of constant r = 0.05, 0.33, 0.52, 0.9')
    for func in ('LEQUAL', 'GEQUAL'):
        s = Stream('tex_depth_compare_%s' % func.lower(), 'a depth texture with COMPARE_R_TO_TEXTURE, COMPARE_FUNC %s (shadow-map test)' % func, f'''
            GL 1.5 section 3.8.14 (1.4 depth textures): with TEXTURE_COMPARE_MODE
            COMPARE_R_TO_TEXTURE the texel is 1 where r {'<=' if func == 'LEQUAL' else '>='} D_t and 0 otherwise,
            then DEPTH_TEXTURE_MODE LUMINANCE (the initial mode) makes it (L, L, L, 1): {DEPTH_NOTE}.
            MODULATE with the colour (1, 0.7, 0.3): lit texels orange, shadowed black.''')
        clear(s)
        pixel_ortho(s)
        s('glGenTextures(1, _)')
        depth_texture(s, compare=True, func=func)
        s('glEnable(GL_TEXTURE_2D)', 'glColor3f(1, 0.7, 0.3)')
        r_quads(s)
        s.write()
    for mode in ('LUMINANCE', 'INTENSITY', 'ALPHA'):
        s = Stream('tex_depth_mode_%s' % mode.lower(), 'DEPTH_TEXTURE_MODE %s with the LEQUAL comparison, blended over bars' % mode, f'''
            GL 1.5 section 3.8.14: the comparison result (or the depth) becomes a texel of base
            format DEPTH_TEXTURE_MODE = {mode} (LUMINANCE: (L, L, L, 1); INTENSITY: (I, I, I, I);
            ALPHA: (0, 0, 0, A)) for the environment: {DEPTH_NOTE}. MODULATE with (1, 0.7, 0.3, 1),
            blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over bars so that alpha shows.''')
        clear(s)
        pixel_ortho(s)
        alpha_backdrop(s)
        s('glGenTextures(1, _)')
        depth_texture(s, compare=True, func='LEQUAL', mode=mode)
        s('glEnable(GL_TEXTURE_2D)', 'glColor4f(1, 0.7, 0.3, 1)')
        r_quads(s)
        s.write()
    s = Stream('tex_depth_no_compare', 'a depth texture without comparison: the depths as luminance', f'''
        GL 1.5 section 3.8.14: with TEXTURE_COMPARE_MODE NONE the depth value itself is the
        texel, as LUMINANCE (DEPTH_TEXTURE_MODE initial): {DEPTH_NOTE.split(', on four')[0]},
        on one quad, REPLACE.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(1, _)')
    depth_texture(s)
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)', 'glEnable(GL_TEXTURE_2D)')
    quad(s, 16, 16, 48, 48)
    s.write()


# ------------------------------------------------------------ copies, subimages

def draw_pattern(s):
    """Four coloured rectangles in the lower-left 16x16 pixels of the framebuffer."""
    for (x, y, c) in ((0, 0, '0.9, 0.1, 0.1'), (8, 0, '0.1, 0.9, 0.1'), (0, 8, '0.1, 0.1, 0.9'), (8, 8, '0.9, 0.9, 0.1')):
        s('glColor3f(%s)' % c, 'glRectf(%d, %d, %d, %d)' % (x, y, x + 8, y + 8))
    s('glColor3f(0.9, 0.9, 0.9)', 'glRectf(2, 2, 4, 4)', 'glColor3f(1, 1, 1)')


@case
def copies():
    s = Stream('tex_copyteximage2d', 'glCopyTexImage2D: a texture made from a 16x16 region of the framebuffer', '''
        GL 1.5 section 3.8.2: glCopyTexImage2D defines a texture image from the framebuffer
        (read buffer), the region's lower left corner becoming texel (0, 0). A pattern of four
        colours with a small white square is drawn in the lower-left corner, copied to a 16x16
        RGB texture, the framebuffer cleared, and the texture drawn magnified 2x (NEAREST, texel
        centres between pixel centres... 2x2 pixels a texel) and rotated by the texture matrix.''')
    clear(s)
    pixel_ortho(s)
    draw_pattern(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    s('glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 16, 16, 0)')
    clear(s, 0.2, 0.2, 0.2)
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 24, 24, 56, 56)
    s('glMatrixMode(GL_TEXTURE)', 'glTranslatef(0.5, 0.5, 0)', 'glRotatef(90, 0, 0, 1)', 'glTranslatef(-0.5, -0.5, 0)',
      'glMatrixMode(GL_MODELVIEW)')
    quad(s, 4, 4, 20, 20)
    s.write()

    s = Stream('tex_copytexsubimage2d', 'glCopyTexSubImage2D: a framebuffer region copied into part of an existing texture', '''
        GL 1.5 section 3.8.2: glCopyTexSubImage2D replaces the texels of a rectangle (here
        offset (4, 2) of an 16x16 grey texture) with a framebuffer region (8x12 pixels at (4, 0)
        of the pattern). The rest of the texture keeps its grey checker. Drawn at 2x, NEAREST.''')
    clear(s)
    pixel_ortho(s)
    draw_pattern(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 16, 16, repeat_checker(16, 16, 2, (100, 100, 100, 255), (160, 160, 160, 255)))
    s('glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 2, 4, 0, 8, 12)')
    clear(s, 0.2, 0.2, 0.2)
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 16, 16, 48, 48)
    s.write()

    s = Stream('tex_texsubimage2d', 'glTexSubImage2D replaces a rectangle of texels; other texels keep their values', '''
        GL 1.5 section 3.8.2: glTexSubImage2D(level 0, xoffset 1, yoffset 2, 2x2) of a 4x4
        texture, and a second call at (0, 0) of 1x1 with GL_BGRA data: only those texels change.
        Then level 0 of a second texture is re-specified with glTexImage2D at another size
        (2x2): the new size is used.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, [255 255 255 255  200 200 200 255  150 150 150 255  100 100 100 255])')
    s('glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, [255 0 0 255])')
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 4, 16, 36, 48)
    s('glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, flat(palette4x4()))
    teximage2d(s, 2, 2, flat([(250, 250, 250, 255), (10, 10, 10, 255), (10, 10, 10, 255), (250, 250, 250, 255)]))
    quad(s, 42, 24, 58, 40)
    s.write()


# ------------------------------------------------------------------ misc ---

@case
def misc():
    s = Stream('tex_matrix_rotate_scale', 'the texture matrix: rotation by 30 degrees and scaling by 2 of the texture coordinates', '''
        GL 1.5 section 2.10.2: texture coordinates are multiplied by the texture matrix
        (glMatrixMode(GL_TEXTURE)) before lookup. Left: rotated 30 degrees about (0.5, 0.5);
        right: scaled by 2 (two repeats) and translated by 0.125. NEAREST, REPEAT, a 4x4 texture.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    rgba_texture(s)
    s('glEnable(GL_TEXTURE_2D)', 'glMatrixMode(GL_TEXTURE)', 'glTranslatef(0.5, 0.5, 0)', 'glRotatef(30, 0, 0, 1)',
      'glTranslatef(-0.5, -0.5, 0)', 'glMatrixMode(GL_MODELVIEW)')
    quad(s, 2, 16, 30, 44)
    s('glMatrixMode(GL_TEXTURE)', 'glLoadIdentity()', 'glTranslatef(0.125, 0, 0)', 'glScalef(2, 2, 1)', 'glMatrixMode(GL_MODELVIEW)')
    quad(s, 34, 16, 62, 44)
    s.write()

    s = Stream('tex_perspective_correct', 'perspective-correct texturing on a strongly receding quad (hint NICEST)', '''
        GL 1.5 section 3.8 and 3.5.1 (equation 3.6): texture coordinates are interpolated
        perspective-correctly (s/w, t/w, 1/w), so the squares of a checkerboard on a quad
        receding to 1/8 of its near width shrink towards the far edge and stay straight across
        the diagonal where the two triangles meet (an affine interpolation bends them there).
        GL_PERSPECTIVE_CORRECTION_HINT NICEST; an 8x8 checker, NEAREST, no mipmaps.''')
    clear(s)
    s('glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)')
    s('glMatrixMode(GL_PROJECTION)', 'glLoadIdentity()', 'glFrustum(-0.5*$ASPECT, 0.5*$ASPECT, -0.5, 0.5, 1, 30)',
      'glMatrixMode(GL_MODELVIEW)', 'glLoadIdentity()')
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 8, 8, flat(checker(8, 8, 1, (230, 230, 230, 255), (40, 60, 160, 255))))
    s('glEnable(GL_TEXTURE_2D)', 'glBegin(GL_QUADS)')
    for (x, z, u, v) in ((-1, -1.2, 0, 0), (1, -1.2, 1, 0), (1, -9.6, 1, 1), (-1, -9.6, 0, 1)):
        s('  glTexCoord2f(%d, %d)' % (u, v), '  glVertex3f(%d, -0.5, %s)' % (x, fmt_num(z)))
    s('glEnd()')
    s.write()

    s = Stream('tex_perspective_hint_fastest', 'GL_PERSPECTIVE_CORRECTION_HINT FASTEST where w is constant (screen-parallel quads)', '''
        GL 1.5 section 5.6: the hint FASTEST allows linear (screen-space) interpolation of
        texture coordinates, which differs from perspective-correct interpolation only where w
        varies across a primitive, so the hint's effect is implementation-dependent there and this
        case uses quads parallel to the screen under a perspective projection (w constant per
        quad): both must give the same texture. A 4x4 texture, NEAREST, two quads at depths 2 and 4.''')
    clear(s)
    s('glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST)')
    s('glMatrixMode(GL_PROJECTION)', 'glLoadIdentity()', 'glFrustum(-0.5*$ASPECT, 0.5*$ASPECT, -0.5, 0.5, 1, 30)',
      'glMatrixMode(GL_MODELVIEW)', 'glLoadIdentity()')
    bind_new(s)
    rgba_texture(s)
    s('glEnable(GL_TEXTURE_2D)')
    for (cx, z, h) in ((-0.5, -2, 0.7), (0.9, -4, 1.2)):
        s('glBegin(GL_QUADS)')
        for (dx, dy, u, v) in ((-1, -1, 0, 0), (1, -1, 1, 0), (1, 1, 1, 1), (-1, 1, 0, 1)):
            s('  glTexCoord2f(%d, %d)' % (u, v), '  glVertex3f(%s, %s, %s)' % (fmt_num(cx + dx * h), fmt_num(dy * h), z))
        s('glEnd()')
    s.write()

    for sep in (True, False):
        name = 'tex_sphere_lit_separate_specular' if sep else 'tex_sphere_lit_single_color'
        s = Stream(name, 'a lit, textured sphere (gluQuadricTexture) with %s' % ('GL_SEPARATE_SPECULAR_COLOR' if sep else 'GL_SINGLE_COLOR'), f'''
            GL 1.5 sections 2.14.8 and 3.9 (1.2 separate specular): with LIGHT_MODEL_COLOR_CONTROL
            {'SEPARATE_SPECULAR_COLOR the specular term bypasses texturing and is added after it (colour sum), so the highlight stays white over the dark texels' if sep else 'SINGLE_COLOR the specular term is part of the primary colour and is MODULATEd by the texture, so the highlight takes the texels colour'}.
            gluSphere(1.2, 32, 20) with gluQuadricTexture(GL_TRUE) (s around, t from pole to pole),
            an 8x8 checker texture LINEAR, one directional light, shininess 20.''')
        clear(s, depth=True)
        s('glEnable(GL_DEPTH_TEST)', 'glEnable(GL_CULL_FACE)')
        perspective_camera(s)
        s('glEnable(GL_LIGHTING)', 'glEnable(GL_LIGHT0)', 'glLightfv(GL_LIGHT0, GL_POSITION, [0.5 0.7 1 0])',
          'glLightfv(GL_LIGHT0, GL_SPECULAR, [1 1 1 1])',
          'glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.9 0.9 0.9 1])', 'glMaterialfv(GL_FRONT, GL_SPECULAR, [0.9 0.9 0.9 1])',
          'glMaterialf(GL_FRONT, GL_SHININESS, 20)',
          'glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_%s)' % ('SEPARATE_SPECULAR_COLOR' if sep else 'SINGLE_COLOR'))
        bind_new(s)
        tex_params(s, min_f='GL_LINEAR', mag_f='GL_LINEAR')
        teximage2d(s, 8, 8, flat(checker(8, 8, 1, (240, 200, 80, 255), (30, 40, 120, 255))))
        s('glEnable(GL_TEXTURE_2D)', 'gluQuadricTexture(GL_TRUE)', 'glRotatef(-70, 1, 0, 0)', 'gluSphere(1.2, 32, 20)')
        s.write()

    s = Stream('tex_points_lines', 'textured points and lines: the texture coordinate of each vertex, constant along a point', '''
        GL 1.5 sections 3.3 and 3.4: point and line fragments are textured with the texture
        coordinates of the vertex (points: the same for the whole point) or interpolated along
        the line. Points of size 5 at texel centres of a 4x4 texture (NEAREST) and lines of
        width 1 and 3 across it. CLAMP_TO_EDGE: line ends at s or t = 0 and 1 may be sampled a
        fraction of a texel outside the range (where the fragment centre lies past the vertex).''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    rgba_texture(s)
    tex_params(s, wrap_s='GL_CLAMP_TO_EDGE', wrap_t='GL_CLAMP_TO_EDGE')
    s('glEnable(GL_TEXTURE_2D)', 'glPointSize(5)', 'glBegin(GL_POINTS)')
    for k in range(8):
        u, v = (k % 4 + 0.5) / 4, (k // 4 + 0.5) / 4
        s('  glTexCoord2f(%s, %s)' % (fmt_num(u), fmt_num(v)), '  glVertex2f(%d.5, %d.5)' % (8 + 14 * (k % 4), 44 + 12 * (k // 4)))
    s('glEnd()')
    for (w, y) in ((1, 12.5), (3, 26.5)):
        s('glLineWidth(%d)' % w, 'glBegin(GL_LINES)', '  glTexCoord2f(0, 0.375)', '  glVertex2f(4, %s)' % y,
          '  glTexCoord2f(1, 0.375)', '  glVertex2f(60, %s)' % y, 'glEnd()')
    s('glLineWidth(1)', 'glBegin(GL_LINES)', '  glTexCoord2f(0.125, 0)', '  glVertex2f(4.5, 4)', '  glTexCoord2f(0.875, 1)',
      '  glVertex2f(58.5, 36)', 'glEnd()')
    s.write()

    s = Stream('tex_bitmap_textured', 'glBitmap with texturing on: the fragments take the raster position\'s texture coordinates', xfail=[
        'Mesa 22.3.6 (st/mesa bitmap cache) draws each glBitmap with the texture coordinates of the NEXT glRasterPos: '
        'measured, the first frame shows the texel at the second bitmap\'s coordinates (texel 14 instead of 0) and the cross '
        'the third\'s; GL 1.5 sections 2.13 and 3.7 give each bitmap the coordinates captured by its own glRasterPos'], comment='''
        GL 1.5 sections 2.13 and 3.7: glRasterPos captures the current texture coordinates
        (transformed) with the raster position; the fragments of glBitmap use them (and the
        raster colour), so every bitmap fragment gets the one texel at that coordinate. Two
        8x8 bitmaps (a frame and a cross) at coordinates of different texels, MODULATE with the raster colour.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    rgba_texture(s)
    s('glEnable(GL_TEXTURE_2D)', 'glPixelStorei(GL_UNPACK_ALIGNMENT, 1)')
    frame = [0xFF, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xFF]
    cross = [0x18, 0x18, 0x18, 0xFF, 0xFF, 0x18, 0x18, 0x18]
    for k, (bits, (u, v), col) in enumerate(((frame, (0.125, 0.125), '1, 1, 1'), (cross, (0.625, 0.875), '1, 0.8, 0.6'),
                                            (frame, (0.875, 0.375), '1, 1, 1'))):
        s('glColor3f(%s)' % col, 'glTexCoord2f(%s, %s)' % (fmt_num(u), fmt_num(v)), 'glRasterPos2i(%d, %d)' % (8 + 18 * k, 24),
          'glBitmap(8, 8, 0, 0, 0, 0, %s)' % arr(bits))
    s.write()

    s = Stream('tex_fog_blend', 'textured quads with linear fog and blending', '''
        GL 1.5 sections 3.8.13, 3.10 and 4.1.7: the texture environment comes first, then fog
        (3.10, by eye depth), then blending. Three textured quads (REPLACE) at depths 2, 4 and 6
        with GL_LINEAR fog (start 1.5, end 7, grey), the front ones blended at alpha 0.7
        (MODULATE of the alpha) over the rest.''')
    clear(s, depth=True)
    s('glEnable(GL_DEPTH_TEST)')
    s('glMatrixMode(GL_PROJECTION)', 'glLoadIdentity()', 'glFrustum(-0.5*$ASPECT, 0.5*$ASPECT, -0.5, 0.5, 1, 30)',
      'glMatrixMode(GL_MODELVIEW)', 'glLoadIdentity()')
    s('glEnable(GL_FOG)', 'glFogi(GL_FOG_MODE, GL_LINEAR)', 'glFogf(GL_FOG_START, 1.5)', 'glFogf(GL_FOG_END, 7)',
      'glFogfv(GL_FOG_COLOR, [0.5 0.5 0.55 1])')
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glEnable(GL_TEXTURE_2D)', 'glEnable(GL_BLEND)', 'glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)',
      'glColor4f(1, 1, 1, 0.7)')
    for (cx, z, h) in ((1.2, -6, 1.6), (0.3, -4, 1.0), (-0.5, -2, 0.45)):
        s('glBegin(GL_QUADS)')
        for (dx, dy, u, v) in ((-1, -1, 0, 0), (1, -1, 1, 0), (1, 1, 1, 1), (-1, 1, 0, 1)):
            s('  glTexCoord2f(%d, %d)' % (u, v), '  glVertex3f(%s, %s, %s)' % (fmt_num(cx + dx * h), fmt_num(dy * h), z))
        s('glEnd()')
    s.write()

    s = Stream('tex_alpha_test_cutout', 'alpha test on texture alpha: a cut-out (foliage style) texture over a quad', '''
        GL 1.5 sections 3.8.13 and 4.1.4: the alpha test sees the textured fragment's alpha.
        An 8x8 RGBA texture whose alpha is 0 or 1 in a leaf-like pattern, REPLACE, NEAREST,
        glAlphaFunc(GL_GREATER, 0.5): the transparent texels are discarded (no blending), so
        the bars behind show through, and the depth buffer is not written there (a later
        quad behind shows through the holes).''')
    clear(s, depth=True)
    pixel_ortho(s)
    s('glEnable(GL_DEPTH_TEST)')
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    pat = ['..####..', '.######.', '##.##.##', '########', '.######.', '...##...', '...##...', '..####..']
    px = [((40, 170, 40, 255) if ch == '#' else (255, 0, 255, 0)) for row in reversed(pat) for ch in row]
    teximage2d(s, 8, 8, flat(px))
    s('glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)', 'glEnable(GL_TEXTURE_2D)',
      'glEnable(GL_ALPHA_TEST)', 'glAlphaFunc(GL_GREATER, 0.5)')
    quad(s, 8, 8, 48, 48)
    s('glDisable(GL_TEXTURE_2D)', 'glDisable(GL_ALPHA_TEST)', 'glColor3f(0.9, 0.5, 0.1)',
      'glBegin(GL_QUADS)', '  glVertex3f(20, 20, -0.5)', '  glVertex3f(60, 20, -0.5)', '  glVertex3f(60, 60, -0.5)',
      '  glVertex3f(20, 60, -0.5)', 'glEnd()')
    s.write()

    s = Stream('tex_display_list', 'display lists containing glBindTexture, glTexImage2D, glTexParameter and glTexEnv', '''
        GL 1.5 section 5.4: glBindTexture, glTexImage2D, glTexParameter and glTexEnv are
        compiled into display lists (glGenTextures and glDeleteTextures are not). List 1
        defines texture 2's image and parameters; list 2 binds texture 1 or 2 and draws a quad
        with an environment. glTexImage2D in the list is executed at compile time: no
        (GL_COMPILE), then at glCallList. Texture 1 is defined outside the lists.''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glBindTexture(GL_TEXTURE_2D, 1)')
    rgba_texture(s)
    s('glNewList(1, GL_COMPILE)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST', wrap_s='GL_CLAMP_TO_EDGE', wrap_t='GL_CLAMP_TO_EDGE')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glEndList()')
    s('glNewList(2, GL_COMPILE)', 'glBindTexture(GL_TEXTURE_2D, 1)', 'glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)')
    quad(s, 4, 4, 28, 28)
    s('glBindTexture(GL_TEXTURE_2D, 2)', 'glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND)',
      'glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, [0.2 0.5 0.9 1])')
    quad(s, 36, 4, 60, 28, -0.5, -0.5, 1.5, 1.5)
    s('glEndList()')
    s('glEnable(GL_TEXTURE_2D)', 'glCallList(1)', 'glColor3f(1, 0.8, 0.6)', 'glCallList(2)')
    s('glTranslatef(0, 32, 0)', 'glColor3f(0.6, 0.8, 1)', 'glCallList(2)')
    s.write()

    s = Stream('tex_pushattrib_texture_bit', 'glPushAttrib(GL_TEXTURE_BIT) / glPopAttrib restore bindings, enables, environment, texgen and parameters', '''
        GL 1.5 section 6.1.12, table 6.x (texture attribute group): glPushAttrib(GL_TEXTURE_BIT)
        saves the enables, the current binding of each target, the texture environment, texgen
        state and the parameters of the bound textures; glPopAttrib restores them. Inside the
        push: another texture is bound, its env set to ADD, texgen enabled, TEXTURE_2D disabled
        and the first texture's MAG_FILTER changed through a re-bind. After the pop the first
        quad's state returns: texture 1, MODULATE, NEAREST, no texgen. Left: drawn before the
        push; middle: inside it; right: after the pop (must equal the left).''')
    clear(s)
    pixel_ortho(s)
    s('glGenTextures(2, _)', 'glBindTexture(GL_TEXTURE_2D, 2)')
    rgba_texture(s, 11)
    s('glBindTexture(GL_TEXTURE_2D, 1)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glEnable(GL_TEXTURE_2D)', 'glColor3f(1, 0.9, 0.7)')
    quad(s, 2, 20, 20, 38)
    s('glPushAttrib(GL_TEXTURE_BIT)', 'glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)',
      'glBindTexture(GL_TEXTURE_2D, 2)', 'glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)',
      'glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)', 'glTexGenfv(GL_S, GL_OBJECT_PLANE, [0.05 0 0 0])',
      'glEnable(GL_TEXTURE_GEN_S)')
    quad(s, 23, 20, 41, 38)
    s('glDisable(GL_TEXTURE_2D)', 'glPopAttrib()')
    quad(s, 44, 20, 62, 38)
    s.write()

    s = Stream('tex_delete_bound_texture', 'glDeleteTextures of the bound texture reverts the binding to the default texture 0', '''
        GL 1.5 section 3.8.12: deleting a bound texture object binds the default texture (name
        0) of that target in its place. Texture 0 (the default 2D texture) is given a 2x2 grey
        checker, texture 1 the palette; texture 1 is drawn, then deleted while bound: the next
        quad shows the default texture. glIsTexture(1) is now false and a re-created name 1 is
        a new, empty (so incomplete: untextured) object.''')
    clear(s)
    pixel_ortho(s)
    s('glBindTexture(GL_TEXTURE_2D, 0)')
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 2, 2, flat([(90, 90, 90, 255), (200, 200, 200, 255), (200, 200, 200, 255), (90, 90, 90, 255)]))
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glEnable(GL_TEXTURE_2D)')
    quad(s, 4, 20, 22, 38)
    s('glDeleteTextures(1, [1])')
    quad(s, 24, 20, 42, 38)
    s('glBindTexture(GL_TEXTURE_2D, 1)', 'glColor3f(0.9, 0.5, 0.1)')
    quad(s, 44, 20, 62, 38)
    s.write()

    s = Stream('tex_proxy_and_priority', 'proxy textures and priorities do not change the texture that is drawn', '''
        GL 1.5 sections 3.8.1, 3.8.11 and 3.8.12: glTexImage2D(GL_PROXY_TEXTURE_2D ...) only
        checks whether an image would fit (the result is queried with glGetTexLevelParameter);
        it does not change the bound GL_TEXTURE_2D. glPrioritizeTextures and
        glAreTexturesResident have no visible effect. The quad shows the palette texture.''')
    clear(s)
    pixel_ortho(s)
    bind_new(s)
    tex_params(s, min_f='GL_NEAREST', mag_f='GL_NEAREST')
    teximage2d(s, 4, 4, flat(palette4x4()))
    s('glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, null)',
      'glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, _)',
      'glPrioritizeTextures(1, [1], [0.25])', 'glAreTexturesResident(1, [1], _)', 'glEnable(GL_TEXTURE_2D)')
    quad(s, 16, 16, 48, 48)
    s.write()


def main():
    prefixes = sys.argv[1:]
    for fn in ALL:
        if not prefixes or any(fn.__name__.startswith(p) for p in prefixes):
            fn()


if __name__ == '__main__':
    main()
