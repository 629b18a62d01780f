"""Namespace-blind access to the ISO 5436-2 XML of x3p files (writers differ in namespaces)."""

from __future__ import annotations

import xml.etree.ElementTree as ET


def local(tag: str) -> str:
    """A tag without its namespace."""
    return tag.rsplit("}", 1)[-1]


def child(el: ET.Element | None, name: str) -> ET.Element | None:
    """The first child of ``el`` named ``name`` (any namespace), or None."""
    if el is None:
        return None
    for c in el:
        if local(c.tag) == name:
            return c
    return None


def child_path(el: ET.Element | None, *names: str) -> ET.Element | None:
    """``child(child(el, a), b)...`` for the ``names`` in turn."""
    for n in names:
        el = child(el, n)
    return el


def text(el: ET.Element | None) -> str | None:
    """The stripped text of ``el``; None for no element or no text."""
    if el is None or el.text is None:
        return None
    t = el.text.strip()
    return t or None


def flatten(el: ET.Element, prefix: str = "") -> dict[str, str]:
    """``"A/B/C"`` → text of every leaf under ``el``."""
    out: dict[str, str] = {}
    for c in el:
        key = prefix + local(c.tag)
        if len(c):
            out.update(flatten(c, key + "/"))
        else:
            out[key] = (c.text or "").strip()
    return out
