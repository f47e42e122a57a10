"""The conformance scene: distinct values for every argument source, as an effect text a case completes.

Every source a texture stage can read has its own value (bytes chosen so that no two channels of two
sources agree), stage textures are 4x4 grids of distinct texels sampled at texel centres with POINT
filtering, and stage 2's bump texture perturbs stage 3's coordinate onto another texel centre. A case adds
its stage states to the pass; the same text, written out, is the case's reproduction file.
"""

from __future__ import annotations

# Bytes of each source (R, G, B, A).
DIFFUSE = (204, 77, 140, 166)
SPECULAR = (38, 153, 89, 102)
TFACTOR = (89, 191, 128, 64)
CONSTANTS = ((153, 51, 217, 140), (64, 115, 30, 230), (230, 204, 102, 25), (20, 90, 180, 120))
BUMP_TEXEL = (192, 96, 160, 200)  # du = 64/127, dv = -32/127, luminance 160/255
STAGES = 4
# Each stage reads TEXCOORDn at a texel centre of its 4x4 grid; stage 3's coordinate moves by the bump.
TEXCOORDS = ((0.375, 0.625), (0.625, 0.125), (0.125, 0.875), (0.875, 0.375))
# Grid texels: frac(seed + x * step_x + y * step_y) per channel for texel (x, y).
GRID_SEEDS = (
    ((0.13, 0.61, 0.37, 0.83), (0.29, 0.17, 0.11, 0.23), (0.07, 0.43, 0.31, 0.19)),
    ((0.71, 0.23, 0.53, 0.41), (0.19, 0.31, 0.07, 0.13), (0.37, 0.11, 0.23, 0.29)),
    ((0.47, 0.89, 0.19, 0.59), (0.11, 0.07, 0.37, 0.17), (0.23, 0.19, 0.13, 0.41)),
    ((0.31, 0.43, 0.79, 0.27), (0.23, 0.13, 0.19, 0.31), (0.17, 0.37, 0.29, 0.07)),
)


def _float4(color: tuple[int, ...]) -> str:
    return "float4(" + ", ".join(f"{c / 255:.9g}" for c in color) + ")"


def _d3dcolor(color: tuple[int, ...]) -> str:
    r, g, b, a = color
    return f"0x{a:02x}{r:02x}{g:02x}{b:02x}"


def prelude() -> str:
    """Parameters, texture shaders and the vertex program every case shares."""
    lines = ["// ffpipe conform scene: each argument source has a distinct value.",
             f"float4 DiffuseColor = {_float4(DIFFUSE)};",
             f"float4 SpecularColor = {_float4(SPECULAR)};"]
    lines += [f"float2 StageCoord{n} = float2({u}, {v});" for n, (u, v) in enumerate(TEXCOORDS)]
    for n, (seed, sx, sy) in enumerate(GRID_SEEDS):
        lines += [f"float4 Grid{n}(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR",
                  "{",
                  "    float2 c = floor(uv * 4.0);",
                  f"    return frac(float4{seed} + c.x * float4{sx} + c.y * float4{sy});",
                  "}",
                  f'texture GridTexture{n} < string function = "Grid{n}"; int width = 4; int height = 4; >;']
    lines += ["float4 BumpTexel(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR",
              "{",
              f"    return {_float4(BUMP_TEXEL)};",
              "}",
              'texture BumpTexture < string function = "BumpTexel"; int width = 4; int height = 4; >;',
              "struct VS_OUTPUT",
              "{",
              "    float4 Position : POSITION;",
              "    float4 Diffuse : COLOR0;",
              "    float4 Specular : COLOR1;"]
    lines += [f"    float2 Coord{n} : TEXCOORD{n};" for n in range(STAGES)]
    lines += ["};",
              "VS_OUTPUT ConformVS(float4 pos : POSITION)",
              "{",
              "    VS_OUTPUT o;",
              "    o.Position = pos;",
              "    o.Diffuse = DiffuseColor;",
              "    o.Specular = SpecularColor;"]
    lines += [f"    o.Coord{n} = StageCoord{n};" for n in range(STAGES)]
    lines += ["    return o;", "}"]
    return "\n".join(lines) + "\n"


def scene_states() -> list[str]:
    """Pass states every case shares: programs, TFACTOR and the per-stage constants."""
    states = ["VertexShader = compile vs_2_0 ConformVS();", "PixelShader = NULL;",
              f"TextureFactor = {_d3dcolor(TFACTOR)};"]
    states += [f"Constant[{n}] = {_d3dcolor(c)};" for n, c in enumerate(CONSTANTS)]
    return states


def effect_text(case_states: list[str], title: str) -> str:
    """A whole effect: the prelude and one technique whose pass holds the scene's and the case's states."""
    body = "\n".join(f"        {s}" for s in scene_states() + case_states)
    return (f"// {title}\n{prelude()}\ntechnique Case\n{{\n    pass P0\n    {{\n{body}\n    }}\n}}\n")
