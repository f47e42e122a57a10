"""The interpreter back end end to end on hand-built frames: orientation, perspective, depth, blending, discard,
texture LOD through quads."""

from __future__ import annotations

import numpy as np
from raster_kit import NO_CULL, draw_pass, frame, solid_mips, texture_fragment, window_to_clip

from ffpipe.ffp.states import ENUMS
from ffpipe.frame import BoundSampler, TextureImage
from ffpipe.ir import nodes as ir
from ffpipe.ir.module import RenderState, SamplerState
from ffpipe.ir.types import BOOL, FLOAT, FLOAT2, FLOAT4
from ffpipe.raster import InterpBackend

CMP, BLEND, BLENDOP = ENUMS["CMP"], ENUMS["BLEND"], ENUMS["BLENDOP"]
POINT, CLAMP = ENUMS["TEXF"]["POINT"], ENUMS["TADDRESS"]["CLAMP"]
RED, GREEN = (1.0, 0.0, 0.0, 1.0), (0.0, 1.0, 0.0, 1.0)


def render(f):
    return InterpBackend().render(f)


def test_image_row_zero_is_the_top_of_the_screen():
    # A triangle in the top-left quadrant of clip space (y up in clip space).
    pos = [[-1, 0, 0.5, 1], [0, 1, 0.5, 1], [-1, 1, 0.5, 1]]
    img = render(frame(pos, [0, 1, 2], size=(8, 8), attributes={"COLOR0": [RED] * 3}))
    covered = np.argwhere(img[:, :, 0] == 255)
    assert covered.size and covered[:, 0].max() < 4 and covered[:, 1].max() < 4


def test_d3d9_pixel_centres_cover_a_rectangle_by_the_top_left_rule():
    # In D3D screen space (y down, pixel centres at integers) the rectangle x in [2, 6], y in [2, 5] covers
    # columns 2..5 and rows 2..4: D3D9's top-left rule owns the top and left edges.
    size = (10, 8)
    sx = np.array([2.0, 6.0, 6.0, 2.0])
    sy = np.array([2.0, 2.0, 5.0, 5.0])
    pos = np.column_stack([sx / size[0] * 2 - 1, 1 - sy / size[1] * 2, np.full(4, 0.5), np.ones(4)])
    f = frame(pos, [0, 1, 2, 0, 2, 3], size=size, attributes={"COLOR0": [RED] * 4}, pixel_center="d3d9")
    covered = render(f)[:, :, 0] == 255
    expected = np.zeros((8, 10), dtype=bool)
    expected[2:5, 2:6] = True
    assert np.array_equal(covered, expected)


def test_full_screen_quad_covers_every_pixel_in_both_pixel_centre_modes():
    pos = [[-1, -1, 0.5, 1], [1, -1, 0.5, 1], [1, 1, 0.5, 1], [-1, 1, 0.5, 1]]
    for mode in ("d3d9", "gl"):
        img = render(frame(pos, [0, 1, 2, 0, 2, 3], size=(9, 7), attributes={"COLOR0": [RED] * 4},
                           pixel_center=mode))
        assert np.all(img[:, :, 0] == 255), mode


# ----------------------------------------------------------------- perspective-correct interpolation


def _checker(n: int) -> TextureImage:
    ty, tx = np.mgrid[0:n, 0:n]
    white = ((tx + ty) % 2 == 0)[:, :, None]
    texels = np.where(white, np.uint8(255), np.uint8(0)).astype(np.uint8)
    texels = np.concatenate([texels.repeat(3, axis=2), np.full((n, n, 1), 255, np.uint8)], axis=2)
    return TextureImage([texels])


def test_checker_on_a_receding_quad_is_perspective_correct():
    w, h, n = 32, 32, 8
    # A planar quad receding like a road: bottom edge at w = 1 spanning the screen, top edge at w = 4
    # (homogeneous x still -1..1, so a quarter of the width on screen). Clip position is linear in (u, v):
    # (x, y, w) = (2u - 1, 4 - 5v, 4 - 3v).
    pos = [[-1, -1, 0.5, 1], [1, -1, 0.5, 1], [1, 4, 2.0, 4], [-1, 4, 2.0, 4]]
    uv = [[0, 1], [1, 1], [1, 0], [0, 0]]
    state = SamplerState(min_filter=POINT, mag_filter=POINT, address_u=CLAMP, address_v=CLAMP)
    f = frame(pos, [0, 1, 2, 0, 2, 3], size=(w, h), attributes={"TEXCOORD0": uv}, fragment=texture_fragment(),
              samplers={"tex": BoundSampler(_checker(n), state)}, clear=(0, 0, 1, 1))
    img = render(f)
    # By hand, from the geometry: a pixel centre at NDC (xn, yn) sees y/w = yn, so v = 4(1 - yn) / (5 - 3yn),
    # and x/w = xn gives u = (xn * (4 - 3v) + 1) / 2.
    yn = (np.arange(h)[:, None] + 0.5) / h * 2 - 1
    xn = (np.arange(w)[None, :] + 0.5) / w * 2 - 1
    v = 4 * (1 - yn) / (5 - 3 * yn) + 0 * xn
    u = (xn * (4 - 3 * v) + 1) / 2
    safe = (np.abs(v * n - np.round(v * n)) > 0.05) & (np.abs(u * n - np.round(u * n)) > 0.05) & \
        (u > 0) & (u < 1)
    expected_white = (np.floor(u * n) + np.floor(v * n)) % 2 == 0
    gl = img[::-1]  # back to GL rows
    assert np.all(gl[safe, 2] == np.where(expected_white[safe], 255, 0))
    assert safe.sum() > 200
    # The check can tell: screen-affine interpolation of v (linear in yn) lands in other cells on many pixels.
    v_affine = (1 - yn) / 2 + 0 * xn
    affine_white = (np.floor(u * n) + np.floor(v_affine * n)) % 2 == 0
    assert (affine_white[safe] != expected_white[safe]).mean() > 0.3


def test_varyings_are_interpolated_perspective_correctly_at_a_hand_computed_pixel():
    # One triangle; vertex 2 has w = 3. A varying equal to 1 at vertex 1 only.
    size = (16, 16)
    pos = np.array([[-1, -1, 0.5, 1], [1, -1, 0.5, 1], [-3, 3, 1.5, 3]], np.float32)
    col = [[0, 0, 0, 1], [1, 0, 0, 1], [0, 0, 0, 1]]
    img = render(frame(pos, [0, 1, 2], size=size, attributes={"COLOR0": col}))
    # Pixel (i=4, j=4) GL: centre (4.5, 4.5); screen barycentrics of (0,0),(16,0),(0,16): b1 = 4.5/16,
    # b2 = 4.5/16. Perspective: (b1/1) / (b0/1 + b1/1 + b2/3).
    b1 = b2 = 4.5 / 16
    b0 = 1 - b1 - b2
    red = b1 / (b0 + b1 + b2 / 3)
    assert img[16 - 1 - 4, 4, 0] == round(red * 255)


# ----------------------------------------------------------------- depth test and primitive order


def _two_triangles(z_first, z_second, render_state, size=(8, 8)):
    quad = [(0, 0), (8, 0), (0, 8)]
    pos = np.concatenate([window_to_clip(quad, size, z=z_first), window_to_clip(quad, size, z=z_second)])
    colors = [RED] * 3 + [GREEN] * 3
    img = render(frame(pos, [0, 1, 2, 3, 4, 5], size=size, attributes={"COLOR0": colors}, render=render_state))
    return img[7, 0]  # a covered pixel (GL row 0, column 0)


def rs(**kw):
    return RenderState(cull_mode=NO_CULL.cull_mode, **kw)


def test_nearer_fragment_wins_in_either_order_with_lessequal():
    assert tuple(_two_triangles(0.2, 0.7, rs())[:2]) == (255, 0)
    assert tuple(_two_triangles(0.7, 0.2, rs())[:2]) == (0, 255)


def test_equal_depth_later_primitive_wins_with_lessequal_and_loses_with_less():
    assert tuple(_two_triangles(0.5, 0.5, rs(z_func=CMP["LESSEQUAL"]))[:2]) == (0, 255)
    assert tuple(_two_triangles(0.5, 0.5, rs(z_func=CMP["LESS"]))[:2]) == (255, 0)


def test_greater_passes_nothing_against_the_cleared_depth_and_always_passes_everything():
    # Depth is cleared to 1.0, so with GREATER nothing in [0, 1) passes at all; with ALWAYS the later wins.
    assert tuple(_two_triangles(0.2, 0.7, rs(z_func=CMP["GREATER"]))[:3]) == (0, 0, 0)
    assert tuple(_two_triangles(0.2, 0.7, rs(z_func=CMP["ALWAYS"]))[:2]) == (0, 255)


def test_depth_disabled_or_unwritten_lets_the_later_primitive_through():
    assert tuple(_two_triangles(0.2, 0.7, rs(z_enable=False))[:2]) == (0, 255)
    assert tuple(_two_triangles(0.2, 0.7, rs(z_write=False))[:2]) == (0, 255)


def _two_passes(second_func):
    size = (8, 8)
    pos = window_to_clip([(0, 0), (8, 0), (0, 8)], size, z=0.37)
    first = draw_pass(rs())
    second = draw_pass(rs(z_func=second_func, alpha_blend=True, src_blend=BLEND["ONE"], dest_blend=BLEND["ONE"]))
    f = frame(pos, [0, 1, 2], size=size, attributes={"COLOR0": [(0.5, 0, 0, 0.5)] * 3}, passes=[first, second])
    img = render(f)
    assert tuple(img[0, 7]) == (0, 0, 0, 255)  # outside the triangle: clear colour
    return tuple(int(c) for c in img[7, 0])


def test_second_pass_over_the_same_geometry_passes_an_equal_depth_test():
    # Pass 1 stores 0.5 -> 128; pass 2 adds 0.5 to 128/255 -> saturates to 255 only if its fragments pass.
    assert _two_passes(CMP["EQUAL"]) == (255, 0, 0, 255)
    assert _two_passes(CMP["LESSEQUAL"]) == (255, 0, 0, 255)
    assert _two_passes(CMP["LESS"]) == (128, 0, 0, 128)


# ----------------------------------------------------------------- blending and write mask


def _blend(render_state, src=(1.0, 0.0, 0.0, 0.3), clear=(0.2, 0.4, 0.6, 1.0)):
    size = (4, 4)
    pos = window_to_clip([(0, 0), (8, 0), (0, 8)], size)
    img = render(frame(pos, [0, 1, 2], size=size, attributes={"COLOR0": [src] * 3}, render=render_state,
                       clear=clear))
    return tuple(int(c) for c in img[3, 0])


def test_src_alpha_blend_against_the_stored_bytes():
    # dst = (51, 102, 153, 255)/255 = (0.2, 0.4, 0.6, 1); out = 0.3*src + 0.7*dst:
    # R 0.3 + 0.14 = 0.44 -> 112.2; G 0.28 -> 71.4; B 0.42 -> 107.1; A 0.09 + 0.7 = 0.79 -> 201.45
    assert _blend(rs(alpha_blend=True, src_blend=BLEND["SRCALPHA"], dest_blend=BLEND["INVSRCALPHA"])) == \
        (112, 71, 107, 201)


def test_blend_ops_subtract_and_max():
    # ONE, ONE with REVSUBTRACT: dst - src = (0.2 - 1, 0.4, 0.6, 1 - 0.25) -> (0, 102, 153, 191.25)
    state = rs(alpha_blend=True, src_blend=BLEND["ONE"], dest_blend=BLEND["ONE"], blend_op=BLENDOP["REVSUBTRACT"])
    assert _blend(state, src=(1.0, 0.0, 0.0, 0.25)) == (0, 102, 153, 191)
    # MAX ignores factors: (1, 0.4, 0.6, 1)
    state = rs(alpha_blend=True, src_blend=BLEND["ZERO"], dest_blend=BLEND["ZERO"], blend_op=BLENDOP["MAX"])
    assert _blend(state) == (255, 102, 153, 255)


def test_blend_factor_constant():
    # BLENDFACTOR (0.5, 0.5, 0.5, 0.5) for src, ZERO for dst: 0.5 * (1, 0, 0, 0.3) -> (127.5 -> 128, 0, 0, 38.25)
    state = rs(alpha_blend=True, src_blend=BLEND["BLENDFACTOR"], dest_blend=BLEND["ZERO"],
               blend_factor=(0.5, 0.5, 0.5, 0.5))
    assert _blend(state) == (128, 0, 0, 38)


def test_color_write_mask_keeps_unwritten_channels():
    # Write red and blue only (1 | 4): green and alpha keep the clear bytes (102, 255).
    assert _blend(rs(color_write=1 | 4)) == (255, 102, 0, 255)


# ----------------------------------------------------------------- discard


def test_discarded_fragments_leave_the_target_untouched():
    uv = ir.Var("uv", FLOAT2, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    u = ir.Swizzle(ir.Ref(uv), (0,), FLOAT)
    prog = ir.Program(ir.FRAGMENT, "fs", inputs=[uv], outputs=[o],
                      body=[ir.Assign(o, ir.Const(FLOAT4, (1.0, 1.0, 1.0, 1.0))),
                            ir.Discard(ir.Binary("<", u, ir.Const(FLOAT, (0.5,)), BOOL))])
    size = (8, 8)
    pos = window_to_clip([(0, 0), (8, 0), (8, 8), (0, 8)], size)
    uvs = [[0, 0], [1, 0], [1, 1], [0, 1]]
    img = render(frame(pos, [0, 1, 2, 0, 2, 3], size=size, attributes={"TEXCOORD0": uvs}, fragment=prog))
    assert np.all(img[:, :4, 0] == 0) and np.all(img[:, 4:, 0] == 255)


# ----------------------------------------------------------------- level of detail through quads


def _lod_frame(tri_window, bias=0.0, uv_scale=4.0):
    size = (16, 16)
    pts = [(0, 0), (16, 0), (16, 16), (0, 16)] if tri_window is None else tri_window
    pos = window_to_clip(pts, size)
    uvs = np.asarray(pts, dtype=np.float32) / 16 * uv_scale  # du/dx = uv_scale / 16 per pixel
    idx = [0, 1, 2, 0, 2, 3] if tri_window is None else [0, 1, 2]
    state = SamplerState(min_filter=POINT, mag_filter=POINT, mip_filter=POINT, mip_lod_bias=bias)
    return frame(pos, idx, size=size, attributes={"TEXCOORD0": uvs}, fragment=texture_fragment(),
                 samplers={"tex": BoundSampler(solid_mips(64), state)})


def test_mip_level_follows_screen_derivatives():
    # 64 texels * (4/16) per pixel = 16 texels per pixel: lambda = 4, level 4 (red 50) everywhere.
    assert np.all(render(_lod_frame(None))[:, :, 0] == 50)
    assert np.all(render(_lod_frame(None, bias=-1.0))[:, :, 0] == 40)
    assert np.all(render(_lod_frame(None, uv_scale=1.0))[:, :, 0] == 30)  # 4 texels per pixel: level 2


def test_helper_pixels_give_derivatives_to_a_triangle_covering_one_pixel_of_a_quad():
    # A sliver covering only pixel (5, 5) (GL) of its quad: the helpers still carry the uv gradient.
    img = render(_lod_frame([(5.2, 5.2), (5.9, 5.3), (5.3, 5.9)]))
    red = img[::-1, :, 0]
    assert red[5, 5] == 50 and (red > 0).sum() == 1


def test_timings_name_each_stage():
    b = InterpBackend()
    b.render(_lod_frame(None))
    assert set(b.timings) == {"vertex", "raster", "fragment", "merge"}
    assert all(v > 0 for v in b.timings.values())  # every stage ran on this frame


def test_vertex_stage_outputs_reach_the_fragment_stage_by_semantic():
    # A vertex program computing TEXCOORD3 from COLOR0; the fragment program reads TEXCOORD3.
    c = ir.Var("c", FLOAT4, ir.INPUT, "COLOR0")
    p = ir.Var("p", FLOAT4, ir.INPUT, "POSITION0")
    op = ir.Var("op", FLOAT4, ir.OUTPUT, "POSITION0")
    t3 = ir.Var("t3", FLOAT4, ir.OUTPUT, "TEXCOORD3")
    vs = ir.Program(ir.VERTEX, "vs", inputs=[p, c], outputs=[op, t3],
                    body=[ir.Assign(op, ir.Ref(p)), ir.Assign(t3, ir.Swizzle(ir.Ref(c), (2, 1, 0, 3), FLOAT4))])
    i3 = ir.Var("i3", FLOAT4, ir.INPUT, "TEXCOORD3")
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    fs = ir.Program(ir.FRAGMENT, "fs", inputs=[i3], outputs=[o], body=[ir.Assign(o, ir.Ref(i3))])
    size = (4, 4)
    pos = window_to_clip([(0, 0), (8, 0), (0, 8)], size)
    img = render(frame(pos, [0, 1, 2], size=size, attributes={"COLOR0": [(1, 0, 0, 1)] * 3}, vertex=vs,
                       fragment=fs))
    assert tuple(img[3, 0]) == (0, 0, 255, 255)


def test_clipping_at_the_near_plane_keeps_interpolated_values():
    # Vertex 0 lies in front of the near plane (z < 0) but w > 0, so the attribute function over the screen
    # is the unclipped triangle's: compute it by hand from the original vertices at every pixel.
    size = (16, 16)
    pos = np.array([[-0.8, -0.8, -0.3, 1.0], [1.6, -1.2, 1.0, 2.0], [-0.5, 1.8, 1.0, 2.0]], np.float32)
    red = np.array([0.0, 1.0, 0.25])
    colors = [[r, 0, 0, 1] for r in red]
    gl = render(frame(pos, [0, 1, 2], size=size, attributes={"COLOR0": colors}, clear=(0, 0, 1, 0)))[::-1]
    win = (pos[:, :2] / pos[:, 3:4] + 1) * 8
    m = np.array([win[1] - win[0], win[2] - win[0]]).T
    inside_clipped, inside_drawn = 0, 0
    for j in range(16):
        for i in range(16):
            b1, b2 = np.linalg.solve(m, np.array([i + 0.5, j + 0.5]) - win[0])
            b = np.array([1 - b1 - b2, b1, b2])
            if b.min() < 0.02:  # outside or too near an edge to call
                continue
            depth = b @ (pos[:, 2] / pos[:, 3])
            covered = gl[j, i, 3] == 255
            if depth < -0.02:
                assert not covered, (i, j)  # in front of the near plane: clipped away
                inside_clipped += 1
            elif depth > 0.02:
                q = b / pos[:, 3]
                assert covered and abs(int(gl[j, i, 0]) - (q / q.sum()) @ red * 255) <= 1.0, (i, j)
                inside_drawn += 1
    assert inside_clipped > 3 and inside_drawn > 10


def test_empty_geometry_draws_nothing():
    f = frame(np.zeros((0, 4)), np.zeros((0,), np.int32), size=(4, 4), clear=(0.2, 0.2, 0.2, 1))
    assert np.all(render(f) == np.array([51, 51, 51, 255]))
