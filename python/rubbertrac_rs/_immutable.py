"""The one immutability and pickling scheme of the model objects that hold a compiled kernel.

A model object (a master curve, a shift law, a track, a tire, a thermal model) is checked and
turned into a kernel once, at construction; changing an attribute afterwards would leave the
kernel computing the old object. So every such class derives from :class:`Immutable`:

* its constructor assigns attributes normally and ends with :meth:`Immutable._seal`; from then
  on every assignment or deletion raises ``AttributeError`` ("<Class> is immutable: ...").
  Derived state that a method fills in lazily goes through :meth:`Immutable._set`;
* it pickles by construction: :meth:`Immutable._reconstruct` names a factory, its arguments and
  the state to restore, so that unpickling builds (and checks) the kernel again — the compiled
  kernels themselves are not picklable. A class without constructor arguments to give (its
  inputs are not kept) is pickled by its attributes, the kernel objects being picklable.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import FrozenInstanceError
from typing import Any

__all__ = ["Immutable"]

_SEALED = "_sealed"


class Immutable:
    """Base of the immutable model objects (see the module documentation)."""

    __slots__ = ()

    def _seal(self) -> None:
        """Ends construction: later assignments raise AttributeError."""
        object.__setattr__(self, _SEALED, True)

    def _set(self, **attrs: Any) -> None:
        """Sets attributes whatever the state (construction helpers, lazily derived state)."""
        for name, value in attrs.items():
            object.__setattr__(self, name, value)

    def __setattr__(self, name: str, value: Any) -> None:
        if getattr(self, _SEALED, False):
            # FrozenInstanceError (an AttributeError), as the frozen dataclasses raise
            raise FrozenInstanceError(
                f"{type(self).__name__} is immutable: cannot set {name!r} (build a new one instead)"
            )
        object.__setattr__(self, name, value)

    def __delattr__(self, name: str) -> None:
        raise FrozenInstanceError(f"{type(self).__name__} is immutable: cannot delete {name!r}")

    def __setstate__(self, state: dict[str, Any]) -> None:
        """Unpickling by attributes (pickles of earlier versions, which held no kernel or
        held it under another scheme): the attributes are restored, the kernel rebuilt."""
        self._set(**{k: v for k, v in state.items() if k != "_frozen"})
        self._restore_kernel()
        self._seal()

    def _restore_kernel(self) -> None:
        """Rebuilds what an attribute pickle of an earlier version lacks (default: nothing)."""

    def _reconstruct(
        self,
    ) -> tuple[Callable[..., Any], tuple[Any, ...], dict[str, Any], dict[str, Any]] | None:
        """(factory, args, kwargs, state) that rebuild this object, or None to pickle its
        attributes."""
        return None

    def __reduce__(self) -> tuple[Any, ...]:
        recipe = self._reconstruct()
        if recipe is None:
            return (_restore_attributes, (type(self), _attributes(self)))
        return (_restore, recipe)


def _attributes(obj: Any) -> dict[str, Any]:
    out = dict(getattr(obj, "__dict__", {}))
    for cls in type(obj).__mro__:
        for name in getattr(cls, "__slots__", ()):
            if hasattr(obj, name):
                out[name] = getattr(obj, name)
    return out


def _restore(
    factory: Callable[..., Any],
    args: tuple[Any, ...],
    kwargs: dict[str, Any],
    state: dict[str, Any],
) -> Any:
    """An object rebuilt by its factory, then ``state`` restored (unpickling)."""
    obj = factory(*args, **kwargs)
    for name, value in state.items():
        object.__setattr__(obj, name, value)
    return obj


def _restore_attributes(cls: type[Immutable], attrs: dict[str, Any]) -> Immutable:
    """An object of ``cls`` with the pickled attributes (unpickling): the path of
    :meth:`Immutable.__setstate__`, which earlier versions' attribute pickles take too."""
    obj = object.__new__(cls)
    obj.__setstate__(attrs)
    return obj
