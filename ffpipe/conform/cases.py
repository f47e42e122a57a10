"""The conformance cases: every op with every argument, then pairwise multi-stage chains.

A case is a list of pass-state lines added to the conformance scene (scene.py). The op under test sits on
stage 2, after two set-up stages that make CURRENT and TEMP distinct from every other source; ops that act on
the next stage (BUMPENVMAP*, PREMODULATE) get a stage 3 that shows their effect.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..ffp.states import ENUMS
from .pairwise import all_pairs

SOURCES = ("DIFFUSE", "CURRENT", "TEXTURE", "TFACTOR", "SPECULAR", "TEMP", "CONSTANT")
MODIFIERS = ("", " | COMPLEMENT", " | ALPHAREPLICATE", " | COMPLEMENT | ALPHAREPLICATE")
ARGUMENTS = tuple(src + mod for src in SOURCES for mod in MODIFIERS)
OPS = tuple(ENUMS["TOP"])
BUMP_OPS = ("BUMPENVMAP", "BUMPENVMAPLUMINANCE")
NEXT_STAGE_OPS = (*BUMP_OPS, "PREMODULATE")
THREE_ARG_OPS = ("MULTIPLYADD", "LERP")
# Which argument numbers each op reads (the rest are left at the case's defaults).
ROLES = {"DISABLE": (), "SELECTARG1": (1,), "SELECTARG2": (2,), "BUMPENVMAP": (), "BUMPENVMAPLUMINANCE": (),
         **{op: (0, 1, 2) for op in THREE_ARG_OPS}}
DEFAULT_ARGS = {0: "TFACTOR", 1: "TEXTURE", 2: "CURRENT"}
TEST_STAGE = 2
# Bump matrices chosen so that perturbed coordinates land on texel centres of the 4x4 grids (scene.py).
BUMP_MATRICES = ((0.5, 0.0, 0.0, 1.0), (0.0, 0.5, 1.0, 0.0))
BUMP_LUMINANCE = ((0.8, 0.1), (1.5, -0.25))

SETUP = (
    # Stage 0 writes TEMP; stage 1 writes CURRENT: both distinct from the vertex colours.
    "ColorOp[0] = MODULATE2X;", "ColorArg1[0] = TEXTURE;", "ColorArg2[0] = DIFFUSE;",
    "AlphaOp[0] = ADDSIGNED;", "AlphaArg1[0] = TEXTURE;", "AlphaArg2[0] = DIFFUSE;", "ResultArg[0] = TEMP;",
    "ColorOp[1] = MODULATE;", "ColorArg1[1] = TEXTURE;", "ColorArg2[1] = DIFFUSE | COMPLEMENT;",
    "AlphaOp[1] = MODULATE2X;", "AlphaArg1[1] = TEXTURE;", "AlphaArg2[1] = SPECULAR;",
)


STAGES_PART, VERTEX_PART = "stages", "vertex"


@dataclass(frozen=True)
class Case:
    """`name` is unique; `group` is what the summary table counts it under (e.g. 'ColorOp MODULATE');
    `part` the pipeline half it tests: the texture stages (scene.py) or the vertex stage (vertex_scene.py).
    """

    name: str
    group: str
    states: tuple[str, ...]
    part: str = STAGES_PART
    projection: str = ""  # vertex cases: ORTHO or PERSPECTIVE (the batch puts each tile on its pixels)

    def batch_key(self) -> tuple[str, ...]:
        """What must agree among cases drawn in one batch: the part, the projection kind (the tiles' geometry
        depends on it), texture bindings and bump constants."""
        return (self.part, self.projection, *(s for s in self.states if s.startswith(("Texture[", "BumpEnv"))))


def textures_for(ops_by_stage: dict[int, str]) -> list[str]:
    """Texture and filter states: the bump texture on bump stages, a grid elsewhere."""
    lines = []
    for stage in range(4):
        texture = "BumpTexture" if ops_by_stage.get(stage) in BUMP_OPS else f"GridTexture{stage}"
        lines += [f"Texture[{stage}] = <{texture}>;", f"MinFilter[{stage}] = POINT;",
                  f"MagFilter[{stage}] = POINT;"]
    return lines


def _bump_states(stage: int, matrix: tuple[float, ...], luminance: tuple[float, float]) -> list[str]:
    names = ("BumpEnvMat00", "BumpEnvMat01", "BumpEnvMat10", "BumpEnvMat11")
    lines = [f"{n}[{stage}] = {v};" for n, v in zip(names, matrix, strict=True)]
    return lines + [f"BumpEnvLScale[{stage}] = {luminance[0]};", f"BumpEnvLOffset[{stage}] = {luminance[1]};"]


def _stage_line(group: str, stage: int, op: str, args: dict[int, str]) -> list[str]:
    prefix = "Color" if group == "color" else "Alpha"
    return [f"{prefix}Op[{stage}] = {op};"] + [f"{prefix}Arg{n}[{stage}] = {a};" for n, a in sorted(args.items())]


def single_op_cases() -> list[Case]:
    """Each op as ColorOp and as AlphaOp, with every source and modifier in each argument it reads."""
    cases = []
    for group in ("color", "alpha"):
        other = "alpha" if group == "color" else "color"
        for op in OPS:
            if group == "alpha" and op in BUMP_OPS:
                continue  # bump mapping is a colour operation; its AlphaOp is ignored
            variants: list[tuple[str, dict[int, str], list[str]]] = []
            for role in ROLES.get(op, (1, 2)):
                for arg in ARGUMENTS:
                    args = {r: DEFAULT_ARGS[r] for r in ROLES.get(op, (1, 2))}
                    args[role] = arg
                    variants.append((f"arg{role}={arg.replace(' ', '')}", args, []))
            if op in BUMP_OPS:
                variants = [(f"mat{m}-lum{lum}", {}, _bump_states(TEST_STAGE, matrix, luminance))
                            for m, matrix in enumerate(BUMP_MATRICES)
                            for lum, luminance in enumerate(BUMP_LUMINANCE)]
            if not variants:
                variants = [("", {}, [])]
            for label, args, extra in variants:
                states = list(SETUP) + _stage_line(group, TEST_STAGE, op, args)
                states += _stage_line(other, TEST_STAGE, "SELECTARG1", {1: "TEXTURE"})
                if op in NEXT_STAGE_OPS:
                    states += ["ColorOp[3] = MODULATE;", "ColorArg1[3] = TEXTURE;", "ColorArg2[3] = CURRENT;",
                               "AlphaOp[3] = SELECTARG1;", "AlphaArg1[3] = TEXTURE;"]
                states += extra + textures_for({TEST_STAGE: op})
                title = f"{'ColorOp' if group == 'color' else 'AlphaOp'} {op}"
                cases.append(Case(f"{group}-{op}-{label}".rstrip("-").lower(), title, tuple(states)))
    return cases


CHAIN_STAGE2_OPS = ("DISABLE", "SELECTARG1", "MODULATE", "ADD", "SUBTRACT", "BLENDCURRENTALPHA", "DOTPRODUCT3",
                    "LERP")
NON_BUMP_OPS = tuple(op for op in OPS if op not in BUMP_OPS)


def chain_cases(seed: int = 0) -> list[Case]:
    """Three-stage chains from an all-pairs design over ops, arguments, ResultArg and SpecularEnable."""
    parameters = [OPS, ARGUMENTS, NON_BUMP_OPS, ("CURRENT", "TEMP"), OPS, ARGUMENTS, ARGUMENTS, NON_BUMP_OPS,
                  ARGUMENTS, CHAIN_STAGE2_OPS, ("FALSE", "TRUE")]
    cases = []
    for i, row in enumerate(all_pairs(parameters, seed=seed)):
        op0, arg0, aop0, result0, op1, arg11, arg12, aop1, aarg1, op2, specular = row
        states = [f"ColorOp[0] = {op0};", f"ColorArg1[0] = {arg0};", "ColorArg2[0] = DIFFUSE;",
                  f"AlphaOp[0] = {aop0};", "AlphaArg1[0] = TEXTURE;", "AlphaArg2[0] = DIFFUSE;",
                  "ColorArg0[0] = SPECULAR;", "AlphaArg0[0] = SPECULAR;", f"ResultArg[0] = {result0};",
                  f"ColorOp[1] = {op1};", f"ColorArg1[1] = {arg11};", f"ColorArg2[1] = {arg12};",
                  "ColorArg0[1] = TFACTOR;", f"AlphaOp[1] = {aop1};", f"AlphaArg1[1] = {aarg1};",
                  "AlphaArg2[1] = CURRENT;", "AlphaArg0[1] = CONSTANT;",
                  f"ColorOp[2] = {op2};", "ColorArg1[2] = TEMP;", "ColorArg2[2] = CURRENT;",
                  "ColorArg0[2] = TEXTURE;", "AlphaOp[2] = SELECTARG2;", "AlphaArg2[2] = CURRENT;",
                  f"SpecularEnable = {specular};"]
        for stage, op in ((0, op0), (1, op1)):
            if op in BUMP_OPS:
                states += _bump_states(stage, BUMP_MATRICES[0], BUMP_LUMINANCE[0])
        states += textures_for({0: op0, 1: op1})
        cases.append(Case(f"chain-{i:04d}", "chains (pairwise)", tuple(states)))
    return cases


def default_sweep(quick: bool = False) -> list[Case]:
    """The default sweep: the texture stages, then the vertex stage; `quick` keeps one argument variant in
    seven, a tenth of the chains and a fifth of the vertex cases."""
    from .vertex_cases import vertex_cases

    cases = single_op_cases()
    chains = chain_cases()
    vertex = vertex_cases()
    if quick:
        cases = cases[::7]
        chains = chains[::10]
        vertex = vertex[::5]
    return cases + chains + vertex
