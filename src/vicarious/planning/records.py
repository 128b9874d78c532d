"""Frozen value classes for the planning types, without the ``dataclasses`` module.

``vicarious plan`` is judged as a whole process against pyperplan (issue #28), and
importing ``dataclasses`` (which imports ``inspect``, ``ast`` and ``dis``) and building
eleven dataclasses cost it about 12 ms of a 60 ms start. ``Frozen`` gives the same
behaviour the planning types had as frozen dataclasses: equality and hashing by
field values (only with an instance of the same class), a ``Name(field=value, …)``
repr, no assignment after ``__init__``, and ``replace``, which stands in for
``dataclasses.replace``. The fields are the class's annotated ``__slots__``, in the
order of the annotations.
"""

from __future__ import annotations

from operator import attrgetter
from typing import Any, ClassVar, Self

__all__ = ["Frozen"]


class Frozen:
    """Base of a frozen value class whose fields are its ``__slots__``.

    A subclass lists its fields in ``__slots__``, annotates them in order, and sets them in its
    ``__init__`` with ``self._set(name=value, …)``. Its ``__init__`` must take every
    field by keyword (``replace`` and unpickling rebuild an instance that way).
    """

    __slots__ = ()
    _fields: ClassVar[tuple[str, ...]] = ()
    _values: ClassVar[attrgetter[Any]]

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        fields: list[str] = []
        for klass in reversed(cls.__mro__):
            # The annotations give the declared order (``__slots__`` is kept sorted).
            slots = set(klass.__dict__.get("__slots__", ()))
            declared = klass.__dict__.get("__annotations__", {})  # noqa: RUF063 (inspect: +8 ms)
            fields.extend(n for n in declared if n in slots)
        cls._fields = tuple(fields)
        # One field gives attrgetter a bare value, not a 1-tuple; compare tuples always.
        cls._values = attrgetter(*fields, *fields) if len(fields) == 1 else attrgetter(*fields)

    def _set(self, **values: Any) -> None:
        for name, value in values.items():
            object.__setattr__(self, name, value)

    def __eq__(self, other: object) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        return bool(self._values(self) == self._values(other))

    def __hash__(self) -> int:
        return hash(self._values(self))

    def __repr__(self) -> str:
        inner = ", ".join(f"{name}={getattr(self, name)!r}" for name in self._fields)
        return f"{type(self).__name__}({inner})"

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"{type(self).__name__} is frozen: cannot set {name!r}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"{type(self).__name__} is frozen: cannot delete {name!r}")

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild, (type(self), {name: getattr(self, name) for name in self._fields}))

    def replace(self, **changes: Any) -> Self:
        """A copy with ``changes`` made, checked again by ``__init__``."""
        unknown = set(changes) - set(self._fields)
        if unknown:
            raise TypeError(f"{type(self).__name__} has no field {', '.join(sorted(unknown))}")
        values = {name: getattr(self, name) for name in self._fields}
        values.update(changes)
        return type(self)(**values)


def _rebuild(cls: type[Frozen], values: dict[str, Any]) -> Frozen:
    return cls(**values)
