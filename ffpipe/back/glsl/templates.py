"""The jinja2 environment over templates/ (shader skeletons: version, precision, declarations, main)."""

from __future__ import annotations

import re
from functools import lru_cache

import jinja2

from ...resources import templates_dir


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_dir())),
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
        autoescape=False,
    )


def render(name: str, **context: object) -> str:
    """Render one skeleton; blank-line runs left by empty sections collapse to one."""
    text = environment().get_template(name).render(**context)
    return re.sub(r"\n{3,}", "\n\n", text).strip("\n") + "\n"
