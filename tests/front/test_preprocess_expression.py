"""`#if` expressions: each value below is worked by hand with C's precedence and 64-bit integer rules."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import EffectError, Source, Span
from ffpipe.front.preprocess.directives import Preprocessor
from ffpipe.front.preprocess.expression import evaluate
from ffpipe.front.preprocess.lexer import lex_file


def value(expression: str, defines: dict[str, str] | None = None) -> int:
    pre = Preprocessor(defines)
    source = Source("t.fx", f"#if {expression}\n")
    tokens = lex_file(source)[0][0].tokens[2:]
    return evaluate(tokens, pre.expander, Span(source, 1, 1, 3))


@pytest.mark.parametrize("expression, expected", [
    ("1 + 2 * 3", 7),  # * binds tighter: 1 + 6
    ("(1 + 2) * 3", 9),
    ("2 - 3 - 4", -5),  # left to right: (2 - 3) - 4
    ("10 / 3", 3),
    ("-7 / 2", -3),  # C truncates toward zero
    ("-7 % 2", -1),  # and -7 = 2 * -3 + -1
    ("1 << 4 | 1", 17),  # << before |: 16 | 1
    ("0x10 + 010", 24),  # hex 16 plus octal 8
    ("100u + 2L", 102),  # suffixes are accepted
    ("~0", -1),
    ("!5", 0),
    ("!0", 1),
    ("-2 >= -3", 1),
    ("3 > 2 == 1", 1),  # (3 > 2) == 1
    ("5 & 3", 1),  # 101 & 011
    ("5 ^ 3", 6),  # 101 ^ 011 = 110
    ("5 | 3", 7),
    ("1 ? 2 : 3", 2),
    ("0 ? 2 : 0 ? 4 : 5", 5),  # ?: groups to the right: 0 ? 2 : (0 ? 4 : 5)
    ("1 && 2", 1),
    ("1 && 0 || 1", 1),  # && before ||: (1 && 0) || 1
    ("0 && 1 / 0", 0),  # the right side is not evaluated
    ("1 || 1 % 0", 1),
    ("1 ? 7 : 1 / 0", 7),
    ("NOT_DEFINED", 0),  # a name that is not a macro is 0
    ("NOT_DEFINED + 1", 1),
    ("9223372036854775807 + 1", -9223372036854775808),  # wraps as a 64-bit signed integer
])
def test_values(expression, expected):
    assert value(expression) == expected


def test_defined_in_both_spellings_is_read_before_expansion():
    defines = {"A": "", "B": "0"}
    # defined(A) = 1 even though A is empty; defined B = 1 although B is 0; defined C = 0.
    assert value("defined(A) + defined B + defined C", defines) == 2
    assert value("defined ( A ) && !defined(C)", defines) == 1


def test_macros_are_expanded_function_like_too():
    assert value("VERSION >= 0x200", {"VERSION": "0x300"}) == 1  # 768 >= 512
    assert value("MAX(2, 7) * 2", {"MAX(a,b)": "((a) > (b) ? (a) : (b))"}) == 14


@pytest.mark.parametrize("expression, message", [
    ("1 / 0", "t.fx:1:7: error: division by zero in #if ('/' by 0)"),
    ("(1 + 2", "t.fx:1:5: error: expected ')' in #if expression, got the end of the line"),
    ("1.5", "t.fx:1:5: error: #if needs integer constants; '1.5' is not one"),
    ("1 2", "t.fx:1:7: error: unexpected '2' after the #if expression"),
    ("1 +", "t.fx:1:7: error: #if expression ends too early; expected a value"),
    ("09", "t.fx:1:5: error: invalid octal number '09' in #if"),
    ("1 << 64", "t.fx:1:7: error: shift count 64 is outside 0..63 in #if"),
    ("defined", "t.fx:1:5: error: 'defined' needs a macro name"),
    ("* 2", "t.fx:1:5: error: expected a value in #if expression, got '*'"),
])
def test_errors_are_located(expression, message):
    with pytest.raises(EffectError) as info:
        value(expression)
    assert info.value.render().splitlines()[0] == message


def test_an_empty_expression():
    with pytest.raises(EffectError) as info:
        value("", )
    assert info.value.render().splitlines()[0] == "t.fx:1:1: error: #if needs an expression"


@pytest.mark.parametrize("expression", ["(" * 5000 + "1" + ")" * 5000, "- " * 5000 + "1",
                                        "1 ? " * 5000 + "1" + " : 1" * 5000])
def test_deep_nesting_is_an_error_not_a_crash(expression):
    with pytest.raises(EffectError, match="#if expression nested more than 200 deep"):
        value(expression)


def test_nesting_within_the_limit_is_fine():
    # 150 parentheses around 2, times 3 negated 151 times (an odd count): 2 * -3.
    assert value("(" * 150 + "2" + ")" * 150 + " * " + "- " * 151 + "3") == -6
