"""`#include`: search order, path separators, guards, and a state-block macro from a header driving a pass."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import Diagnostics, EffectError, Source
from ffpipe.front import parse_file
from ffpipe.front.preprocess import preprocess
from ffpipe.load import load

from .conftest import error


def write(path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def params(path, **options) -> list[str]:
    return list(parse_file(str(path), **options).parameters)


def test_include_is_relative_to_the_including_file(tmp_path):
    write(tmp_path / "sub" / "common.fxh", '#include "more.fxh"\nfloat fromCommon;\n')
    write(tmp_path / "sub" / "more.fxh", "#define SIZE 3\nfloat fromMore;\n")
    main = write(tmp_path / "main.fx", '#include "sub/common.fxh"\nfloat arr = SIZE;\n')
    effect = parse_file(str(main))
    assert list(effect.parameters) == ["fromMore", "fromCommon", "arr"]
    assert effect.parameters["arr"].value == (3.0,)
    assert effect.parameters["fromMore"].span.path == str(tmp_path / "sub" / "more.fxh")
    assert effect.parameters["fromMore"].span.line == 2
    assert effect.parameters["arr"].span.line == 2


def test_the_including_folder_comes_before_the_include_dirs_and_those_go_in_order(tmp_path):
    write(tmp_path / "fx" / "common.fxh", "float local;\n")
    write(tmp_path / "i1" / "common.fxh", "float first;\n")
    write(tmp_path / "i1" / "only.fxh", "float onlyFirst;\n")
    write(tmp_path / "i2" / "only.fxh", "float onlySecond;\n")
    write(tmp_path / "i2" / "second.fxh", "float fromSecond;\n")
    main = write(tmp_path / "fx" / "main.fx", '#include "common.fxh"\n#include <only.fxh>\n#include "second.fxh"\n')
    dirs = [tmp_path / "i1", tmp_path / "i2"]
    assert params(main, include_dirs=dirs) == ["local", "onlyFirst", "fromSecond"]
    assert params(main, include_dirs=dirs[::-1]) == ["local", "onlySecond", "fromSecond"]


def test_the_folders_of_the_outer_includers_are_searched_next(tmp_path):
    # As Microsoft's compilers do: sub/a.fxh finds shared.fxh beside main.fx, its includer, when sub has none.
    write(tmp_path / "sub" / "a.fxh", '#include "shared.fxh"\n')
    write(tmp_path / "shared.fxh", "float besideMain;\n")
    main = write(tmp_path / "main.fx", '#include "sub/a.fxh"\n')
    assert params(main) == ["besideMain"]
    write(tmp_path / "sub" / "shared.fxh", "float besideA;\n")
    assert params(main) == ["besideA"]


def test_backslash_is_a_path_separator(tmp_path):
    write(tmp_path / "sub" / "dir" / "inner.fxh", "float inner;\n")
    write(tmp_path / "sub" / "dir" / "other.fxh", "float other;\n")
    main = write(tmp_path / "main.fx", '#include "sub\\dir\\inner.fxh"\n#include <sub\\dir/other.fxh>\n')
    assert params(main) == ["inner", "other"]


def test_a_file_name_that_differs_in_case_is_found_with_a_warning(tmp_path):
    write(tmp_path / "Common.fxh", "float c;\n")
    main = write(tmp_path / "main.fx", '#include "COMMON.FXH"\n')
    diag = Diagnostics()
    assert params(main, diagnostics=diag) == ["c"]
    assert diag.warnings == [
        f"{main}:1:1: warning: included file 'COMMON.FXH' found as '{tmp_path / 'Common.fxh'}', whose letter case "
        'differs\n    #include "COMMON.FXH"\n    ^~~~~~~~']


def test_include_guards_and_pragma_once_read_a_header_once(tmp_path):
    write(tmp_path / "guarded.fxh", "#ifndef GUARDED_FXH\n#define GUARDED_FXH\nfloat g;\n#endif\n")
    write(tmp_path / "once.fxh", "#pragma once\nfloat o;\n")
    main = write(tmp_path / "main.fx", '#include "guarded.fxh"\n#include "once.fxh"\n'
                                       '#include "guarded.fxh"\n#include "once.fxh"\n')
    assert params(main) == ["g", "o"]


def test_a_macro_naming_the_file(tmp_path):
    write(tmp_path / "lo.fxh", "float low;\n")
    main = write(tmp_path / "main.fx", '#define HEADER "lo.fxh"\n#include HEADER\n')
    assert params(main) == ["low"]


def test_missing_include_is_located_at_the_directive_and_says_where_it_looked(tmp_path):
    assert error('float a;\n  #include "nope.fxh"\n') == (
        "t.fx:2:3: error: cannot read included file 'nope.fxh': No such file or directory\n"
        '      #include "nope.fxh"\n'
        "      ^~~~~~~~\n"
        "note: searched '.'")
    main = write(tmp_path / "main.fx", '#include "nope.fxh"\n')
    with pytest.raises(EffectError) as info:
        parse_file(str(main), include_dirs=[tmp_path / "inc"])
    assert info.value.notes == [f"searched '{tmp_path}', '{tmp_path / 'inc'}'"]


def test_a_file_including_itself_stops_at_the_depth_limit(tmp_path):
    main = write(tmp_path / "loop.fx", '#include "loop.fx"\n')
    with pytest.raises(EffectError) as info:
        parse_file(str(main))
    assert info.value.render().splitlines()[0] == (
        f"{main}:1:1: error: #include nested more than 32 deep (does 'loop.fx' include itself without an "
        "include guard?)")


def test_bad_include_syntax():
    with pytest.raises(EffectError, match=r'#include needs "FILE" or <FILE>'):
        preprocess(Source("t.fx", "#include nothing\n"))


# D3DTOP_* and D3DTA_* numbers from d3d9types.h.
SELECTARG1, MODULATE, MODULATE2X, DISABLE = 2, 4, 5, 1
DIFFUSE, CURRENT, TEXTURE = 0, 1, 2


def test_a_state_block_macro_from_a_header_drives_a_real_pass(tmp_path):
    write(tmp_path / "include" / "stages.fxh",
          "#define BW_TEXTURESTAGE(s, op, a1, a2) ColorOp[s] = op; ColorArg1[s] = a1; ColorArg2[s] = a2;\n"
          "#define BW_ALPHASTAGE(s, op, a1) \\\n    AlphaOp[s] = op; \\\n    AlphaArg1[s] = a1;\n"
          "#define BW_END(s) ColorOp[s] = Disable; AlphaOp[s] = Disable;\n")
    main = write(tmp_path / "fx" / "lit.fx", (
        '#include "stages.fxh"\n'
        "float4x4 WVP : WORLDVIEWPROJECTION;\n"
        "texture Tex;\nsampler S = sampler_state { Texture = <Tex>; };\n"
        "float4 vs(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
        "technique T { pass P {\n"
        "    VertexShader = compile vs_1_1 vs();\n"
        "    Sampler[0] = (S);\n"
        "    BW_TEXTURESTAGE(0, Modulate2X, Texture, Diffuse)\n"
        "    BW_ALPHASTAGE(0, SelectArg1, Texture)\n"
        "    BW_END(1)\n"
        "} }\n"))
    effect = load(main, include_dirs=[tmp_path / "include"])
    pass_ = effect.techniques[0].passes[0]
    got = {key: pass_.state(*key).value for key in [("ColorOp", 0), ("ColorArg1", 0), ("ColorArg2", 0),
                                                    ("AlphaOp", 0), ("AlphaArg1", 0), ("ColorOp", 1),
                                                    ("AlphaOp", 1)]}
    assert got == {("ColorOp", 0): MODULATE2X, ("ColorArg1", 0): TEXTURE, ("ColorArg2", 0): DIFFUSE,
                   ("AlphaOp", 0): SELECTARG1, ("AlphaArg1", 0): TEXTURE, ("ColorOp", 1): DISABLE,
                   ("AlphaOp", 1): DISABLE}
    # A value passed as an argument is located where it is written in lit.fx, one from the macro's body at
    # the macro's use; both with the note naming the macro.
    header = tmp_path / "include" / "stages.fxh"
    span = pass_.state("ColorOp", 0).span
    assert (span.path, span.line, span.col) == (str(main), 9, 24)
    assert span.notes == (f"in expansion of macro 'BW_TEXTURESTAGE', defined at {header}:1",)
    span = pass_.state("AlphaOp", 1).span
    assert (span.path, span.line, span.col, span.length) == (str(main), 11, 5, 9)
    assert span.notes == (f"in expansion of macro 'BW_END', defined at {header}:5",)
    # The fragment program the stages lowered to multiplies texture by diffuse (MODULATE2X: * 2).
    assert pass_.fragment is not None


def test_the_code_of_a_yaml_effect_is_preprocessed_with_defines_and_includes(tmp_path):
    write(tmp_path / "inc" / "tiling.fxh", "#define TILING 4.0\n")
    effect_file = write(tmp_path / "e.yaml", (
        "code: |\n"
        '  #include "tiling.fxh"\n'
        "  #ifdef DOUBLE\n"
        "  float Tiling = TILING * 2.0;\n"
        "  #else\n"
        "  float Tiling = TILING;\n"
        "  #endif\n"
        "techniques:\n"
        "  T:\n"
        "    - name: P\n"
        "      states:\n"
        "        CullMode: None\n"))
    plain = parse_file(str(effect_file), include_dirs=[tmp_path / "inc"])
    doubled = parse_file(str(effect_file), include_dirs=[tmp_path / "inc"], defines={"DOUBLE": "1"})
    assert plain.parameters["Tiling"].value == (4.0,)
    assert doubled.parameters["Tiling"].value == (8.0,)  # 4.0 * 2.0
    # Positions are those of the YAML file: 'Tiling' on line 4, column 9 (two spaces of indent, 'float ').
    span = doubled.parameters["Tiling"].span
    assert (span.path, span.line, span.col) == (str(effect_file), 4, 9)


def test_an_include_dir_written_with_backslashes(tmp_path):
    write(tmp_path / "inc" / "common" / "c.fxh", "float c;\n")
    main = write(tmp_path / "main.fx", '#include "c.fxh"\n')
    assert params(main, include_dirs=[f"{tmp_path}\\inc\\common"]) == ["c"]
