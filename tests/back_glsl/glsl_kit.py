"""Hand-built IR for the GLSL back-end tests (no front end needed)."""

from __future__ import annotations

from ffpipe.back.glsl import emit_program
from ffpipe.ir.module import Pass
from ffpipe.ir.nodes import (
    FRAGMENT,
    INPUT,
    LOCAL,
    OUTPUT,
    SAMPLER,
    UNIFORM,
    VERTEX,
    Assign,
    Call,
    Const,
    Expr,
    Program,
    Ref,
    Stmt,
    Var,
)
from ffpipe.ir.types import FLOAT4, SAMPLER2D, Type, vec


def uniform(name: str, t: Type) -> Var:
    return Var(name, t, UNIFORM)


def sampler(name: str) -> Var:
    return Var(name, SAMPLER2D, SAMPLER)


def local(name: str, t: Type) -> Var:
    return Var(name, t, LOCAL)


def input_(semantic: str, t: Type, name: str | None = None) -> Var:
    return Var(name or semantic.lower(), t, INPUT, semantic)


def output(semantic: str, t: Type, name: str | None = None) -> Var:
    return Var(name or "out_" + semantic.lower(), t, OUTPUT, semantic)


def const(*values: float, base: str = "float") -> Const:
    return Const(vec(len(values), base), tuple(float(v) for v in values))


def call(func: str, t: Type, *args: Expr) -> Call:
    return Call(func, tuple(args), t)


def ref(v: Var) -> Ref:
    return Ref(v)


def fragment(body: list[Stmt], color: Var | None = None, *, inputs: list[Var] = (), uniforms: list[Var] = (),
             samplers: list[Var] = (), locals_: list[Var] = ()) -> Program:
    color = color or output("COLOR0", FLOAT4, "color")
    return Program(FRAGMENT, "fs", list(inputs), [color], list(uniforms), list(samplers), list(locals_), body)


def vertex(body: list[Stmt], outputs: list[Var], *, inputs: list[Var] = (), uniforms: list[Var] = (),
           samplers: list[Var] = (), locals_: list[Var] = ()) -> Program:
    return Program(VERTEX, "vs", list(inputs), list(outputs), list(uniforms), list(samplers), list(locals_),
                   body)


def passthrough_vertex(semantics: dict[str, Type]) -> Program:
    """POSITION0 and every other semantic copied from input to output."""
    ins = {s: input_(s, FLOAT4 if s == "POSITION0" else t) for s, t in semantics.items()}
    outs = {s: output(s, FLOAT4 if s == "POSITION0" else t) for s, t in semantics.items()}
    body: list[Stmt] = [Assign(outs[s], Ref(ins[s])) for s in semantics]
    return vertex(body, list(outs.values()), inputs=list(ins.values()))


def printed(expr: Expr, *, uniforms: list[Var] = (), inputs: list[Var] = (), samplers: list[Var] = (),
            stage: str = FRAGMENT) -> str:
    """The GLSL right-hand side printed for `expr`, assigned to a local `l_probe` in a one-line program."""
    probe = local("probe", expr.type)
    body = [Assign(probe, expr)]
    if stage == FRAGMENT:
        program = fragment(body, inputs=inputs, uniforms=uniforms, samplers=samplers, locals_=[probe])
    else:
        position = output("POSITION0", FLOAT4)
        program = vertex(body, [position], inputs=inputs, uniforms=uniforms, samplers=samplers,
                         locals_=[probe])
    source = emit_program(program).source
    lines = [line.strip() for line in source.splitlines() if line.strip().startswith("l_probe = ")]
    assert len(lines) == 1, source
    return lines[0].removeprefix("l_probe = ").removesuffix(";")


def simple_pass(fragment_program: Program, varyings: dict[str, Type] | None = None) -> Pass:
    return Pass("P0", vertex=passthrough_vertex({"POSITION0": FLOAT4, **(varyings or {})}),
                fragment=fragment_program)


def every_node_pass():
    """A pass whose two programs use every IR node kind, every intrinsic, every sample mode and helper."""
    from ffpipe.diagnostics import Source, Span
    from ffpipe.ir.nodes import (
        TRUE,
        Binary,
        Comment,
        Construct,
        Convert,
        Discard,
        If,
        Index,
        Sample,
        Select,
        Swizzle,
        Unary,
    )
    from ffpipe.ir.types import BOOL, FLOAT, FLOAT2, FLOAT3, FLOAT4X4, INT, mat

    src = Source("every.fx", "\n" * 40)
    span = [Span(src, n, 1) for n in range(41)]
    b3, i3 = Type("bool", (3,)), Type("int", (3,))

    # vertex program
    pos, nrm, uv = input_("POSITION0", FLOAT4), input_("NORMAL0", FLOAT3), input_("TEXCOORD0", FLOAT2)
    wvp, world = uniform("WorldViewProj", FLOAT4X4), uniform("World", FLOAT4X4)
    m43 = uniform("M43", mat(4, 3))
    heights = sampler("heights")
    o_pos, o_uv, o_col = output("POSITION0", FLOAT4), output("TEXCOORD0", FLOAT2), output("COLOR0", FLOAT4)
    o_id = output("TEXCOORD1", INT)
    n = local("N", FLOAT3)
    vbody: list[Stmt] = [
        Comment("vertex program: every node"),
        Assign(o_pos, call("mul", FLOAT4, ref(pos), ref(wvp)), span=span[10]),
        Assign(n, call("normalize", FLOAT3, call("mul", FLOAT3, ref(nrm), Convert(ref(world), mat(3, 3)))),
               span=span[11]),
        Assign(n, call("mul", FLOAT3, ref(pos), ref(m43)), span=span[11]),
        Assign(o_col, Construct(FLOAT4, (ref(n), Index(Index(ref(world), 3, FLOAT4), 0, FLOAT))),
               span=span[12]),
        Assign(o_col, call("mul", FLOAT4, ref(world), ref(o_col)), mask=None),
        Assign(o_col, Swizzle(Index(call("mul", FLOAT4X4, ref(world), ref(wvp)), 1, FLOAT4), (0, 1, 2),
                              FLOAT3), mask=(0, 1, 2)),
        Assign(o_uv, ref(uv)),
        If(Binary(">", Index(ref(o_uv), 0, FLOAT), const(0.5), BOOL),
           [Assign(o_uv, Swizzle(Sample(heights, Construct(FLOAT4, (ref(uv), const(0.0, 0.0))), "lod"),
                                 (0, 1), FLOAT2))],
           [Assign(o_uv, const(0.0), mask=(1,))], span=span[13]),
        Assign(o_id, Convert(Index(ref(uv), 0, FLOAT), INT)),
    ]
    vs = vertex(vbody, [o_pos, o_uv, o_col, o_id], inputs=[pos, nrm, uv], uniforms=[wvp, world, m43],
                samplers=[heights], locals_=[n])

    # fragment program
    f_uv, f_col = input_("TEXCOORD0", FLOAT4), input_("COLOR0", FLOAT4)  # reads TEXCOORD0 wider than written
    f_id, f_fog = input_("TEXCOORD1", INT), input_("FOG0", FLOAT)  # FOG0 is not written by the vertex
    tex, alpha_ref = sampler("stage0"), uniform("ffp_alpha_ref", FLOAT)
    flag = uniform("flag", BOOL)
    t, c, v, s, k, bv, iv = (local("t", FLOAT4), local("c", FLOAT3), local("v", FLOAT3), local("s", FLOAT),
                             local("k", INT), local("bv", b3), local("iv", i3))
    f3 = ref(v)
    per_component = ["normalize", "abs", "sin", "cos", "tan", "exp", "exp2", "log", "log2", "sqrt", "rsqrt",
                     "frac", "floor", "ceil", "saturate"]
    fbody: list[Stmt] = [
        Comment("stage 0: ColorOp = MODULATE4X\nstage 0: ColorArg2 = TEXTURE | ALPHAREPLICATE"),
        Assign(t, Sample(tex, Swizzle(ref(f_uv), (0, 1), FLOAT2)), span=span[20]),
        Assign(t, Sample(tex, ref(f_uv), "proj"), span=span[20]),
        Assign(t, Sample(tex, ref(f_uv), "bias"), span=span[21]),
        Assign(t, Sample(tex, ref(f_uv), "lod")),
        Assign(v, Swizzle(ref(t), (0, 1, 2), FLOAT3)),
        *[Assign(v, call(f, FLOAT3, f3)) for f in per_component],
        Assign(v, call("cross", FLOAT3, f3, ref(c))),
        Assign(v, call("reflect", FLOAT3, f3, ref(c))),
        Assign(v, call("max", FLOAT3, f3, const(0.0))),
        Assign(v, call("min", FLOAT3, f3, ref(c))),
        Assign(v, call("clamp", FLOAT3, f3, const(0.0), const(1.0))),
        Assign(v, call("lerp", FLOAT3, f3, ref(c), ref(s))),
        Assign(v, call("pow", FLOAT3, f3, const(2.0))),
        Assign(v, call("step", FLOAT3, const(0.5), f3)),
        Assign(v, call("smoothstep", FLOAT3, const(0.0), const(1.0), f3)),
        Assign(v, call("fmod", FLOAT3, f3, ref(s))),
        Assign(v, Convert(call("sign", i3, f3), FLOAT3)),
        Assign(s, call("dot", FLOAT, f3, ref(c))),
        Assign(s, call("length", FLOAT, f3)),
        Assign(s, call("distance", FLOAT, f3, ref(c))),
        Assign(s, call("fmod", FLOAT, ref(s), const(2.0))),
        Assign(s, Convert(ref(f_id), FLOAT)),
        Assign(s, ref(f_fog)),
        Assign(f_col, Binary("*", Index(ref(f_col), 0, FLOAT), ref(s), FLOAT), mask=(0,)),  # writes an input
        Assign(k, Binary("+", call("abs", INT, ref(k)), Const(INT, (-3.0,)), INT)),
        Assign(bv, Binary("<", f3, ref(c), b3)),
        Assign(bv, Binary("&&", ref(bv), Unary("!", ref(bv), b3), b3)),
        Assign(bv, Binary("||", ref(bv), Binary("==", f3, ref(c), b3), b3)),
        Assign(iv, Select(ref(bv), Const(i3, (1.0, 2.0, 3.0)), ref(iv))),
        Assign(bv, Select(ref(bv), ref(bv), Unary("!", ref(bv), b3))),
        Assign(c, Select(ref(bv), f3, ref(c))),
        Assign(c, Select(ref(flag), f3, Convert(ref(iv), FLOAT3))),
        Assign(c, Index(Convert(Construct(FLOAT4X4, (ref(s),)), mat(3, 3)), 0, FLOAT3)),
        Assign(c, Swizzle(Index(Binary("*", call("transpose", FLOAT4X4, Construct(FLOAT4X4, (ref(t),) * 4)),
                                       Construct(FLOAT4X4, (ref(s),)), FLOAT4X4), 2, FLOAT4),
                          (0, 1, 2), FLOAT3)),
        If(Binary("&&", call("any", BOOL, ref(bv)), call("all", BOOL, f3), BOOL),
           [Assign(c, Unary("-", ref(c), FLOAT3))], span=span[30]),
        Discard(Binary("<", Index(ref(t), 3, FLOAT), ref(alpha_ref), BOOL), span=span[31]),
        If(ref(flag), [Discard(TRUE)]),
        Assign(output_color := output("COLOR0", FLOAT4, "color"),
               Construct(FLOAT4, (Binary("+", ref(c), Swizzle(ref(f_col), (0, 1, 2), FLOAT3), FLOAT3),
                                  ref(s))),
               span=span[32]),
    ]
    fs = fragment(fbody, output_color, inputs=[f_uv, f_col, f_id, f_fog], uniforms=[alpha_ref, flag],
                  samplers=[tex], locals_=[t, c, v, s, k, bv, iv])
    return Pass("Every", vertex=vs, fragment=fs)
