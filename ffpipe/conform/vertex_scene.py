"""The conformance scene of the fixed-function vertex pipeline, as effect text a vertex case completes.

Each case's tile is a quad of four vertices with distinct eye-space positions (z between 0.3 and 0.7, so
range and table fog vary across it), normals of different directions and lengths (so NormalizeNormals
matters) and distinct diffuse and specular colours (so every material source shows). World and View are the identity,
so eye space is the space the tile's positions are given in; the projection is the identity (orthogonal,
where table fog reads z) or one with w = z (perspective, where table fog reads w). The
pixel stage shows the lit diffuse (stage 0 SELECTARG1 DIFFUSE), plus the specular with SpecularEnable, fog,
and on stage 1 a smooth gradient texture read at the generated texture coordinate of texgen cases (bilinear
and clamped, so a coordinate error moves the colour by a fraction of a byte, never a texel's worth).
"""

from __future__ import annotations

# Per tile corner (top-left, top-right, bottom-right, bottom-left): depth, normal, diffuse, specular bytes.
CORNER_Z = (0.3, 0.5, 0.7, 0.45)
NORMALS = ((0.3, 0.2, -1.0), (-0.4, 0.1, -1.2), (0.25, -0.5, -0.8), (-0.1, -0.3, -0.6))
DIFFUSE = ((230, 120, 40, 255), (60, 200, 90, 200), (90, 70, 220, 180), (200, 200, 120, 240))
SPECULAR = ((40, 80, 160, 128), (150, 60, 30, 90), (20, 140, 100, 200), (120, 120, 240, 60))
GRADIENT_SIZE = 16
FOG_COLOR = (60, 90, 140, 255)


def _d3dcolor(color: tuple[int, ...]) -> str:
    r, g, b, a = color
    return f"0x{a:02x}{r:02x}{g:02x}{b:02x}"


def prelude() -> str:
    """The gradient texture shader every case shares (no vertex shader: the fixed-function stage runs)."""
    return (
        "// ffpipe conform scene of the fixed-function vertex pipeline.\n"
        "float4 Gradient(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR\n"
        "{\n"
        "    return float4(uv.x, uv.y, 1.0 - 0.5 * uv.x, 0.25 + 0.5 * uv.y);\n"
        "}\n"
        f'texture GradientTexture < string function = "Gradient"; int width = {GRADIENT_SIZE}; '
        f"int height = {GRADIENT_SIZE}; >;\n"
    )


IDENTITY = "{1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1}"
# Every tile has the same eye-space positions: corners at x, y = +-0.5 (ORTHO) or +-0.5 z (PERSPECTIVE).
CORNER_XY = ((-0.5, 0.5), (0.5, 0.5), (0.5, -0.5), (-0.5, -0.5))
PROJECTIONS = ("ORTHO", "PERSPECTIVE")


def tile_projection(kind: str, scale: tuple[float, float], centre: tuple[float, float]) -> str:
    """The ProjectionTransform that puts a tile on its pixels: x, y scaled by `scale` and moved to the NDC
    `centre`. ORTHO keeps z and w = 1 (table fog reads z); PERSPECTIVE has w = z and z = z - 0.25 (depth
    (z - 0.25) / z, inside [0, 1] for the corner depths; table fog reads w)."""
    (sx, sy), (tx, ty) = scale, centre
    if kind == "ORTHO":
        rows = (sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, 1, 0, tx, ty, 0, 1)
    else:
        rows = (sx, 0, 0, 0, 0, sy, 0, 0, tx, ty, 1, 1, 0, 0, -0.25, 0)
    return "ProjectionTransform = {" + ", ".join(f"{v:.17g}" for v in rows) + "};"


def tile_positions(kind: str) -> list[tuple[float, float, float, float]]:
    """The eye-space (= world-space) position of each corner of every tile."""
    scale = (lambda z: z) if kind == "PERSPECTIVE" else (lambda z: 1.0)
    return [(x * scale(z), y * scale(z), z, 1.0) for (x, y), z in zip(CORNER_XY, CORNER_Z, strict=True)]


def scene_states() -> list[str]:
    """Pass states every vertex case shares: World and View (the identity), the fixed-function programs and
    the pixel stages. The batch gives each case the ProjectionTransform of its tile."""
    return [f"WorldTransform[0] = {IDENTITY};", f"ViewTransform = {IDENTITY};",
            "VertexShader = NULL;", "PixelShader = NULL;", "CullMode = NONE;",
            "ColorOp[0] = SELECTARG1;", "ColorArg1[0] = DIFFUSE;",
            "AlphaOp[0] = SELECTARG1;", "AlphaArg1[0] = DIFFUSE;",
            f"FogColor = {_d3dcolor(FOG_COLOR)};"]


def texgen_states(mode: str) -> list[str]:
    """Stage 1 reading the gradient at the coordinate `mode` generates, mapped from [-1, 1] to [0, 1]."""
    if mode == "PASSTHRU":
        return []
    return [f"TexCoordIndex[1] = {mode} | 1;", "TextureTransformFlags[1] = COUNT2;",
            "TextureTransform[1] = {0.5, 0, 0, 0,  0, 0.5, 0, 0,  0, 0, 1, 0,  0.5, 0.5, 0, 1};",
            "Texture[1] = <GradientTexture>;", "MinFilter[1] = LINEAR;", "MagFilter[1] = LINEAR;",
            "AddressU[1] = CLAMP;", "AddressV[1] = CLAMP;",
            "ColorOp[1] = MODULATE;", "ColorArg1[1] = TEXTURE;", "ColorArg2[1] = CURRENT;",
            "AlphaOp[1] = SELECTARG2;", "AlphaArg2[1] = CURRENT;"]
