"""The preprocessor: includes, defines, conditionals, and line mapping back to the right file."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import EffectError, Source
from ffpipe.front import parse_file
from ffpipe.front.preprocess import preprocess

from .conftest import error, parse


def test_define_substitutes_whole_words_outside_strings():
    pre = preprocess(Source("x.fx", '#define N 4\nfloat a = N; float NN = 1; string s = "N";\n'))
    assert pre.text.splitlines() == ["", 'float a = 4; float NN = 1; string s = "N";']


def test_conditionals_choose_branches():
    text = (
        "#define A\n#ifdef A\nfloat a;\n#else\nfloat b;\n#endif\n"
        "#ifndef A\nfloat c;\n#endif\n#if 0\nfloat d;\n#elif 1\nfloat e;\n#endif\n"
    )
    effect = parse(text)
    assert list(effect.parameters) == ["a", "e"]


def test_directive_inside_a_block_comment_is_ignored():
    effect = parse("/*\n#define X 1\n*/\nfloat X;\n")
    assert list(effect.parameters) == ["X"]


def test_include_is_relative_to_the_including_file(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "common.fxh").write_text('#include "more.fxh"\nfloat fromCommon;\n')
    (tmp_path / "sub" / "more.fxh").write_text("#define SIZE 3\nfloat fromMore;\n")
    main = tmp_path / "main.fx"
    main.write_text('#include "sub/common.fxh"\nfloat arr = SIZE;\n')
    effect = parse_file(str(main))
    assert list(effect.parameters) == ["fromMore", "fromCommon", "arr"]
    assert effect.parameters["arr"].value == (3.0,)
    assert effect.parameters["fromMore"].span.path == str(tmp_path / "sub" / "more.fxh")
    assert effect.parameters["fromMore"].span.line == 2
    assert effect.parameters["arr"].span.line == 2


def test_missing_include_is_located_at_the_directive():
    assert error('float a;\n  #include "nope.fxh"\n').splitlines()[0] == (
        "t.fx:2:3: error: cannot read included file 'nope.fxh': No such file or directory"
    )


def test_unterminated_conditional():
    assert error("#ifdef X\nfloat a;\n").splitlines()[0] == "t.fx:1:1: error: #if without #endif"


def test_unknown_directive():
    with pytest.raises(EffectError, match="unknown preprocessor directive '#frobnicate'"):
        parse("#frobnicate\n")


def test_line_numbers_survive_removed_directives():
    effect = parse("#define A 1\n\n#ifdef A\nfloat a;\n#endif\nfloat b;\n")
    assert [p.span.line for p in effect.parameters.values()] == [4, 6]
