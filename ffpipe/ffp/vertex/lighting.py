"""D3D9 vertex lighting (Lighting TRUE): directional, point and spot lights, the material and its colour
sources, global ambient, specular. The output is the diffuse (COLOR0) and specular (COLOR1) colour.

The program is specialised on the structure, as Mesa keys its fixed-function programs: which lights are
enabled and their types, the colour sources, LocalViewer, SpecularEnable. Every value (light colours,
positions, attenuation, cone angles, material, Ambient) is a uniform, so scenes that differ only in values
share one program. Light positions and directions are world-space values that the binder transforms by
View on the host (`ffp_light<n>_position` / `_direction`, eye space, the direction normalised).

Per light, with N the eye-space normal, P the eye-space position:
  directional: L = -direction, atten = 1, spot = 1
  point, spot: D = position - P, d = |D|, L = D / d; atten = 1 / (a0 + a1 d + a2 d^2), 0 beyond Range
  spot:        rho = dot(-L, direction); 1 inside cos(Theta/2), 0 outside cos(Phi/2), between
               ((rho - cos(Phi/2)) / (cos(Theta/2) - cos(Phi/2)))^Falloff
  ambient  += La * atten * spot
  diffuse  += Ld * max(dot(N, L), 0) * atten * spot
  specular += Ls * max(dot(N, H), 0)^Power * atten * spot where dot(N, L) > 0 (SpecularEnable),
              H = normalize(L + V), V = normalize(-P) (LocalViewer) or (0, 0, -1); Power <= 0 gives 1
Then COLOR0 = (sat(Me + Ma * Ambient + Ma * ambient + Md * diffuse).rgb, Md.a), COLOR1 = sat(Ms * specular).

Degenerate input stays finite: a zero-length vector normalises to zero (no light from it), a light at the
vertex or an attenuation sum <= 0 adds nothing, and with Phi <= Theta the cone is Theta's, with a hard edge.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ...diagnostics import EffectError
from ...ir.nodes import Assign, Comment, Expr, Var
from ...ir.types import FLOAT, FLOAT3, FLOAT4
from .. import build as b
from ..read import PassStates
from ..states import ENUMS, MAX_ACTIVE_LIGHTS, enum_name

if TYPE_CHECKING:
    from .program import FixedVertex

LIGHT = ENUMS["LIGHT"]
MCS = ENUMS["MCS"]
# The reflectances, the state that picks each one's source, and the material state it falls back to.
SOURCES = {"diffuse": ("DiffuseMaterialSource", "MaterialDiffuse"),
           "specular": ("SpecularMaterialSource", "MaterialSpecular"),
           "ambient": ("AmbientMaterialSource", "MaterialAmbient"),
           "emissive": ("EmissiveMaterialSource", "MaterialEmissive")}
VERTEX_COLOR = {MCS["COLOR1"]: "COLOR0", MCS["COLOR2"]: "COLOR1"}


@dataclass(frozen=True)
class Light:
    """One enabled light of the key: its D3D9 number and type."""

    index: int
    type: int


def enabled_lights(states: PassStates) -> list[Light]:
    """The enabled lights in index order (at most 8: D3D9 refuses to enable a ninth; ffpipe keeps the first
    eight and warns). A light enabled without any other state is the default directional light."""
    on = sorted(n for n in states.indices("LightEnable") if states.boolean("LightEnable", n))
    if len(on) > MAX_ACTIVE_LIGHTS:
        states.diagnostics.warn(f"{len(on)} lights are enabled; D3D9 enables at most {MAX_ACTIVE_LIGHTS}, so "
                                f"ffpipe lights with the first {MAX_ACTIVE_LIGHTS} (LightEnable[{on[0]}] ... "
                                f"[{on[MAX_ACTIVE_LIGHTS - 1]}])", states.span("LightEnable", on[-1]))
        on = on[:MAX_ACTIVE_LIGHTS]
    lights = []
    for n in on:
        kind = states.integer("LightType", n)
        if kind not in LIGHT.values():
            raise EffectError(f"LightType[{n}] = {kind} is not a light type (POINT, SPOT, DIRECTIONAL)",
                              states.span("LightType", n))
        if kind != LIGHT["DIRECTIONAL"] and all(
                states.raw(f"LightAttenuation{k}", n) == 0.0 for k in range(3)):
            states.diagnostics.warn(f"light {n} ({enum_name('LIGHT', kind)}) has LightAttenuation0..2 all 0, "
                                    "which D3D9 rejects; ffpipe lets it add nothing",
                                    states.first_span([("LightType", n), ("LightEnable", n)]))
        lights.append(Light(n, kind))
    return lights


class Lighting:
    """Emits the lighting of one vertex into the FixedVertex program `fv`."""

    def __init__(self, fv: FixedVertex):
        self.fv = fv
        self.st = fv.states
        self.v = fv.v

    def uniform4(self, name: str, state: str, index: int | None = None) -> Expr:
        return b.ref(self.v.uniform(name, FLOAT4, self.st.colorvalue_or_ref(state, index)))

    def scalar(self, name: str, state: str, index: int | None = None) -> Expr:
        return b.ref(self.v.scalar_uniform(name, self.st.number_or_ref(state, index)))

    def reflectance(self, which: str) -> Expr:
        """Md, Ms, Ma or Me: the vertex colour its source names, or the material."""
        source_state, material_state = SOURCES[which]
        source = self.st.integer(source_state)
        semantic = VERTEX_COLOR.get(source)
        if semantic is not None and self.st.boolean("ColorVertex") and self.fv.elements.has(semantic):
            return b.ref(self.v.input(semantic, FLOAT4))
        return self.uniform4(f"ffp_material_{which}", material_state)

    def emit(self, specular_wanted: bool) -> tuple[Expr, Expr | None]:
        """(COLOR0, COLOR1 or None): the lit colours (COLOR1 only with SpecularEnable)."""
        st, v = self.st, self.v
        lights = enabled_lights(st)
        specular = st.boolean("SpecularEnable") and specular_wanted
        span = st.span("Lighting")
        names = ", ".join(f"{n.index} {enum_name('LIGHT', n.type)}" for n in lights) or "none"
        v.emit(Comment(f"Lighting: lights {names}; SpecularEnable {'on' if specular else 'off'}", span))
        amb = v.local("light_ambient", FLOAT4, b.splat(0.0, FLOAT4))
        dif = v.local("light_diffuse", FLOAT4, b.splat(0.0, FLOAT4))
        spe = v.local("light_specular", FLOAT4, b.splat(0.0, FLOAT4)) if specular else None
        normal = self.fv.eye_normal() if self.fv.elements.has("NORMAL0") else b.splat(0.0, FLOAT3)
        for light in lights:
            self.light(light, normal, amb, dif, spe)
        md, ma, me = self.reflectance("diffuse"), self.reflectance("ambient"), self.reflectance("emissive")
        ambient = b.ref(v.uniform("ffp_ambient", FLOAT4, st.color_or_ref("Ambient")))
        total = b.add(b.add(me, b.mul(ma, ambient)), b.add(b.mul(ma, b.ref(amb)), b.mul(md, b.ref(dif))))
        v.emit(Comment("COLOR0 = (sat(Me + Ma * Ambient + Ma * ambient + Md * diffuse).rgb, Md.a)", span))
        diffuse = v.local("lit_diffuse", FLOAT4)
        v.emit(Assign(diffuse, b.float4(b.swz(b.sat(total), "xyz"), b.swz(md, "w"))))
        if spe is None:
            return b.ref(diffuse), None
        v.emit(Comment("COLOR1 = sat(Ms * specular)", st.span("SpecularEnable")))
        return b.ref(diffuse), b.sat(b.mul(self.reflectance("specular"), b.ref(spe)))

    def light(self, light: Light, normal: Expr, amb: Var, dif: Var, spe: Var | None) -> None:
        st, v, n = self.st, self.v, light.index
        span = st.first_span([("LightType", n), ("LightEnable", n)])
        prefix = f"ffp_light{n}_"
        v.emit(Comment(f"light {n}: {enum_name('LIGHT', light.type)}", span))
        tf = self.fv.transforms
        local = light.type != LIGHT["DIRECTIONAL"]
        scale: Expr | None = None  # atten * spot; None: 1
        if light.type != LIGHT["POINT"]:
            direction = b.ref(v.uniform(prefix + "direction", FLOAT3,
                                        tf.eye_vector(st.vector_or_ref("LightDirection", n), 0.0, True)))
        to_light = v.local(f"light{n}_l", FLOAT3)
        if local:
            position = b.ref(v.uniform(prefix + "position", FLOAT3,
                                       tf.eye_vector(st.vector_or_ref("LightPosition", n), 1.0, False)))
            delta = v.local(f"light{n}_delta", FLOAT3)
            v.emit(Assign(delta, b.sub(position, self.fv.eye_position())))
            dist = v.local(f"light{n}_d", FLOAT)
            v.emit(Assign(dist, b.call("length", b.ref(delta), type_=FLOAT)))
            d = b.ref(dist)
            v.emit(Assign(to_light, b.div(b.ref(delta), b.vmax(d, b.TINY))))
            a0, a1, a2 = (self.scalar(prefix + f"atten{k}", f"LightAttenuation{k}", n) for k in range(3))
            total = v.local(f"light{n}_attsum", FLOAT)
            v.emit(Assign(total, b.add(b.add(a0, b.mul(a1, d)), b.mul(a2, b.mul(d, d)))))
            lit = b.binary("&&", b.binary("<=", d, self.scalar(prefix + "range", "LightRange", n)),
                           b.binary(">", b.ref(total), 0.0))
            atten = v.local(f"light{n}_atten", FLOAT)
            v.emit(Comment(f"light {n}: atten = 1 / (a0 + a1 d + a2 d^2), 0 beyond Range or for a sum <= 0",
                           span))
            v.emit(Assign(atten, b.select(lit, b.div(1.0, b.vmax(b.ref(total), b.TINY)), 0.0)))
            scale = b.ref(atten)
        else:
            v.emit(Assign(to_light, b.neg(direction)))
        L = b.ref(to_light)
        if light.type == LIGHT["SPOT"]:
            scale = b.mul(scale, self.spot(n, L, direction))  # type: ignore[arg-type]
            factor = v.local(f"light{n}_scale", FLOAT)
            v.emit(Assign(factor, scale))
            scale = b.ref(factor)
        ndl = v.local(f"light{n}_ndotl", FLOAT)
        v.emit(Assign(ndl, b.dot(normal, L)))

        def scaled(x: Expr) -> Expr:
            return x if scale is None else b.mul(x, scale)

        v.emit(Assign(amb, b.add(b.ref(amb), scaled(self.uniform4(prefix + "ambient", "LightAmbient", n)))))
        v.emit(Assign(dif, b.add(b.ref(dif), scaled(b.mul(self.uniform4(prefix + "diffuse", "LightDiffuse", n),
                                                           b.vmax(b.ref(ndl), 0.0))))))
        if spe is None:
            return
        local_viewer = st.boolean("LocalViewer")
        view = b.safe_normalize(b.neg(self.fv.eye_position())) if local_viewer else b.const(0.0, 0.0, -1.0)
        half = v.local(f"light{n}_h", FLOAT3)
        v.emit(Assign(half, b.safe_normalize(b.add(L, view))))
        power = self.scalar("ffp_material_power", "MaterialPower")
        ndh = b.vmax(b.dot(normal, b.ref(half)), 0.0)
        highlight = b.select(b.binary(">", power, 0.0), b.call("pow", ndh, power), 1.0)
        term = scaled(b.mul(self.uniform4(prefix + "specular", "LightSpecular", n), highlight))
        v.emit(Comment(f"light {n}: specular only where dot(N, L) > 0", st.span("SpecularEnable")))
        v.emit(Assign(spe, b.select(b.binary(">", b.ref(ndl), 0.0), b.add(b.ref(spe), term), b.ref(spe))))

    def spot(self, n: int, L: Expr, direction: Expr) -> Expr:
        """The spot factor of light n (cone angles in radians, cosines of the half angles in the program)."""
        v, prefix = self.v, f"ffp_light{n}_"
        rho = v.local(f"light{n}_rho", FLOAT)
        v.emit(Assign(rho, b.dot(b.neg(L), direction)))
        cos_theta = v.local(f"light{n}_costheta", FLOAT)
        cos_phi = v.local(f"light{n}_cosphi", FLOAT)
        v.emit(Assign(cos_theta, b.call("cos", b.mul(self.scalar(prefix + "theta", "LightTheta", n), 0.5))))
        v.emit(Assign(cos_phi, b.call("cos", b.mul(self.scalar(prefix + "phi", "LightPhi", n), 0.5))))
        r, ct, cp = b.ref(rho), b.ref(cos_theta), b.ref(cos_phi)
        ramp = b.div(b.sub(r, cp), b.vmax(b.sub(ct, cp), b.TINY))
        falloff = b.call("pow", b.sat(ramp), self.scalar(prefix + "falloff", "LightFalloff", n))
        return b.select(b.binary(">", r, ct), 1.0, b.select(b.binary("<=", r, cp), 0.0, falloff))
