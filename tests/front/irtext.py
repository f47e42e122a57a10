"""A compact text form of IR programs, so tests can state the expected lowering as readable lines."""

from __future__ import annotations

from ffpipe.ir import nodes as ir


def expr(e: ir.Expr) -> str:
    if isinstance(e, ir.Const):
        vals = ",".join(f"{v:g}" for v in e.value)
        return (
            f"{e.type}({vals})"
            if e.type.shape
            else f"{vals}{'' if e.type.base == 'float' else e.type.base[0]}"
        )
    if isinstance(e, ir.Ref):
        return e.var.name
    if isinstance(e, ir.Swizzle):
        return f"{expr(e.base)}.{''.join('xyzw'[c] for c in e.comps)}"
    if isinstance(e, ir.Index):
        return f"{expr(e.base)}[{e.index}]"
    if isinstance(e, ir.Unary):
        return f"({e.op}{expr(e.operand)})"
    if isinstance(e, ir.Binary):
        return f"({expr(e.left)} {e.op} {expr(e.right)})"
    if isinstance(e, ir.Call):
        return f"{e.func}({', '.join(expr(a) for a in e.args)})"
    if isinstance(e, ir.Construct):
        return f"{e.type}({', '.join(expr(a) for a in e.args)})"
    if isinstance(e, ir.Convert):
        return f"({e.type}){expr(e.operand)}"
    if isinstance(e, ir.Select):
        return f"({expr(e.cond)} ? {expr(e.if_true)} : {expr(e.if_false)})"
    if isinstance(e, ir.Sample):
        return f"sample.{e.mode}({e.sampler.name}, {expr(e.coord)})"
    raise TypeError(e)


def stmts(body: list[ir.Stmt], indent: str = "") -> list[str]:
    out = []
    for s in body:
        if isinstance(s, ir.Assign):
            mask = "." + "".join("xyzw"[c] for c in s.mask) if s.mask is not None else ""
            out.append(f"{indent}{s.target.name}{mask} = {expr(s.value)}")
        elif isinstance(s, ir.If):
            out.append(f"{indent}if {expr(s.cond)}")
            out += stmts(s.then_body, indent + "  ")
            if s.else_body:
                out.append(f"{indent}else")
                out += stmts(s.else_body, indent + "  ")
        elif isinstance(s, ir.Discard):
            out.append(f"{indent}discard if {expr(s.cond)}")
        elif isinstance(s, ir.Comment):
            out.append(f"{indent}// {s.text}")
        else:
            raise TypeError(s)
    return out


def program(p: ir.Program) -> str:
    return "\n".join(stmts(p.body))
