"""A seeded generator of valid effects for the verify fuzzer: random pass states (texture stages, samplers,
blending, alpha test, fog, culling, depth), random well-typed HLSL vertex and pixel programs, random meshes
and sizes. `case(seed)` is deterministic; `run_case` verifies one on both back ends.

Run long: `python -m tests.verify.fuzz_kit START COUNT` (what `make fuzz-verify` does).
"""

from __future__ import annotations

import random
import sys
import time
from dataclasses import dataclass

TOPS = ["DISABLE", "SELECTARG1", "SELECTARG2", "MODULATE", "MODULATE2X", "MODULATE4X", "ADD", "ADDSIGNED",
        "ADDSIGNED2X", "SUBTRACT", "ADDSMOOTH", "BLENDDIFFUSEALPHA", "BLENDTEXTUREALPHA", "BLENDFACTORALPHA",
        "BLENDTEXTUREALPHAPM", "BLENDCURRENTALPHA", "PREMODULATE", "MODULATEALPHA_ADDCOLOR",
        "MODULATECOLOR_ADDALPHA", "MODULATEINVALPHA_ADDCOLOR", "MODULATEINVCOLOR_ADDALPHA", "BUMPENVMAP",
        "BUMPENVMAPLUMINANCE", "DOTPRODUCT3", "MULTIPLYADD", "LERP"]
ARGS = ["Diffuse", "Current", "Texture", "TFactor", "Specular", "Temp", "Constant"]
FILTERS = ["Point", "Linear"]
MIPS = ["None", "Point", "Linear"]
ADDRESS = ["Wrap", "Mirror", "Clamp", "Border", "MirrorOnce"]
BLENDS = ["Zero", "One", "SrcColor", "InvSrcColor", "SrcAlpha", "InvSrcAlpha", "DestAlpha", "InvDestAlpha",
          "DestColor", "InvDestColor", "SrcAlphaSat", "BothSrcAlpha", "BothInvSrcAlpha", "BlendFactor",
          "InvBlendFactor"]
BLENDOPS = ["Add", "Subtract", "RevSubtract", "Min", "Max"]
CMPS = ["Never", "Less", "Equal", "LessEqual", "Greater", "NotEqual", "GreaterEqual", "Always"]
CULLS = ["None", "CW", "CCW"]
MESHES = ["quad", "sphere", "torus"]
# Extreme values a state may take, besides ordinary ones.
EXTREMES = [0.0, 1e30, -1e30, 1e-30, 65504.0, -3.0, 16.0]

TEXTURES = [
    # name, HLSL body returning float4 from float2 uv
    ("Checker", "float2 c = floor(uv * {n}.0); float k = frac((c.x + c.y) * 0.5) * 2.0; "
                "return float4(k, 1.0 - k, k * 0.5, 0.25 + 0.5 * k);"),
    ("Ramp", "return float4(uv.x, uv.y, 1.0 - uv.x, uv.y * 0.5 + 0.25);"),
    ("Noise", "float h = frac(sin(dot(floor(uv * {n}.0), float2(12.9898, 78.233))) * 43758.5453); "
              "return float4(h, frac(h * 7.0), frac(h * 13.0), frac(h * 3.0));"),
    ("Bump", "return float4(0.5 + 0.4 * sin(uv.x * 6.2832 * {n}.0), 0.5 + 0.4 * cos(uv.y * 6.2832), "
             "uv.x, 0.5);"),
]


@dataclass
class Case:
    seed: int
    text: str
    mesh: str
    size: tuple[int, int]
    clear: tuple[float, float, float, float]


def _f(x: float) -> str:
    return f"{x:.9g}" if abs(x) < 1e6 or x == 0 else f"{x:.3e}"


def _value(r: random.Random, lo: float = -2.0, hi: float = 2.0) -> float:
    return r.choice(EXTREMES) if r.random() < 0.08 else round(r.uniform(lo, hi), 4)


def _color(r: random.Random) -> str:
    return "0x" + "".join(f"{r.randrange(256):02x}" for _ in range(4))


def _vec_expr(r: random.Random, names: list[str], depth: int = 0) -> str:
    """A random float4 HLSL expression over float4 variables `names`."""
    if depth > 2 or r.random() < 0.3:
        choice = r.random()
        if choice < 0.6:
            return r.choice(names) + r.choice(["", ".xyzw", ".wzyx", ".xxyy", ".zzzw"])
        return f"float4({_f(_value(r, 0, 1))}, {_f(_value(r, 0, 1))}, {_f(_value(r, 0, 1))}, {_f(_value(r, 0, 1))})"
    a, b = _vec_expr(r, names, depth + 1), _vec_expr(r, names, depth + 1)
    return r.choice([f"({a} + {b})", f"({a} * {b})", f"({a} - {b})", f"saturate({a})", f"lerp({a}, {b}, 0.25)",
                     f"max({a}, {b})", f"min({a}, {b})", f"abs({a})", f"frac({a})", f"({a} * {_f(_value(r))})",
                     f"(dot({a}.xyz, {b}.xyz) * {a})", f"sin({a})", f"step({a}, {b})"])


def case(seed: int) -> Case:
    """One random valid effect and how to draw it."""
    r = random.Random(seed)
    lines = ["float4x4 WorldViewProj : WORLDVIEWPROJECTION;"]
    textures = []
    for k in range(r.randint(1, 3)):
        name, body = r.choice(TEXTURES)
        w, h = r.choice([1, 2, 4, 8, 16, 32, 64, 3, 5]), r.choice([1, 2, 4, 8, 16, 32, 3])
        fn = f"Tex{k}{name}"
        lines.append(f"float4 {fn}(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR {{ "
                     f"{body.format(n=r.choice([2, 4, 8]))} }}")
        lines.append(f'texture T{k} < string function = "{fn}"; int width = {w}; int height = {h}; >;')
        textures.append(f"T{k}")
    samplers = []
    for k in range(r.randint(1, 3)):
        mip = r.choice(MIPS)
        lines.append(f"sampler S{k} = sampler_state {{ Texture = <{r.choice(textures)}>; "
                     f"MinFilter = {r.choice(FILTERS)}; MagFilter = {r.choice(FILTERS)}; MipFilter = {mip}; "
                     f"AddressU = {r.choice(ADDRESS)}; AddressV = {r.choice(ADDRESS)}; "
                     f"BorderColor = {_color(r)}; MipMapLodBias = {_f(round(r.uniform(-2, 2), 2))}; }};")
        samplers.append(f"S{k}")
    # Vertex program: position, two colours, three coordinates and maybe a fog factor.
    fog_out = r.random() < 0.5
    scale = [r.choice([1.0, 2.0, 0.5, 4.0, 100.0, -1.0]) for _ in range(3)]
    vs = ["void VS(float4 pos : POSITION, float3 n : NORMAL, float2 uv : TEXCOORD0,",
          "        out float4 oPos : POSITION, out float4 oC0 : COLOR0, out float4 oC1 : COLOR1,",
          "        out float2 oT0 : TEXCOORD0, out float2 oT1 : TEXCOORD1, out float2 oT2 : TEXCOORD2"
          + (", out float oFog : FOG)" if fog_out else ")"),
          "{",
          "    oPos = mul(pos, WorldViewProj);",
          "    float4 a = float4(n * 0.5 + 0.5, 1.0);",
          "    float4 b = float4(uv, pos.z, 0.5);",
          f"    oC0 = {_vec_expr(r, ['a', 'b'])};",
          f"    oC1 = {_vec_expr(r, ['a', 'b'])};"]
    for t in range(3):
        vs.append(f"    oT{t} = uv * {_f(scale[t])} + float2({_f(round(r.uniform(-1, 1), 3))}, "
                  f"{_f(round(r.uniform(-1, 1), 3))});")
    if fog_out:
        vs.append(f"    oFog = {r.choice(['saturate(pos.z * 0.5 + 0.5)', 'uv.x', '1.0 - uv.y', 'n.y'])};")
    vs.append("}")
    lines += vs
    pixel_shader = r.random() < 0.3
    if pixel_shader:
        ps = ["float4 PS(float4 c0 : COLOR0, float4 c1 : COLOR1, float2 t0 : TEXCOORD0, float2 t1 : TEXCOORD1)"
              " : COLOR", "{"]
        ps.append(f"    float4 x = tex2D({r.choice(samplers)}, t0);")
        ps.append(f"    float4 y = tex2D({r.choice(samplers)}, t1);")
        ps.append(f"    return {_vec_expr(r, ['c0', 'c1', 'x', 'y'])};")
        ps.append("}")
        lines += ps
    states = ["VertexShader = compile vs_2_0 VS();",
              "PixelShader = compile ps_2_0 PS();" if pixel_shader else "PixelShader = NULL;",
              f"TextureFactor = {_color(r)};"]
    stages = r.randint(1, 3)
    for s in range(stages if not pixel_shader else 0):
        op, aop = r.choice(TOPS[1:]), r.choice([t for t in TOPS[1:] if not t.startswith("BUMP")])
        if s == stages - 1 and op.startswith("BUMP"):
            op = "MODULATE"  # a bump op needs a next stage to perturb
        states += [f"ColorOp[{s}] = {op};", f"AlphaOp[{s}] = {aop};",
                   f"Texture[{s}] = <{r.choice(textures)}>;", f"TexCoordIndex[{s}] = {r.randrange(3)};",
                   f"Constant[{s}] = {_color(r)};", f"ResultArg[{s}] = {r.choice(['Current', 'Current', 'Temp'])};"]
        for arg in ("ColorArg0", "ColorArg1", "ColorArg2", "AlphaArg0", "AlphaArg1", "AlphaArg2"):
            mods = r.choice(["", "", " | Complement", " | AlphaReplicate", " | Complement | AlphaReplicate"])
            states.append(f"{arg}[{s}] = {r.choice(ARGS)}{mods};")
        for m in ("BumpEnvMat00", "BumpEnvMat01", "BumpEnvMat10", "BumpEnvMat11", "BumpEnvLScale",
                  "BumpEnvLOffset"):
            states.append(f"{m}[{s}] = {_f(_value(r))};")
        states += [f"MinFilter[{s}] = {r.choice(FILTERS)};", f"MagFilter[{s}] = {r.choice(FILTERS)};",
                   f"MipFilter[{s}] = {r.choice(MIPS)};", f"AddressU[{s}] = {r.choice(ADDRESS)};",
                   f"AddressV[{s}] = {r.choice(ADDRESS)};"]
    if pixel_shader:
        states += [f"Sampler[{k}] = <{name}>;" for k, name in enumerate(samplers)]
    if r.random() < 0.5:
        states += ["AlphaBlendEnable = True;", f"SrcBlend = {r.choice(BLENDS)};",
                   f"DestBlend = {r.choice(BLENDS)};", f"BlendOp = {r.choice(BLENDOPS)};",
                   f"BlendFactor = {_color(r)};"]
    if r.random() < 0.3:
        states += ["AlphaTestEnable = True;", f"AlphaFunc = {r.choice(CMPS)};", f"AlphaRef = {r.randrange(256)};"]
    if r.random() < 0.3:
        states += ["FogEnable = True;", f"FogColor = {_color(r)};"]
    if r.random() < 0.3:
        states.append(f"SpecularEnable = {r.choice(['True', 'False'])};")
    states += [f"CullMode = {r.choice(CULLS)};", f"ZEnable = {r.choice(['True', 'False'])};",
               f"ZFunc = {r.choice(CMPS)};", f"ZWriteEnable = {r.choice(['True', 'False'])};"]
    if r.random() < 0.2:
        states.append(f"ColorWriteEnable = {r.randrange(16)};")
    lines.append("technique Fuzz { pass P {")
    lines += ["    " + s for s in states]
    lines.append("} }")
    size = (r.randint(8, 48), r.randint(8, 48))
    clear = tuple(round(r.random(), 3) for _ in range(4))
    return Case(seed, "\n".join(lines) + "\n", r.choice(MESHES), size, clear)  # type: ignore[arg-type]


def run_case(c: Case):
    """(verdict, reasons) of `ffpipe verify` on the case, or ("invalid", [message]) for an effect the
    front end refuses (a generator bug)."""
    from ffpipe import api
    from ffpipe.diagnostics import FfpipeError
    from ffpipe.load import load_text

    try:
        effect = load_text(c.text)
    except FfpipeError as err:
        return "invalid", [str(err)]
    options = api.RenderOptions(mesh=c.mesh, size=c.size, clear_color=c.clear)
    result = api.verify(effect, options)[0]
    return result.comparison.verdict, result.comparison.reasons


def main(argv: list[str]) -> int:
    start, count = (int(a) for a in argv[:2]) if len(argv) >= 2 else (0, 5000)
    counts: dict[str, int] = {}
    began = time.time()
    for seed in range(start, start + count):
        c = case(seed)
        verdict, reasons = run_case(c)
        counts[verdict] = counts.get(verdict, 0) + 1
        if verdict in ("fail", "invalid"):
            print(f"seed {seed}: {verdict} ({c.mesh} {c.size[0]}x{c.size[1]}): {'; '.join(reasons)}", flush=True)
        if (seed - start + 1) % 250 == 0:
            print(f"{seed - start + 1} cases, {time.time() - began:.0f} s: {counts}", flush=True)
    print(f"done: {count} cases from seed {start} in {time.time() - began:.0f} s: {counts}")
    return 1 if counts.get("fail") or counts.get("invalid") else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
