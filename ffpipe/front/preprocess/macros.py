"""Macro definitions and their expansion, as C does it: `#` stringizing, `##` pasting, `__VA_ARGS__`,
arguments expanded before substitution, and hide sets, so that a macro is never expanded inside itself.

Every token an expansion produces records the outermost use it came from and the chain of macros it went
through, so that a message about it points at the use with "in expansion of macro ..." notes. One use may
produce at most `MAX_EXPANSION_TOKENS` tokens, and all uses together `MAX_TOTAL_TOKENS`: a macro bomb is a
located error, not a hang.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from ...diagnostics import EffectError, Span
from .lexer import Token, single_token_kind, spell

MAX_EXPANSION_TOKENS = 100_000
MAX_TOTAL_TOKENS = 1_000_000
MAX_ARGUMENT_NESTING = 200
VA_ARGS = "__VA_ARGS__"


@dataclass
class Macro:
    name: str
    params: list[str] | None  # None: object-like
    variadic: bool
    body: list[Token]
    where: Span  # the name in the #define (or the command line)
    note: str = field(init=False, repr=False)  # what a message about its expansion adds

    def __post_init__(self) -> None:
        self.note = f"in expansion of macro '{self.name}', defined at {self.defined_at}"

    @property
    def defined_at(self) -> str:
        return f"{self.where.path}:{self.where.line}" if self.where.line > 0 else self.where.path

    def same_as(self, other: Macro) -> bool:
        """C's rule for an allowed redefinition: same parameters, same body tokens and spacing."""
        def spelling(m: Macro):
            return [(t.text, t.space and i > 0) for i, t in enumerate(m.body)]
        return (self.params, self.variadic) == (other.params, other.variadic) and spelling(self) == spelling(other)


def parse_define(tokens: list[Token], directive: Span) -> Macro:
    """The macro of a `#define` whose tokens after the word `define` are `tokens`."""
    if not tokens or tokens[0].kind != "id":
        raise EffectError("#define needs a macro name", tokens[0].span() if tokens else directive)
    name = tokens[0]
    if name.text == "defined":
        raise EffectError("'defined' cannot be used as a macro name", name.span())
    params: list[str] | None = None
    variadic = False
    rest = tokens[1:]
    if rest and rest[0].text == "(" and not rest[0].space:
        params, i = [], 1
        while True:
            if i >= len(rest):
                raise EffectError(f"missing ')' in the parameter list of macro '{name.text}'", name.span())
            tok = rest[i]
            if tok.text == ")" and not params and not variadic:
                break
            if tok.text == "...":
                variadic = True
                params.append(VA_ARGS)
            elif tok.kind == "id" and tok.text not in params and tok.text != VA_ARGS:
                params.append(tok.text)
            else:
                raise EffectError(f"expected a parameter name in the definition of macro '{name.text}', got "
                                  f"'{tok.text}'", tok.span())
            i += 1
            after = rest[i] if i < len(rest) else None
            if after is not None and after.text == ")":
                break
            if after is None or after.text != "," or variadic:
                raise EffectError(f"expected ',' or ')' in the parameter list of macro '{name.text}'",
                                  (after or tok).span())
            i += 1
        rest = rest[i + 1:]
    body = rest
    if body and (body[0].text == "##" or body[-1].text == "##"):
        raise EffectError("'##' cannot be at either end of a macro", (body[0] if body[0].text == "##"
                                                                         else body[-1]).span())
    if params is not None:
        for i, tok in enumerate(body):
            if tok.text == "#" and (i + 1 >= len(body) or body[i + 1].text not in params):
                raise EffectError("'#' is not followed by a macro parameter", tok.span())
    return Macro(name.text, params, variadic, body, name.span())


class Expander:
    """Expands macros in token lists; `macros` is shared with the directives that define them."""

    def __init__(self, macros: dict[str, Macro]):
        self.macros = macros
        self._produced = 0
        self._total = 0  # tokens produced by every expansion so far
        self._nesting = 0
        self._use = ""  # the outermost macro being expanded, for the size limit's message

    def expand(self, tokens: list[Token], more: Callable[[], list[Token] | None] | None = None) -> list[Token]:
        """`tokens` with every macro expanded; `more` fetches the next line when a call's arguments go on."""
        self._produced = 0
        return self._expand(tokens, more)

    def _expand(self, tokens: list[Token], more: Callable[[], list[Token] | None] | None) -> list[Token]:
        out: list[Token] = []
        stack = tokens[::-1]
        while stack:
            tok = stack.pop()
            macro = self.macros.get(tok.text) if tok.kind == "id" else None
            if macro is None or tok.text in tok.hide:
                if tok.text == "__LINE__" and tok.kind == "id" and macro is None:
                    where = tok.site or tok.span()
                    out.append(tok.copy(kind="num", text=str(where.line), site=where, from_body=True))
                    continue
                out.append(tok)
                continue
            if tok.site is None:
                self._use = macro.name
            if macro.params is None:
                result = self._substitute(macro, tok, [], tok.hide | {macro.name}, None)
            else:
                if not stack and more is not None:
                    stack.extend(reversed(more() or []))
                if not stack or stack[-1].text != "(":
                    out.append(tok)  # a function-like macro's name without arguments is just a name
                    continue
                args, rparen = self._arguments(macro, tok, stack, more)
                result = self._substitute(macro, tok, args, (tok.hide & rparen.hide) | {macro.name}, rparen)
            self._produced += len(result)
            self._total += len(result)
            if self._total > MAX_TOTAL_TOKENS:
                raise EffectError(f"macro expansions too large: together they give more than {MAX_TOTAL_TOKENS} "
                                  "tokens", _site(tok, None))
            if self._produced > MAX_EXPANSION_TOKENS:
                raise EffectError(f"macro expansion too large: this use of '{self._use}' gives more than "
                                  f"{MAX_EXPANSION_TOKENS} tokens", _site(tok, None))
            stack.extend(reversed(result))
        return out

    def _arguments(self, macro: Macro, name: Token, stack: list[Token],
                   more: Callable[[], list[Token] | None] | None) -> tuple[list[list[Token]], Token]:
        """Take `( a, b, ... )` off `stack`: the arguments' tokens and the closing parenthesis."""
        assert macro.params is not None
        args: list[list[Token]] = [[]]
        depth = 0
        while True:
            if not stack:
                fetched = more() if more is not None else None
                if not fetched:
                    raise EffectError(f"unterminated argument list of macro '{macro.name}': no ')' before the "
                                      "end of the line or file", _site(name, None))
                stack.extend(reversed(fetched))
                continue
            tok = stack.pop()
            if tok.text == "(":
                depth += 1
                if depth == 1:
                    continue
            elif tok.text == ")":
                depth -= 1
                if depth == 0:
                    break
            elif tok.text == "," and depth == 1 and not (macro.variadic and len(args) == len(macro.params)):
                args.append([])
                continue
            args[-1].append(tok)
        wanted = len(macro.params)
        if wanted == 0 and args == [[]]:
            args = []
        elif macro.variadic and len(args) == wanted - 1:
            args.append([])
        if len(args) != wanted:
            count = f"{wanted} argument{'s' if wanted != 1 else ''}"
            raise EffectError(f"macro '{macro.name}' takes {count}, but {len(args)} "
                              f"{'was' if len(args) == 1 else 'were'} given", _site(name, tok),
                              [f"'{macro.name}' is defined at {macro.defined_at}"])
        return args, tok

    def _substitute(self, macro: Macro, name: Token, args: list[list[Token]], hide: frozenset[str],
                    rparen: Token | None) -> list[Token]:
        """The body of `macro` with its parameters replaced (C's "subst"), every token marked as expanded."""
        site = _site(name, rparen)
        notes = (macro.note, *name.notes)
        params = macro.params or []

        def mark(tok: Token, from_body: bool, space: bool | None = None) -> Token:
            return tok.copy(hide=tok.hide | hide, notes=(macro.note, *tok.notes) if not from_body else notes,
                            site=site, from_body=from_body or tok.from_body,
                            space=tok.space if space is None else space)

        expanded: dict[int, list[Token]] = {}
        body = macro.body
        out: list[Token] = []
        i = 0
        while i < len(body):
            tok = body[i]
            index = params.index(tok.text) if tok.kind == "id" and tok.text in params else -1
            if tok.text == "#" and macro.params is not None:
                arg_index = params.index(body[i + 1].text)
                out.append(mark(_stringize(args[arg_index], tok), True))
                i += 2
                continue
            if tok.text == "##":
                right = body[i + 1]
                right_index = params.index(right.text) if right.kind == "id" and right.text in params else -1
                rhs = ([mark(t, False) for t in args[right_index]] if right_index >= 0 else [mark(right, True)])
                if rhs and out:
                    out[-1] = _paste(out[-1], rhs[0], macro, site)
                    out.extend(rhs[1:])
                else:
                    out.extend(rhs)
                i += 2
                continue
            if index >= 0:
                if i + 1 < len(body) and body[i + 1].text == "##":
                    arg = args[index]
                else:
                    if index not in expanded:
                        expanded[index] = self._expand_argument(args[index])
                    arg = expanded[index]
                out.extend(mark(t, False, tok.space if k == 0 else None) for k, t in enumerate(arg))
            else:
                out.append(mark(tok, True))
            i += 1
        if out:
            out[0] = out[0].copy(space=name.space)
        return out

    def _expand_argument(self, tokens: list[Token]) -> list[Token]:
        self._nesting += 1
        try:
            if self._nesting > MAX_ARGUMENT_NESTING:
                raise EffectError(f"macro arguments nested more than {MAX_ARGUMENT_NESTING} deep",
                                  _site(tokens[0], None))
            return self._expand(tokens, None)
        finally:
            self._nesting -= 1


def _site(name: Token, rparen: Token | None) -> Span:
    """The outermost use a token stands for: `name(...)` in the file, or where an outer expansion was used."""
    if name.site is not None:
        return name.site
    length = len(name.text)
    if rparen is not None and rparen.site is None and rparen.source is name.source and rparen.line == name.line:
        length = rparen.col - name.col + 1
    return Span(name.source, name.line, name.col, length)


def _stringize(arg: list[Token], hash_tok: Token) -> Token:
    """`#x`: the spelling of the argument as a string literal (inner whitespace becomes one space)."""
    return hash_tok.copy(kind="str", text='"' + spell(arg, escape=True) + '"')


def _paste(left: Token, right: Token, macro: Macro, site: Span) -> Token:
    """`a ## b`: one token spelled as both together; anything else is an error."""
    text = left.text + right.text
    kind = single_token_kind(text)
    if kind is None:
        raise EffectError(f"pasting '{left.text}' and '{right.text}' does not give a valid token",
                          Span(site.source, site.line, site.col, site.length, left.notes))
    return left.copy(kind=kind, text=text, from_body=True)
