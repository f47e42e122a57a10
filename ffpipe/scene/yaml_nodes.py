"""A scene's values with where they were written: YAML composed with SafeLoader (never constructed into
objects), or plain Python values from code, as one tree of `Located` values; and the readers that check a
value's shape (a mapping with known keys, a list, a finite number, a name) with located messages.

A value from code has no span; its messages then name the key path instead of a line.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterator, Mapping
from dataclasses import dataclass, field

import yaml

from ..diagnostics import EffectError, FfpipeError, Source, Span, suggest


@dataclass
class Located:
    """A scalar (None, bool, int, float, str), a list of Located, or a dict of str -> Located, with its span;
    `text` is a scalar as written (`0xff000000` stays hex there), `key_spans` the spans of a mapping's keys."""

    value: object
    span: Span | None = None
    text: str | None = None
    key_spans: dict[str, Span | None] = field(default_factory=dict)

    def key_span(self, key: str) -> Span | None:
        return self.key_spans.get(key, self.span)

    @property
    def is_null(self) -> bool:
        return self.value is None

    def items(self) -> Iterator[tuple[str, Located]]:
        assert isinstance(self.value, dict)
        return iter(self.value.items())


def relocate(err: FfpipeError, span: Span | None) -> FfpipeError:
    """`err` placed at `span` when it has no place of its own (errors of helpers that do not know the file)."""
    if err.span is None or err.span.line <= 0:
        err.span = span if span is not None else err.span
    return err


# ---- building the tree

def _scalar_span(source: Source, node: yaml.ScalarNode) -> Span:
    quoted = 1 if node.style in ("'", '"') else 0
    length = max(1, len(node.value)) if node.style in (None, "'", '"') else 1
    return Span(source, node.start_mark.line + 1, node.start_mark.column + 1 + quoted, length)


def _node_span(source: Source, node: yaml.Node) -> Span:
    if isinstance(node, yaml.ScalarNode):
        return _scalar_span(source, node)
    return Span(source, node.start_mark.line + 1, node.start_mark.column + 1, 1)


_CONSTRUCTOR = yaml.constructor.SafeConstructor()


def _from_node(source: Source, node: yaml.Node) -> Located:
    span = _node_span(source, node)
    if isinstance(node, yaml.ScalarNode):
        try:
            value = _CONSTRUCTOR.construct_object(node)
        except yaml.YAMLError as exc:
            raise EffectError(f"invalid value: {exc}", span) from None
        if not isinstance(value, (bool, int, float, str)) and value is not None:  # dates, binary, ...
            value = node.value
        return Located(value, span, node.value)
    if isinstance(node, yaml.SequenceNode):
        return Located([_from_node(source, item) for item in node.value], span)
    items: dict[str, Located] = {}
    keys: dict[str, Span | None] = {}
    for key, value in node.value:
        if not isinstance(key, yaml.ScalarNode):
            raise EffectError("a key must be a name", _node_span(source, key))
        key_span = _scalar_span(source, key)
        if key.value in items:
            raise EffectError(f"'{key.value}' is given twice", key_span)
        items[key.value] = _from_node(source, value)
        keys[key.value] = key_span
    return Located(items, span, key_spans=keys)


def compose(text: str, source: Source) -> Located:
    """The YAML document in `text` as a Located tree (SafeLoader's rules for scalars); located errors."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        span = Span(source, mark.line + 1, mark.column + 1) if mark is not None else Span(source, 0, 0)
        raise EffectError(f"invalid YAML: {exc.problem or exc.context}", span) from None
    except yaml.YAMLError as exc:
        raise EffectError(f"invalid YAML: {exc}", Span(source, 0, 0)) from None
    if root is None:
        raise EffectError("the scene file is empty", Span(source, 0, 0))
    return _from_node(source, root)


def from_python(value: object) -> Located:
    """Plain Python values (dicts, lists and tuples, scalars) as a Located tree without spans."""
    if isinstance(value, Located):
        return value
    if isinstance(value, Mapping):
        return Located({str(k): from_python(v) for k, v in value.items()})
    if isinstance(value, (list, tuple)):
        return Located([from_python(v) for v in value])
    if hasattr(value, "tolist"):  # a NumPy array or scalar
        return from_python(value.tolist())
    scalar = value is None or isinstance(value, (bool, int, float, str))
    return Located(value, None, str(value) if scalar and value is not None else None)


# ---- readers

def fail(message: str, v: Located | None, what: str | None = None) -> EffectError:
    """An error at `v`; without a span (a value from code) the message starts with `what`."""
    span = v.span if v is not None else None
    if span is None and what and not message.startswith(what):
        message = f"{what}: {message}"
    return EffectError(message, span)


def mapping(v: Located, what: str, keys: Collection[str] | None = None) -> dict[str, Located]:
    """A mapping, every key of which is one of `keys` (when given): unknown ones get a 'did you mean'."""
    if not isinstance(v.value, dict):
        raise fail(f"{what} must be a mapping (key: value)", v, what)
    if keys is not None:
        for key in v.value:
            if key not in keys:
                hint = suggest(key, keys) or f" (known keys: {', '.join(keys)})"
                raise EffectError(f"unknown key '{key}' in {what}{hint}", v.key_span(key))
    return v.value  # type: ignore[return-value]


def sequence(v: Located, what: str) -> list[Located]:
    if not isinstance(v.value, list):
        raise fail(f"{what} must be a list", v, what)
    return v.value  # type: ignore[return-value]


def number(v: Located, what: str) -> float:
    """A finite number (booleans are not numbers here)."""
    value = v.value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise fail(f"{what} must be a number, got {_shown(v)}", v, what)
    if not math.isfinite(value):
        raise fail(f"{what} must be a finite number, got {_shown(v)}", v, what)
    return float(value)


def whole(v: Located, what: str, low: int | None = None, high: int | None = None) -> int:
    """A whole number (an integer, or a float without a fraction) within [low, high] when given."""
    x = number(v, what)
    if x != int(x):
        raise fail(f"{what} must be a whole number, got {_shown(v)}", v, what)
    n = int(x) if not isinstance(v.value, int) else v.value
    if (low is not None and n < low) or (high is not None and n > high):
        raise fail(f"{what} must lie in {low}..{high}, got {_shown(v)}", v, what)
    return n


def string(v: Located, what: str) -> str:
    """A name or path: a string (a number or boolean written as text is taken as written)."""
    if isinstance(v.value, (list, dict)) or v.value is None:
        raise fail(f"{what} must be a name, got {_shown(v)}", v, what)
    return v.value if isinstance(v.value, str) else (v.text or str(v.value))


def numbers(v: Located, what: str) -> list[float]:
    """A list of finite numbers (a list of lists is flattened, row after row)."""
    out: list[float] = []
    for item in sequence(v, what):
        if isinstance(item.value, list):
            out += numbers(item, what)
        else:
            out.append(number(item, f"an item of {what}"))
    return out


def _shown(v: Located) -> str:
    if isinstance(v.value, list):
        return "a list"
    if isinstance(v.value, dict):
        return "a mapping"
    if v.value is None:
        return "nothing"
    return f"'{v.text if v.text is not None else v.value}'"
