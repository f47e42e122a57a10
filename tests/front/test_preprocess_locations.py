"""Messages about text that came through an #include or a macro expansion point at the file the user wrote."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import Diagnostics, EffectError
from ffpipe.front import parse_file
from ffpipe.load import load, load_text

from .conftest import error

VS = ("float4x4 WVP : WORLDVIEWPROJECTION;\n"
      "float4 vs(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n")


def rendered(path, **options) -> str:
    with pytest.raises(EffectError) as info:
        load(path, **options).require_valid_techniques()
    return info.value.render()


def test_a_syntax_error_in_an_included_file_points_into_it(tmp_path):
    (tmp_path / "inc.fxh").write_text("float ok;\n#define ONE 1.0\nfloat4 bad = float4(ONE, 2, 3.4.5, ONE);\n")
    main = tmp_path / "main.fx"
    main.write_text('#include "inc.fxh"\nfloat more;\n')
    with pytest.raises(EffectError) as info:
        parse_file(str(main))
    assert info.value.render() == (
        f"{tmp_path / 'inc.fxh'}:3:29: error: invalid number '3.4.5'\n"
        "    float4 bad = float4(ONE, 2, 3.4.5, ONE);\n"
        "                                ^~~~~")


def test_a_state_error_from_a_macro_body_points_at_the_use_with_a_note(tmp_path):
    (tmp_path / "states.fxh").write_text("// stage helpers\n"
                                         "#define ADD_STAGE(s) ColorOp[s] = Ad; ColorArg1[s] = Texture;\n")
    main = tmp_path / "main.fx"
    main.write_text('#include "states.fxh"\n' + VS + "technique T { pass P {\n    ADD_STAGE(0)\n} }\n")
    assert rendered(main).splitlines()[:4] == [
        f"{main}:5:5: error: 'Ad' is not a valid value for ColorOp; expected one of DISABLE, SELECTARG1, "
        "SELECTARG2, MODULATE, MODULATE2X, MODULATE4X, ADD, ADDSIGNED, ADDSIGNED2X, SUBTRACT, ADDSMOOTH, "
        "BLENDDIFFUSEALPHA, BLENDTEXTUREALPHA, BLENDFACTORALPHA, BLENDTEXTUREALPHAPM, BLENDCURRENTALPHA, "
        "PREMODULATE, MODULATEALPHA_ADDCOLOR, MODULATECOLOR_ADDALPHA, MODULATEINVALPHA_ADDCOLOR, "
        "MODULATEINVCOLOR_ADDALPHA, BUMPENVMAP, BUMPENVMAPLUMINANCE, DOTPRODUCT3, MULTIPLYADD, LERP (did you mean "
        "'ADD'?)",
        "        ADD_STAGE(0)",
        "        ^~~~~~~~~~~~",
        f"note: in expansion of macro 'ADD_STAGE', defined at {tmp_path / 'states.fxh'}:2",
    ]


def test_an_argument_is_located_where_it_is_written():
    text = ("#define STAGE(s, op, a1) ColorOp[s] = op; ColorArg1[s] = a1;\n" + VS
            + "technique T { pass P {\n    STAGE(0, SelectArg1,\n          Texure)\n} }\n")
    assert error(text).splitlines()[1:] == [
        "              Texure)",
        "              ^~~~~~",
        "note: in expansion of macro 'STAGE', defined at t.fx:1",
    ]
    assert error(text).splitlines()[0].startswith("t.fx:6:11: error: 'Texure' is not a valid value for ColorArg1")


def test_a_parse_error_inside_an_expansion_points_at_the_use():
    text = "#define DECL(name) float name = 1\nDECL(a); DECL(b)\nDECL(c);\n"
    assert error(text) == (
        "t.fx:2:10: error: expected ';' after '1'\n"
        "    DECL(a); DECL(b)\n"
        "             ^~~~~~~\n"
        "note: in expansion of macro 'DECL', defined at t.fx:1")


def test_nested_expansions_give_one_note_per_macro_innermost_first():
    text = ("#define INNER(s) ColorOp[s] = Bogus;\n#define OUTER(s) INNER(s)\n" + VS
            + "technique T { pass P { OUTER(0) } }\n")
    lines = error(text).splitlines()
    assert lines[0].startswith("t.fx:5:24: error: 'Bogus' is not a valid value for ColorOp")
    assert lines[1:] == [
        "    technique T { pass P { OUTER(0) } }",
        "                           ^~~~~~~~",
        "note: in expansion of macro 'INNER', defined at t.fx:1",
        "note: in expansion of macro 'OUTER', defined at t.fx:2",
    ]


def test_a_warning_from_an_expansion_carries_the_note_too():
    text = ("#define STAGE0 ColorOp[0] = Modulate; ColorArg1[0] = Texture; ColorArg2[0] = Diffuse;\n" + VS
            + "technique T { pass P { VertexShader = compile vs_1_1 vs(); STAGE0 } }\n")
    diag = Diagnostics()
    load_text(text, "t.fx", diagnostics=diag)
    assert len(diag.warnings) == 1
    assert diag.warnings[0].splitlines()[1:] == [
        "    technique T { pass P { VertexShader = compile vs_1_1 vs(); STAGE0 } }",
        "                                                               ^~~~~~",
        "note: in expansion of macro 'STAGE0', defined at t.fx:1",
    ]


def test_columns_of_text_that_is_not_expanded_are_unchanged():
    # The error is after a macro use on the same line and on the next line: both at their own columns.
    text = "#define ZERO 0.0\nfloat a = ZERO; float b = ZERO + 1.2.3;\nfloat c = 4.5.6;\n"
    assert error(text).splitlines()[0] == "t.fx:2:34: error: invalid number '1.2.3'"
    assert error("float a = 1;\nfloat c = 4.5.6;\n").splitlines()[0] == "t.fx:2:11: error: invalid number '4.5.6'"
