"""`ffpipe info`: what an effect holds and what a port needs to run it elsewhere, as one JSON-ready dict.

Parameters (type, semantic, annotations, default, register), textures and where their images come from,
samplers and their states, techniques (valid or not, and why) and passes: every state a pass sets by its
D3D9 name with values as names (`ColorOp[0] = MODULATE4X`), the resolved output-merger state, the shaders
(profile, entry, inputs and outputs by semantic), and the GLSL names each uniform, sampler and attribute has
in the emitted shaders. `ffpipe compile` writes `pass_info` next to each pass's GLSL.

The shape is versioned by SCHEMA_VERSION (docs/cli.md documents it); a change that removes or renames a key
raises the version.
"""

from __future__ import annotations

from dataclasses import fields, is_dataclass
from pathlib import Path

from .diagnostics import FfpipeError
from .ffp import states as S
from .ir.module import Effect, ParamRef, Pass, PassShader, RenderState, SamplerDecl, SamplerState, Technique
from .ir.nodes import Program, Var

SCHEMA_VERSION = 1

# RenderState field -> (D3D9 state it comes from, enum table naming its values or None).
RENDER_FIELDS = {
    "cull_mode": ("CullMode", "CULL"), "z_enable": ("ZEnable", None), "z_write": ("ZWriteEnable", None),
    "z_func": ("ZFunc", "CMP"), "alpha_blend": ("AlphaBlendEnable", None), "src_blend": ("SrcBlend", "BLEND"),
    "dest_blend": ("DestBlend", "BLEND"), "blend_op": ("BlendOp", "BLENDOP"), "blend_factor": ("BlendFactor", None),
    "color_write": ("ColorWriteEnable", "COLORWRITE"), "point_size": ("PointSize", None),
    "point_size_min": ("PointSize_Min", None), "point_size_max": ("PointSize_Max", None),
    "point_sprite": ("PointSpriteEnable", None), "flat_shading": ("ShadeMode", None),
    "fill_mode": ("FillMode", "FILL"),
}  # a RenderState field missing here is listed under its own name
# SamplerState field -> (D3D9 sampler state, enum table or None).
SAMPLER_FIELDS = {
    "min_filter": ("MinFilter", "TEXF"), "mag_filter": ("MagFilter", "TEXF"), "mip_filter": ("MipFilter", "TEXF"),
    "address_u": ("AddressU", "TADDRESS"), "address_v": ("AddressV", "TADDRESS"),
    "address_w": ("AddressW", "TADDRESS"), "border_color": ("BorderColor", None),
    "mip_lod_bias": ("MipMapLodBias", None), "max_mip_level": ("MaxMipLevel", None),
    "max_anisotropy": ("MaxAnisotropy", None),
}
MATRIX_NOTE = ("uniform matrices are uploaded row-major, as D3DX stores them, into GLSL matRxC unchanged: the GLSL "
               "value is the transpose of the HLSL one and mul(v, M) is emitted as M * v")


def _json(value: object) -> object:
    """Annotation, default and constant values as JSON: tuples become lists, a structured value (such as
    the fixed-function stage's matrix products) an object naming its kind, anything else its text."""
    if isinstance(value, tuple | list):
        return [_json(v) for v in value]
    if is_dataclass(value) and not isinstance(value, type):
        return {"kind": type(value).__name__, **{f.name: _json(getattr(value, f.name)) for f in fields(value)}}
    if value is None or isinstance(value, str | int | float | bool):
        return value
    return str(value)


def flag_names(enum: str, value: int) -> str:
    """A flags value as D3D9 names joined with ' | ' (TEXTURE | ALPHAREPLICATE, RED | GREEN, COUNT2 |
    PROJECTED, CAMERASPACENORMAL | 1), or the number when no name covers it."""
    table = S.ENUMS[enum]
    if enum == "TA":
        parts = [S.enum_name("TA", value & S.TA_SOURCE_MASK)]
        parts += [n for n in ("COMPLEMENT", "ALPHAREPLICATE") if value & table[n]]
        return " | ".join(parts)
    if enum == "TSS_TCI":
        mode, index = value & ~S.TCI_INDEX_MASK, value & S.TCI_INDEX_MASK
        if not mode:
            return str(index)
        return S.enum_name(enum, mode) + (f" | {index}" if index else "")
    if enum == "TTFF":
        count, projected = value & 0xFF, value & table["PROJECTED"]
        return " | ".join([S.enum_name(enum, count)] + (["PROJECTED"] if projected else []))
    if value == 0:
        return next((n for n, v in table.items() if v == 0), "0")
    parts, rest = [], value
    for name, bit in table.items():
        if bit and bit & (bit - 1) == 0 and rest & bit and name not in parts:
            parts.append(name)
            rest &= ~bit
    return " | ".join(parts + ([hex(rest)] if rest else [])) if parts else str(value)


def state_value(name: str, value: object) -> object:
    """One pass or sampler state value as a port reads it: enum values by name, flags joined, booleans as
    TRUE/FALSE, colours and matrices as number lists, `<Param>` references, `compile profile entry()`."""
    d = S.lookup_state(name)
    if value is None:
        return "NULL"
    if isinstance(value, ParamRef):
        return f"<{value.name}>"
    if isinstance(value, Program):
        return f"compile {value.profile} {value.name}()" if value.profile else value.name
    if isinstance(value, PassShader):
        return value.name
    if isinstance(value, SamplerDecl):
        return {"sampler_state": {k: state_value(k, sv.value) for k, sv in value.states.items()}}
    if isinstance(value, bool) or (d is not None and d.kind == S.BOOL and isinstance(value, int)):
        return "TRUE" if value else "FALSE"
    if d is not None and d.enum and isinstance(value, int):
        return flag_names(d.enum, value) if d.kind == S.FLAGS else S.enum_name(d.enum, value)
    return _json(value)


def _state_key(name: str, index: int | None) -> str:
    return name if index is None else f"{name}[{index}]"


def _typed(obj: RenderState | SamplerState, table: dict[str, tuple[str, str | None]]) -> dict[str, object]:
    out: dict[str, object] = {}
    for f in fields(obj):
        value = getattr(obj, f.name)
        state, enum = table.get(f.name, (f.name, None))
        if f.name == "flat_shading":
            out[state] = "FLAT" if value else "GOURAUD"
        elif isinstance(value, bool):
            out[state] = "TRUE" if value else "FALSE"
        elif enum is not None:
            out[state] = flag_names(enum, value) if enum == "COLORWRITE" else S.enum_name(enum, value)
        else:
            out[state] = _json(value)
    return out


def _vars(variables: list[Var]) -> list[dict[str, object]]:
    return [{"semantic": v.semantic, "type": str(v.type)} for v in variables]


def _shader(pass_: Pass, state: str, program: Program | None, ffp_name: str) -> dict[str, object]:
    compiled = pass_.state(state)
    source = compiled.value if compiled is not None else None
    if program is None or program.name == ffp_name or source is None:
        kind = "fixed_function"
        out: dict[str, object] = {"kind": kind, "profile": None, "entry": None}
    else:
        profile = source.profile if isinstance(source, Program) else None
        out = {"kind": "compiled" if profile else "assembly", "profile": profile, "entry": source.name}
    if program is not None:
        out["inputs"], out["outputs"] = _vars(program.inputs), _vars(program.outputs)
    return out


def sampler_states(state: SamplerState) -> dict[str, object]:
    return _typed(state, SAMPLER_FIELDS)


def pass_info(effect: Effect, technique: Technique, pass_: Pass, target: str = "glsl330") -> dict[str, object]:
    """One lowered pass: states as set, resolved render state, shaders, samplers and the GLSL interface."""
    from .back.glsl import emit_pass
    from .back.glsl.conventions import HALF_PIXEL_UNIFORM
    from .ffp.lower import FFP_FRAGMENT, FFP_VERTEX
    from .scene.textures import sampler_indices

    glsl = emit_pass(pass_, target)
    glsl_sampler = {var: name for name, var in glsl.samplers.items()}
    indices = sampler_indices(effect, pass_)
    samplers = []
    for var, binding in pass_.samplers.items():
        samplers.append({"variable": var, "index": indices.get(var), "glsl": glsl_sampler.get(var),
                         "texture": binding.texture, "states": sampler_states(binding.state)})
    uniforms = {}
    for name, var in glsl.uniforms.items():
        entry: dict[str, object] = {"name": var.name, "type": str(var.type)}
        param = effect.parameters.get(var.name)
        const = pass_.constants.get(var.name)
        if param is not None:
            entry["parameter"], entry["semantic"] = param.name, param.semantic
        elif isinstance(const, ParamRef):
            entry["parameter"] = const.name
        elif const is not None:
            entry["value"] = _json(const)
        elif var.semantic:
            entry["semantic"] = var.semantic
        uniforms[name] = entry
    return {
        "name": pass_.name,
        "states": {_state_key(n, i): state_value(n, sv.value) for (n, i), sv in pass_.states.items()},
        "render": _typed(pass_.render, RENDER_FIELDS),
        "vertex_shader": _shader(pass_, "VertexShader", pass_.vertex, FFP_VERTEX),
        "pixel_shader": _shader(pass_, "PixelShader", pass_.fragment, FFP_FRAGMENT),
        "samplers": samplers,
        "glsl": {"target": target, "uniforms": uniforms, "samplers": dict(glsl.samplers),
                 "attributes": dict(glsl.attributes), "varyings": dict(glsl.varyings),
                 "half_pixel_uniform": HALF_PIXEL_UNIFORM, "matrices": MATRIX_NOTE},
    }


def _texture_info(effect: Effect, name: str) -> dict[str, object]:
    from .imageio import load_texture_file
    from .scene.textures import PLACEHOLDER_TEXT, image_source

    decl = effect.textures[name]
    source = image_source(effect, name)
    image: dict[str, object] = {"source": source.kind}
    if source.kind in ("file", "missing"):
        image["name"] = source.name
    if source.kind == "file":
        image["path"] = str(source.path)
        try:
            texture = load_texture_file(source.path)
            top = texture.levels[0]
            image.update(format=texture.format, kind=texture.kind, width=top.shape[-2], height=top.shape[-3],
                         levels=len(texture.levels))
        except FfpipeError as err:  # an unreadable file is reported, not raised
            image["error"] = err.message
    elif source.kind == "missing":
        image["searched"] = [str(p) for p in source.searched]
    elif source.kind == "shader":
        image.update(function=source.function, width=decl.width, height=decl.height)
    if source.kind in ("missing", "none"):
        image["placeholder"] = PLACEHOLDER_TEXT
    return {"name": name, "annotations": _json_dict(decl.annotations), "image": image}


def _json_dict(d: dict[str, object]) -> dict[str, object]:
    return {k: _json(v) for k, v in d.items()}


def effect_info(effect: Effect, target: str = "glsl330") -> dict[str, object]:
    """The whole effect as the documented JSON shape (schema_version SCHEMA_VERSION)."""
    params = [{"name": p.name, "type": str(p.type), "semantic": p.semantic,
               "annotations": _json_dict(p.annotations), "default": _json(p.value),
               "register": getattr(p, "register", None)} for p in effect.parameters.values()]
    samplers = [{"name": s.name, "texture": s.texture, "register": getattr(s, "register", None),
                 "states": {k: state_value(k, sv.value) for k, sv in s.states.items()}}
                for s in effect.samplers.values()]
    techniques = []
    for t in effect.techniques:
        entry: dict[str, object] = {"name": t.name, "valid": t.error is None,
                                    "error": t.error.render() if t.error else None,
                                    "annotations": _json_dict(t.annotations)}
        entry["passes"] = [pass_info(effect, t, p, target) for p in t.passes] if t.error is None else []
        techniques.append(entry)
    return {"schema_version": SCHEMA_VERSION, "effect": str(effect.path),
            "parameters": params, "textures": [_texture_info(effect, n) for n in effect.textures],
            "samplers": samplers, "techniques": techniques}


def pass_file_info(effect: Effect, technique: Technique, pass_: Pass, target: str,
                   shaders: tuple[Path, Path]) -> dict[str, object]:
    """What `compile` writes beside a pass's GLSL: the pass info plus the textures its samplers read."""
    info = pass_info(effect, technique, pass_, target)
    read = {s["texture"] for s in info["samplers"] if s["texture"]}
    return {"schema_version": SCHEMA_VERSION, "effect": str(effect.path), "technique": technique.name,
            "vertex_shader_file": shaders[0].name, "fragment_shader_file": shaders[1].name, **info,
            "textures": [_texture_info(effect, n) for n in effect.textures if n in read]}


def _value_text(value: object) -> str:
    if isinstance(value, dict):
        return "sampler_state { " + " ".join(f"{k} = {_value_text(v)};" for k, v in
                                               value.get("sampler_state", value).items()) + " }"
    if isinstance(value, list):
        return "{" + ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in value) + "}"
    return str(value)


def _image_text(image: dict) -> str:
    kind = image["source"]
    if kind == "file":
        detail = image.get("error") or f"{image.get('format')}, {image.get('kind')} {image.get('width')}x" \
                                       f"{image.get('height')}"
        return f"file {image['path']} ({detail})"
    if kind == "missing":
        return f"'{image['name']}' not found (searched {', '.join(image['searched'])}): placeholder"
    if kind == "shader":
        return f"texture shader {image['function']}() {image['width']}x{image['height']}"
    return "no image: placeholder"


def info_text(doc: dict) -> str:
    """The info dict as indented text, one fact per line."""
    lines = [f"effect {doc['effect']}"]
    lines.append("parameters:")
    for p in doc["parameters"]:
        sem = f" : {p['semantic']}" if p["semantic"] else ""
        reg = f" : register({p['register']})" if p["register"] else ""
        default = f" = {_value_text(p['default'])}" if p["default"] is not None else ""
        notes = f"  {p['annotations']}" if p["annotations"] else ""
        lines.append(f"  {p['type']} {p['name']}{sem}{reg}{default}{notes}")
    lines.append("textures:")
    lines += [f"  {t['name']}: {_image_text(t['image'])}" for t in doc["textures"]]
    lines.append("samplers:")
    for s in doc["samplers"]:
        states = " ".join(f"{k} = {_value_text(v)};" for k, v in s["states"].items())
        lines.append(f"  {s['name']}: {states}".rstrip())
    lines.append("techniques:")
    for t in doc["techniques"]:
        if not t["valid"]:
            lines.append(f"  {t['name']}: INVALID")
            lines += [f"    {line}" for line in t["error"].splitlines()]
            continue
        lines.append(f"  {t['name']}")
        for p in t["passes"]:
            lines += _pass_text(p)
    return "\n".join(lines)


def _pass_text(p: dict) -> list[str]:
    lines = [f"    pass {p['name']}"]
    lines += [f"      {k} = {_value_text(v)};" for k, v in p["states"].items()]
    r = p["render"]
    lines.append("      render: " + ", ".join(f"{k} {_value_text(v)}" for k, v in r.items()))
    for key, label in (("vertex_shader", "vertex shader"), ("pixel_shader", "pixel shader")):
        s = p[key]
        head = "fixed function" if s["kind"] == "fixed_function" else f"{s['entry']} ({s['profile'] or 'asm'})"
        ins = ", ".join(f"{v['semantic']} {v['type']}" for v in s.get("inputs", []))
        outs = ", ".join(f"{v['semantic']} {v['type']}" for v in s.get("outputs", []))
        lines.append(f"      {label}: {head}; in: {ins or '-'}; out: {outs or '-'}")
    for s in p["samplers"]:
        states = ", ".join(f"{k} {_value_text(v)}" for k, v in s["states"].items())
        lines.append(f"      sampler {s['variable']} (index {s['index']}, GLSL {s['glsl']}) <- "
                     f"{s['texture'] or 'nothing'}: {states}")
    for name, u in p["glsl"]["uniforms"].items():
        what = u.get("parameter") or u.get("semantic") or _value_text(u.get("value"))
        lines.append(f"      uniform {name} {u['type']} <- {what}")
    return lines
