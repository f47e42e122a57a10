"""Effect text -> AST: the lark grammar in fx.lark, a transformer to `ast` nodes, located syntax errors."""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping, Sequence
from pathlib import Path

from lark import Lark, Token, Transformer, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken, VisitError
from lark.lexer import PatternStr

from ...diagnostics import Diagnostics, EffectError, Source, Span
from ..preprocess import Preprocessed, preprocess
from . import ast

_GRAMMAR = Path(__file__).with_name("fx.lark")

# How expected terminals are named in messages.
_WORDS = {
    "NAME": "a name",
    "NUMBER": "a number",
    "TYPE": "a type",
    "STRING": "a string",
    "BOOL_LIT": "true/false",
    "TECHNIQUE": "'technique'",
    "PASS": "'pass'",
    "COMPILE": "'compile'",
    "NULL_KW": "'NULL'",
    "SAMPLER_STATE": "'sampler_state'",
    "TEXTURE_KW": "'texture'",
    "$END": "end of file",
}
_EXPRESSION_START = {"NAME", "NUMBER", "TYPE", "BOOL_LIT", "LPAR", "MINUS", "BANG", "PLUS"}

_INT = re.compile(r"(?:0[xX][0-9A-Fa-f]+|[0-9]+)[uUlL]?")
_FLOAT = re.compile(r"(?:[0-9]+\.[0-9]*|\.[0-9]+|[0-9]+)(?:[eE][+-]?[0-9]+)?[fFhHlL]?")


@functools.lru_cache(maxsize=1)
def _lark() -> Lark:
    return Lark(
        _GRAMMAR.read_text(encoding="utf-8"),
        parser="lalr",
        lexer="contextual",
        propagate_positions=False,
        maybe_placeholders=True,
        start=["start", "state_value"],
    )


# A state value name that starts with a digit (D3DVBF_1WEIGHTS ... 3WEIGHTS, 0WEIGHTS), which the lexer
# reads as a NUMBER token.
_DIGIT_WORD = re.compile(r"[0-9]+WEIGHTS", re.IGNORECASE)


def parse_number(text: str, span: Span) -> ast.Number:
    """Check a NUMBER token (the grammar takes anything number-like) and give its value."""
    if _INT.fullmatch(text):
        digits = text.rstrip("uUlL")
        value = int(digits, 16) if digits[:2].lower() == "0x" else int(digits, 10)
        return ast.Number(float(value), True, text, span)
    if _FLOAT.fullmatch(text):
        return ast.Number(float(text.rstrip("fFhHlL")), False, text, span)
    raise EffectError(f"invalid number '{text}'", span)


class _ToAst(Transformer):
    """Builds ast nodes bottom-up; positions come from tokens, mapped back through the preprocessor."""

    def __init__(self, pre: Preprocessed):
        super().__init__()
        self.pre = pre

    # ---- helpers
    def span(self, tok: Token) -> Span:
        return self.pre.span(tok.line, tok.column, max(1, len(tok.value)))

    def _nowhere(self) -> Span:
        """The span of an empty list or block, which has no token of its own."""
        return Span(self.pre.sources[0], 0, 0)

    @staticmethod
    def _drop_none(items):
        return [i for i in items if i is not None]

    # ---- top level
    def start(self, items):
        return ast.EffectFile([i for i in items if i is not None and not isinstance(i, Tree)])

    def empty(self, _items):
        return None

    def struct_def(self, items):
        kw, name, *fields = items
        return ast.StructDef(str(name), fields, self.span(name))

    def modifier(self, items):
        return str(items[0])

    def field(self, items):
        (type_name, _type_span), name, size, sem = items[-4:]
        return ast.Field(
            type_name, str(name), sem[0] if sem else None, self.span(name), sem[1] if sem else None, size
        )

    def array_dims(self, items):
        if len(items) > 1:
            raise EffectError("arrays of arrays are not supported (one dimension: float4 C[8])", items[1].span)
        return items[0]

    def template_type(self, items):
        kind, element, first, second = items
        base = str(element)
        if str(kind) not in ("matrix", "vector") or not base.isalpha():
            raise EffectError(f"'{kind}<...>' is not a type; write vector<float, N> or matrix<float, R, C>",
                              self.span(kind))
        dims = [parse_number(str(t), self.span(t)) for t in (first, second) if t is not None]
        if any(not d.is_int for d in dims) or len(dims) != (2 if str(kind) == "matrix" else 1):
            raise EffectError(f"'{kind}<...>' takes whole-number sizes: vector<float, N>, matrix<float, R, C>",
                              self.span(first))
        spelled = base + "x".join(str(int(d.value)) for d in dims)
        return (spelled, self.span(kind))

    def register_binding(self, items):
        _kw, first, second = items
        profile, reg = (str(first), second) if second is not None else (None, first)
        return ast.Binding("register", str(reg), self.span(reg), profile)

    def packoffset_binding(self, items):
        _kw, reg, comp = items
        return ast.Binding("packoffset", str(reg) + (f".{comp}" if comp is not None else ""), self.span(reg))

    @staticmethod
    def _split_bindings(items) -> tuple[tuple | None, list[ast.Binding]]:
        """The semantic (name, span) and the register/packoffset bindings among a declaration's items."""
        sems = [i for i in items if isinstance(i, tuple)]
        return (sems[-1] if sems else None), [i for i in items if isinstance(i, ast.Binding)]

    def storage(self, items):
        return str(items[0])

    def pqual(self, items):
        return str(items[0])

    def type_spec(self, items):
        return (str(items[0]), self.span(items[0]))

    def semantic(self, items):
        return (str(items[0]), self.span(items[0]))

    def decl_head(self, items):
        *storage, (type_name, type_span), name = items
        return (storage, type_name, type_span, name)

    def global_decl(self, items):
        (storage, type_name, type_span, name), size, *bindings, annotations, init = items
        sem, others = self._split_bindings(bindings)
        return ast.GlobalDecl(
            storage,
            type_name,
            str(name),
            sem[0] if sem else None,
            annotations or [],
            init,
            self.span(name),
            type_span,
            size,
            others,
        )

    def function_def(self, items):
        (storage, type_name, type_span, name), *rest = items
        body = rest[-1]
        sem = rest[-2]
        params = self._drop_none(rest[:-2])
        return ast.FunctionDef(
            storage,
            type_name,
            str(name),
            params,
            sem[0] if sem else None,
            body,
            self.span(name),
            sem[1] if sem else None,
        )

    def fparam(self, items):
        at = next(i for i, item in enumerate(items) if isinstance(item, tuple))
        quals, (type_name, _type_span), name, size = items[:at], items[at], items[at + 1], items[at + 2]
        sem, _others = self._split_bindings(items[at + 3 : -1])
        return ast.FuncParam(
            quals,
            type_name,
            str(name),
            sem[0] if sem else None,
            items[-1],
            self.span(name),
            sem[1] if sem else None,
            size,
        )

    def init_list(self, items):
        values = self._drop_none(items)
        return ast.InitList(values, values[0].span if values else self._nowhere())

    def sampler_block(self, items):
        kw, *states = items
        return ast.SamplerBlock(states, self.span(kw))

    def annotations(self, items):
        return list(items)

    def annotation(self, items):
        (type_name, _type_span), name, value = items
        if isinstance(value, ast.Number):
            value = (int(value.value) if value.is_int else value.value, value.span)
        elif isinstance(value, ast.InitList):
            value = (value, value.span)
        return ast.Annotation(type_name, str(name), value[0], self.span(name), value[1])

    def ann_string(self, items):
        return (_unquote(items[0]), self.span(items[0]))

    def ann_bool(self, items):
        return (str(items[0]).lower() == "true", self.span(items[0]))

    def ann_name(self, items):
        return (str(items[0]), self.span(items[0]))

    def signed_number(self, items):
        minus, tok = items
        num = parse_number(str(tok), self.span(tok))
        if minus is not None:
            num = ast.Number(-num.value, num.is_int, "-" + num.text, self.span(minus))
        return num

    # ---- techniques
    def technique(self, items):
        kw, name, annotations, *passes = items
        return ast.TechniqueDef(str(name) if name else None, annotations or [], passes, self.span(kw))

    def pass_def(self, items):
        kw, name, annotations, *states = items
        return ast.PassDef(str(name) if name else None, annotations or [], states, self.span(kw))

    def state_assign(self, items):
        name, index, value = items
        idx, idx_span = index if index else (None, None)
        return ast.StateAssign(str(name), idx, value, self.span(name), idx_span)

    def state_index(self, items):
        num = parse_number(str(items[0]), self.span(items[0]))
        if not num.is_int:
            raise EffectError(f"a state index must be a whole number, got '{num.text}'", num.span)
        return (int(num.value), num.span)

    def value_term(self, items):
        if len(items) == 1:
            return ast.Name(str(items[0]), self.span(items[0]))
        minus, tok = items
        if minus is None and _DIGIT_WORD.fullmatch(str(tok)):
            return ast.Name(str(tok), self.span(tok))  # a value name that starts with a digit: 2WEIGHTS
        return self.signed_number(items)

    def sv_terms(self, items):
        return ast.SVTerms(list(items), items[0].span)

    def sv_angle(self, items):
        return ast.SVParam(str(items[0]), self.span(items[0]))

    sv_paren = sv_angle

    def sv_null(self, items):
        return ast.SVNull(self.span(items[0]))

    def compile_expr(self, items):
        kw, profile, entry, *args = items
        return ast.SVCompile(
            str(profile),
            str(entry),
            self._drop_none(args),
            self.span(kw),
            self.span(profile),
            self.span(entry),
        )

    def sv_element(self, items):
        name, index = items
        return ast.SVElement(str(name), index, self.span(name))

    def asm_block(self, items):
        tok = items[0]
        text = str(tok)
        brace = text.index("{")
        before = text[: brace + 1]
        line = tok.line + before.count("\n")
        col = (len(before) - before.rfind("\n")) if "\n" in before else tok.column + len(before)
        return ast.AsmBlock(text[brace + 1 : -1], self.pre.span(tok.line, tok.column, 3),
                            self.pre.span(line, col, 1))

    def sv_sampler(self, items):
        return ast.SVSampler(items[0], items[0].span)

    def sv_list(self, items):
        values = self._drop_none(items)
        return ast.SVList(values, values[0].span if values else self._nowhere())

    def sv_construct(self, items):
        type_tok, *args = items
        return ast.SVConstruct(str(type_tok), self._drop_none(args), self.span(type_tok))

    # ---- statements
    def block(self, items):
        stmts = [s for s in items if s is not None]
        return ast.Block(stmts, stmts[0].span if stmts else self._nowhere())

    def empty_stmt(self, _items):
        return None

    def local_storage(self, items):
        return str(items[0])

    def decl_stmt(self, items):
        storage = [i for i in items if type(i) is str]
        type_name, type_span = next(i for i in items if isinstance(i, tuple))
        decls = [i for i in items if isinstance(i, ast.Declarator)]
        return ast.DeclStmt(type_name, type_span, decls, type_span, const="const" in storage)

    def declarator(self, items):
        name, size, sem, init = items
        return ast.Declarator(str(name), init, self.span(name), sem[0] if sem else None, size)

    def assign_stmt(self, items):
        target, op, value = items
        return ast.AssignStmt(target, op, value, target.span)

    def assign_op(self, items):
        return str(items[0])

    def expr_stmt(self, items):
        return ast.ExprStmt(items[0], items[0].span)

    def if_stmt(self, items):
        kw, cond, then_body, *rest = items
        else_body = rest[1] if len(rest) == 2 else None
        return ast.IfStmt(
            cond,
            _as_stmt(then_body, self.span(kw)),
            _as_stmt(else_body, self.span(kw)) if else_body is not None else None,
            self.span(kw),
        )

    def return_stmt(self, items):
        kw, value = items
        return ast.ReturnStmt(value, self.span(kw))

    def for_stmt(self, items):
        kw, init, cond, step, body = items
        return ast.ForStmt(init, cond, step, _as_stmt(body, self.span(kw)), self.span(kw))

    for_decl = decl_stmt

    for_assign = assign_stmt

    def incdec(self, items):
        first, second = items
        tok, target = (second, first) if isinstance(second, Token) else (first, second)
        one = ast.Number(1.0, True, "1", self.span(tok))
        return ast.AssignStmt(target, "+=" if tok.value == "++" else "-=", one, target.span)

    def incdec_stmt(self, items):
        return items[0]

    def discard_stmt(self, items):
        return ast.DiscardStmt(self.span(items[0]))

    def while_stmt(self, items):
        kw, cond, body = items
        return ast.WhileStmt(cond, _as_stmt(body, self.span(kw)), self.span(kw))

    def do_stmt(self, items):
        kw, body, _while, cond = items
        return ast.DoStmt(_as_stmt(body, self.span(kw)), cond, self.span(kw))

    def break_stmt(self, items):
        return ast.BreakStmt(self.span(items[0]))

    def continue_stmt(self, items):
        return ast.ContinueStmt(self.span(items[0]))

    def switch_stmt(self, items):
        kw, selector, *groups = items
        return ast.SwitchStmt(selector, groups, self.span(kw))

    def switch_group(self, items):
        labels = [i for i in items if isinstance(i, tuple)]
        stmts = [i for i in items if i is not None and not isinstance(i, tuple)]
        return ast.SwitchGroup([value for value, _span in labels], stmts, labels[0][1])

    def case_label(self, items):
        kw, *value = items
        return (value[0] if value else None, self.span(kw))

    def attribute(self, items):
        return None

    def attributed(self, items):
        return items[1]

    # ---- expressions
    def ternary(self, items):
        cond, _q, a, b = items
        return ast.TernaryExpr(cond, a, b, cond.span)

    def binary_chain(self, items):
        result = items[0]
        for i in range(1, len(items), 2):
            op = items[i]
            result = ast.BinaryExpr(str(op), result, items[i + 1], self.span(op))
        return result

    def eq_op(self, items):
        return items[0]

    rel_op = add_op = mul_op = eq_op

    def unary_op(self, items):
        op, operand = items
        return ast.UnaryExpr(str(op), operand, self.span(op))

    def unary_plus(self, items):
        return items[1]

    def cast(self, items):
        type_tok, operand = items
        span = self.span(type_tok)
        return ast.CastExpr(
            str(type_tok), operand, Span(span.source, span.line, max(1, span.col - 1), span.length + 2)
        )

    def struct_cast(self, items):
        inner, num_tok = items
        num = parse_number(str(num_tok), self.span(num_tok))
        if not isinstance(inner, ast.Name) or num.value != 0:
            raise EffectError("expected an operator before this number", num.span)
        return ast.CastExpr(inner.name, num, inner.span)

    def member(self, items):
        base, name = items
        return ast.Member(base, str(name), base.span, self.span(name))

    def index(self, items):
        base, idx = items
        return ast.IndexExpr(base, idx, base.span)

    def name(self, items):
        return ast.Name(str(items[0]), self.span(items[0]))

    def number(self, items):
        return parse_number(str(items[0]), self.span(items[0]))

    def bool_lit(self, items):
        return ast.BoolLit(str(items[0]).lower() == "true", self.span(items[0]))

    def string_lit(self, items):
        return ast.StringLit(_unquote(items[0]), self.span(items[0]))

    def call(self, items):
        name, *args = items
        return ast.CallExpr(str(name), self._drop_none(args), self.span(name))

    def construct(self, items):
        type_tok, *args = items
        return ast.ConstructExpr(str(type_tok), self._drop_none(args), self.span(type_tok))


def _as_stmt(stmt, span: Span) -> ast.Stmt:
    return stmt if stmt is not None else ast.Block([], span)


def _unquote(tok: Token) -> str:
    body = str(tok)[1:-1]
    return re.sub(r"\\(.)", lambda m: {"n": "\n", "t": "\t"}.get(m.group(1), m.group(1)), body)


# ---------------------------------------------------------------- errors


def _describe_terminal(name: str) -> str:
    if name in _WORDS:
        return _WORDS[name]
    try:
        pattern = _lark().get_terminal(name).pattern
    except KeyError:
        return name.lower()
    if isinstance(pattern, PatternStr):
        return f"'{pattern.value}'"
    return name.lower()


def _describe_expected(expected: set[str]) -> str:
    names = set(expected)
    words = []
    if len(names & _EXPRESSION_START) >= 4:
        names -= _EXPRESSION_START
        words.append("an expression")
    words += sorted({_describe_terminal(n) for n in names})
    if len(words) > 8:
        words = words[:8] + ["..."]
    if len(words) == 1:
        return words[0]
    return ", ".join(words[:-1]) + " or " + words[-1]


def _describe_token(tok: Token) -> str:
    if tok.type == "$END":
        return "end of file"
    return f"'{tok.value}'"


def _unterminated_comment(pre: Preprocessed, line: int, col: int) -> EffectError:
    return EffectError("unterminated comment: '/*' has no matching '*/'", pre.span(line, col, 2))


def _syntax_error(exc: UnexpectedInput, pre: Preprocessed, prev: Token | None, open_braces: list[Token]) -> EffectError:
    text = pre.text
    if isinstance(exc, UnexpectedCharacters):
        span = pre.span(exc.line, exc.column)
        rest = text[exc.pos_in_stream : exc.pos_in_stream + 2]
        if rest == "/*":
            return _unterminated_comment(pre, exc.line, exc.column)
        if rest[:1] == '"':
            return EffectError("unterminated string", span)
        return EffectError(f"unexpected character '{rest[:1]}'", span)
    assert isinstance(exc, UnexpectedToken)
    tok = exc.token
    expected = set(exc.expected)
    if tok.type == "$END":
        if "RBRACE" in expected and open_braces:
            brace = open_braces[-1]
            return EffectError("'{' is never closed: the file ends first", pre.span(brace.line, brace.column))
        at = prev if prev is not None else tok
        end = pre.span(at.end_line or at.line, (at.end_column or at.column))
        return EffectError(f"unexpected end of file; expected {_describe_expected(expected)}", end)
    span = pre.span(tok.line, tok.column, max(1, len(tok.value)))
    if text[tok.start_pos : tok.start_pos + 2] == "/*":
        return _unterminated_comment(pre, tok.line, tok.column)
    if (
        "SEMICOLON" in expected
        and prev is not None
        and prev.value not in (";", "{", "}")
        and (tok.line != prev.end_line or len(expected) <= 3)
    ):
        after = pre.span(prev.end_line, prev.end_column)
        return EffectError(f"expected ';' after '{prev.value}'", after)
    return EffectError(f"unexpected {_describe_token(tok)}; expected {_describe_expected(expected)}", span)


# HLSL keywords of constructs ffpipe does not lower; named so the error says so instead of a parse error.
UNSUPPORTED_KEYWORDS = {
    "asm": "an asm block is a shader: it stands only where a shader value does (VertexShader = asm { ... };)",
}


def _parse(pre: Preprocessed, start: str):
    """Run the parser over preprocessed text, turning lark's exceptions into located EffectErrors."""
    interactive = _lark().parse_interactive(pre.text, start=start)
    prev: Token | None = None
    current: Token | None = None
    open_braces: list[Token] = []
    try:
        for tok in interactive.iter_parse():
            prev, current = current, tok
            if tok.type == "NAME" and tok.value in UNSUPPORTED_KEYWORDS:
                raise EffectError(f"'{tok.value}': {UNSUPPORTED_KEYWORDS[tok.value]}",
                                  pre.span(tok.line, tok.column, len(tok.value)))
            if tok.type == "LBRACE":
                open_braces.append(tok)
            elif tok.type == "RBRACE" and open_braces:
                open_braces.pop()
        prev = current
        tree = interactive.feed_eof()
    except UnexpectedInput as exc:
        before = current  # the last token read before the error
        if isinstance(exc, UnexpectedToken) and exc.token is current:
            # The parser rejected `current` itself: it was never taken, so neither is a brace it opened.
            if current is not None and current.type == "LBRACE" and open_braces:
                open_braces.pop()
            before = prev
        raise _syntax_error(exc, pre, before, open_braces) from None
    try:
        return _ToAst(pre).transform(tree)
    except VisitError as exc:
        if isinstance(exc.orig_exc, EffectError):
            raise exc.orig_exc from None
        raise


def parse_source(source: Source, defines: Mapping[str, str] | None = None, display: Source | None = None, *,
                 include_dirs: Sequence[str | Path] = (), diagnostics: Diagnostics | None = None) -> ast.EffectFile:
    """Preprocess and parse one effect file into its AST; syntax errors are located EffectErrors.

    With `display`, positions in `source` itself are reported against `display` (the YAML front end parses
    text laid out line for line like the YAML file it came from).
    """
    return _parse(preprocess(source, defines, include_dirs, diagnostics, display), "start")


def parse_state_value(text: str, display: Source, line: int, col: int) -> ast.StateValueExpr:
    """Parse one state value written at `line`:`col` of `display` (a YAML scalar)."""
    laid_out = "\n" * (line - 1) + " " * (col - 1) + text + "\n"
    pre = Preprocessed(laid_out, [(display, n) for n in range(1, laid_out.count("\n") + 1)], [display])
    return _parse(pre, "state_value")
