"""The list of every state with its status, as Markdown, for docs/effect-format.md (a test keeps the two
in step, so the document cannot drift from the tables in states.py)."""

from __future__ import annotations

from .states import ENUMS, IGNORED_STATES, MATRIX, StateDef, all_states, enum_name

SCOPE_TITLES = {"render": "Render states", "stage": "Texture-stage states", "sampler": "Sampler states",
                "light": "Lights (`[n]`: any light number)", "material": "Material", "transform": "Transforms",
                "clip": "User clip planes", "constant": "Shader constants", "object": "Objects a pass binds"}
BEGIN, END = "<!-- state list: begin (generated from ffpipe/ffp/states.py) -->", "<!-- state list: end -->"


def _default(d: StateDef) -> str:
    value = d.default_for(0)
    if d.name == "TexCoordIndex":
        return "the stage number"
    if isinstance(d.default, tuple) and d.enum:
        return f"{enum_name(d.enum, d.default[0])} (stage 0), {enum_name(d.enum, d.default[1])}"
    if value is None:
        return "identity (World, View, Projection: the scene's camera)" if d.kind == MATRIX else "none"
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if d.enum and isinstance(value, int):
        if d.kind == "flags":
            names = [n for n, v in ENUMS[d.enum].items() if v and value & v == v]
            return " \\| ".join(names) if value else "0"
        return enum_name(d.enum, value)
    if isinstance(value, tuple):
        return "(" + ", ".join(f"{v:g}" for v in value) + ")"
    if isinstance(value, int) and value > 0xFFFF:
        return f"{value:#x}"
    return f"{value:g}" if isinstance(value, float) else str(value)


def _status(d: StateDef) -> str:
    entry = IGNORED_STATES.get(d.name.lower())
    if entry is None:
        return "emulated"
    if entry.harmless is None:
        silent = "any value"
    elif entry.harmless:
        silent = ", ".join(f"{v:g}" for v in entry.harmless)
        if d.enum:
            silent = ", ".join(enum_name(d.enum, int(v)) for v in entry.harmless)
        elif d.kind == "bool":
            silent = ", ".join("TRUE" if v else "FALSE" for v in entry.harmless)
    else:
        silent = None
    extra = []
    if entry.enabled_by:
        extra.append(f"read only while {entry.enabled_by} is on")
    if entry.fixed_vertex_only:
        extra.append("ignored by D3D9 too under a vertex shader")
    note = f"{entry.note}" if entry.note else ""
    tail = "; ".join(x for x in [note, *extra] if x)
    head = "not emulated (warns when set)" if silent is None else f"not emulated (silent for {silent})"
    return head + (f": {tail}" if tail else "")


def state_list_markdown() -> str:
    """One table per scope: state, D3D9 number, value type, default, status."""
    out = [BEGIN]
    scope = None
    for d in all_states():
        if d.scope != scope:
            scope = d.scope
            out += ["", f"**{SCOPE_TITLES[scope]}**", "", "| state | number | value | default | status |",
                    "|---|---|---|---|---|"]
        name = f"`{d.name}[n]`" if d.indexed else f"`{d.name}`"
        kind = f"{d.kind} ({d.enum})" if d.enum else d.kind
        number = "" if d.number is None else str(d.number)
        out.append(f"| {name} | {number} | {kind} | {_default(d)} | {_status(d)} |")
    out.append(END)
    return "\n".join(out) + "\n"
