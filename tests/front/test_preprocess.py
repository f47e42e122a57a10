"""The preprocessor's directives and macro operators, each against output written out by hand.

`lines` gives the text the parser reads, one string per source line (a directive leaves an empty line, so line
numbers stay those of the file), with trailing blanks dropped.
"""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import Diagnostics, EffectError, Source
from ffpipe.front.preprocess import preprocess

from .conftest import error, parse


def lines(text: str, **options) -> list[str]:
    return [line.rstrip() for line in preprocess(Source("t.fx", text), **options).text.split("\n")[:-1]]


def failure(text: str, **options) -> str:
    with pytest.raises(EffectError) as info:
        preprocess(Source("t.fx", text), **options)
    return info.value.render()


def test_object_macro_substitutes_whole_words_outside_strings():
    assert lines('#define N 4\nfloat a = N; float NN = 1; string s = "N";\n') == [
        "", 'float a = 4; float NN = 1; string s = "N";']


def test_function_macro_takes_arguments_with_nested_parentheses_and_commas():
    text = "#define ADD(a, b) (a + b)\nfloat x = ADD((1, 2), y) * ADD(f(1, 2), 3);\n"
    assert lines(text) == ["", "float x = ((1, 2) + y) * (f(1, 2) + 3);"]


def test_function_macro_name_without_parentheses_is_left_alone():
    assert lines("#define F(x) x\nfloat F = 1;\n") == ["", "float F = 1;"]


def test_stringizing_escapes_quotes_and_collapses_whitespace():
    # #x spells the argument: the runs of blanks become one space, '"' and '\' inside a string are escaped.
    text = '#define S(x) #x\nstring s = S(  a   +  "q\\n"  );\n'
    assert lines(text) == ["", 'string s = "a + \\"q\\\\n\\"";']


def test_pasting_joins_tokens_and_an_argument_pasted_is_not_expanded_first():
    text = ("#define CAT(a, b) a ## b\n#define Op Arg\n"
            "CAT(Color, Op)[0] = Modulate; CAT(x, 1) = 2;\n")
    # 'Op' is pasted before expansion: ColorOp, which names no macro; x ## 1 is x1.
    assert lines(text) == ["", "", "ColorOp[0] = Modulate; x1 = 2;"]


def test_pasting_that_gives_no_single_token_is_an_error():
    text = "#define CAT(a, b) a ## b\nfloat x = CAT(+, /);\n"
    assert failure(text) == (
        "t.fx:2:11: error: pasting '+' and '/' does not give a valid token\n"
        "    float x = CAT(+, /);\n"
        "              ^~~~~~~~~\n"
        "note: in expansion of macro 'CAT', defined at t.fx:1")


def test_variadic_macro():
    text = "#define CALL(f, ...) f(__VA_ARGS__)\nfloat a = CALL(max, 1, 2); float b = CALL(g);\n"
    assert lines(text) == ["", "float a = max(1, 2); float b = g();"]


def test_multi_line_macro_with_continuations_keeps_the_line_numbers():
    text = ("#define STAGE(s, op) \\\n    ColorOp[s] = op; \\\n    AlphaOp[s] = op;\n"
            "STAGE(0, Add)\nfloat after;\n")
    assert lines(text) == ["", "", "", "ColorOp[0] = Add; AlphaOp[0] = Add;", "float after;"]


def test_a_call_may_span_lines_and_text_after_it_keeps_its_line_and_column():
    text = "#define PAIR(a, b) a b\nPAIR(float,\n     x); float y;\n"
    # The expansion stands where the call starts; ';' and 'float y;' stay at line 3, columns 8 and 10.
    assert lines(text) == ["", "float x", "       ; float y;"]


def test_undef():
    assert lines("#define A 1\nA\n#undef A\nA\n") == ["", "1", "", "A"]


def test_a_macro_is_not_expanded_inside_itself():
    text = "#define foo foo + 1\n#define a b\n#define b a\nfoo; a; b;\n"
    assert lines(text) == ["", "", "", "foo + 1; a; b;"]


def test_the_c_standard_rescanning_example():
    # The example of C99 6.10.3.5 paragraph 5 with its stated result (compared without whitespace).
    text = (
        "#define x 3\n#define f(a) f(x * (a))\n#undef x\n#define x 2\n#define g f\n#define z z[0]\n"
        "#define h g(~\n#define m(a) a(w)\n#define w 0,1\n#define t(a) a\n#define p() int\n"
        "#define q(x) x\n#define r(x,y) x ## y\n#define str(x) # x\n"
        "f(y+1) + f(f(z)) % t(t(g)(0) + t)(1);\n"
        "g(x+(3,4)-w) | h 5) & m\n(f)^m(m);\n"
        "p() i[q()] = { q(1), r(2,3), r(4,), r(,5), r(,) };\n"
        "char c[2][6] = { str(hello), str() };\n"
    )
    got = "".join("".join(lines(text)).split())
    expected = ("f(2 * (y+1)) + f(2 * (f(2 * (z[0])))) % f(2 * (0)) + t(1);"
                "f(2 * (2+(3,4)-0,1)) | f(2 * (~ 5)) & f(2 * (0,1))^m(0,1);"
                'int i[] = { 1, 23, 4, 5, };'
                'char c[2][6] = { "hello", "" };')
    assert got == "".join(expected.split())


def test_conditionals_choose_branches_and_skip_nested_groups():
    text = ("#define A\n#ifdef A\na1\n#else\na2\n#endif\n#ifndef A\nb1\n#elif 1\nb2\n#else\nb3\n#endif\n"
            "#if 0\n#if 1\nc1\n#else\nc2\n#endif\n#elif defined(A)\nc3\n#endif\n")
    assert [t for t in lines(text) if t] == ["a1", "b2", "c3"]


def test_a_skipped_group_ignores_unknown_directives_and_bad_expressions():
    assert [t for t in lines("#if 0\n#frobnicate\n#if 1 +\n#endif\n#error no\n#else\nkept\n#endif\n") if t] == [
        "kept"]


def test_directive_inside_a_block_comment_is_ignored():
    effect = parse("/*\n#define X 1\n*/\nfloat X;\n")
    assert list(effect.parameters) == ["X"]


def test_comments_become_blanks_and_columns_stay():
    assert lines("float /* a */ x; // tail\nfloat y;\n") == ["float         x;", "float y;"]


def test_columns_after_an_expansion_of_another_length_are_those_of_the_file():
    text = "#define LONG 1.0 + 2.0 + 3.0\nfloat a = LONG; float b = 1.2.3;\n"
    # 'float b' starts at column 17 in the file and '1.2.3' at column 27, whatever LONG became.
    assert error(text) == ("t.fx:2:27: error: invalid number '1.2.3'\n"
                           "    float a = LONG; float b = 1.2.3;\n"
                           "                              ^~~~~")


def test_error_directive_is_located():
    assert failure("float a;\n  #error FOO must be set\n") == (
        "t.fx:2:3: error: #error FOO must be set\n      #error FOO must be set\n      ^~~~~~")


def test_warning_directive_warns():
    diag = Diagnostics()
    lines("#warning old path\n", diagnostics=diag)
    assert diag.warnings == ["t.fx:1:1: warning: #warning old path\n    #warning old path\n    ^~~~~~~~"]


def test_pragma_is_ignored():
    assert lines('#pragma warning(disable: 3571)\n#pragma pack_matrix(row_major)\nfloat a;\n') == [
        "", "", "float a;"]


def test_line_directive_renumbers_the_lines_that_follow():
    text = '#line 100 "orig.fx"\nfloat a = 1.2.3;\n'
    assert error(text) == "orig.fx:100:11: error: invalid number '1.2.3'\n    float a = 1.2.3;\n              ^~~~~"


def test_line_without_a_file_keeps_the_name():
    assert error("#line 7\n\nfloat a = 1.2.3;\n").splitlines()[0] == "t.fx:8:11: error: invalid number '1.2.3'"


def test_command_line_defines_object_and_function_like():
    assert lines("float a = N * SQ(b);\n", defines={"N": "4", "SQ(x)": "((x) * (x))"}) == [
        "float a = 4 * ((b) * (b));"]


def test_a_command_line_define_is_overridden_quietly_by_none_but_redefinition_warns():
    diag = Diagnostics()
    assert lines("#define N 5\nN\n", defines={"N": "4"}, diagnostics=diag) == ["", "5"]
    assert diag.warnings == ["t.fx:1:9: warning: macro 'N' redefined\n    #define N 5\n            ^\n"
                             "note: the previous definition is at <command line>"]


def test_identical_redefinition_is_allowed():
    diag = Diagnostics()
    lines("#define N (1 + 2)\n#define N (1 + 2)\n", diagnostics=diag)
    assert diag.warnings == []


def test_line_macro():
    assert lines("#define HERE __LINE__\nint a = __LINE__;\nint b = HERE;\n") == ["", "int a = 2;", "int b = 3;"]


def test_wrong_argument_count_is_located_at_the_call():
    assert failure("#define F(a, b) a\nfloat x = F(1);\n") == (
        "t.fx:2:11: error: macro 'F' takes 2 arguments, but 1 was given\n"
        "    float x = F(1);\n"
        "              ^~~~\n"
        "note: 'F' is defined at t.fx:1")


def test_unterminated_call():
    assert failure("#define F(a) a\nfloat x = F(1;\n#define G\n").splitlines()[0] == (
        "t.fx:2:11: error: unterminated argument list of macro 'F': no ')' before the end of the line or file")


def test_macro_bomb_is_a_located_error_not_a_hang():
    # Each level doubles: L20 would be 2**20 = 1048576 tokens, over the limit of 100000.
    text = "#define L0 x x\n" + "".join(f"#define L{k} L{k - 1} L{k - 1}\n" for k in range(1, 21)) + "L20\n"
    message = failure(text)
    assert message == ("t.fx:22:1: error: macro expansion too large: this use of 'L20' gives more than 100000 "
                       "tokens\n    L20\n    ^~~")


def test_many_large_expansions_stop_at_the_total_limit(monkeypatch):
    from ffpipe.front.preprocess import macros

    monkeypatch.setattr(macros, "MAX_TOTAL_TOKENS", 10_000)
    # One use of L10 makes 2 * (2**11 - 1) = 4094 tokens on the way (each of the 2047 expansions gives 2),
    # under the limit per use; the third use brings the total to 12282, over 10000.
    text = "#define L0 x x\n" + "".join(f"#define L{k} L{k - 1} L{k - 1}\n" for k in range(1, 11)) + "L10\n" * 5
    assert failure(text).splitlines()[0] == (
        "t.fx:14:1: error: macro expansions too large: together they give more than 10000 tokens")


def test_bad_definitions():
    assert failure("#define\n").splitlines()[0] == "t.fx:1:1: error: #define needs a macro name"
    assert failure("#define defined 1\n").splitlines()[0] == (
        "t.fx:1:9: error: 'defined' cannot be used as a macro name")
    assert failure("#define F(a, a) a\n").splitlines()[0] == (
        "t.fx:1:14: error: expected a parameter name in the definition of macro 'F', got 'a'")
    assert failure("#define F(a) # b\n").splitlines()[0] == (
        "t.fx:1:14: error: '#' is not followed by a macro parameter")
    assert failure("#define F(a) ## a\n").splitlines()[0] == (
        "t.fx:1:14: error: '##' cannot be at either end of a macro")


def test_conditional_structure_errors():
    assert failure("#ifdef X\nfloat a;\n").splitlines()[0] == "t.fx:1:1: error: #if without #endif"
    assert failure("#endif\n").splitlines()[0] == "t.fx:1:1: error: #endif without #if"
    assert failure("#else\n").splitlines()[0] == "t.fx:1:1: error: #else without #if"
    assert failure("#if 1\n#else\n#elif 1\n#endif\n") == (
        "t.fx:3:1: error: #elif after #else\n    #elif 1\n    ^~~~~\nnote: the #if is at t.fx:1")
    assert failure("#ifdef\n#endif\n").splitlines()[0] == "t.fx:1:1: error: #ifdef needs a macro name"


def test_unknown_directive():
    assert failure("#frobnicate\n").splitlines()[0] == "t.fx:1:1: error: unknown preprocessor directive '#frobnicate'"


def test_line_numbers_survive_removed_directives():
    effect = parse("#define A 1\n\n#ifdef A\nfloat a;\n#endif\nfloat b;\n")
    assert [p.span.line for p in effect.parameters.values()] == [4, 6]


def test_expanded_text_has_line_markers_where_the_file_changes(tmp_path):
    (tmp_path / "inc.fxh").write_text("float fromInclude;\n")
    main = tmp_path / "main.fx"
    main.write_text('#define N 2\n#include "inc.fxh"\nfloat a = N;\n\n\n\n\n\n\n\n\n\n\nfloat far;\n')
    pre = preprocess(Source(str(main), main.read_text()))
    assert pre.expanded_text() == (
        f'#line 1 "{tmp_path / "inc.fxh"}"\nfloat fromInclude;\n'
        f'#line 3 "{main}"\nfloat a = 2;\n'
        f'#line 14 "{main}"\nfloat far;\n')  # 10 blank lines: more than 8, so a marker
