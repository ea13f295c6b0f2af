"""A name -> class registry, for the monitor's criteria and route metrics."""

from __future__ import annotations

from typing import Iterable

from ctxdrive_sumo.errors import UserError


class Registry(dict):
    """name -> class, filled only through :meth:`register`; unknown and repeated names are errors.

    ``kind`` and ``plural`` name the entries in messages ("criterion" / "criteria").
    """

    def __init__(self, kind: str, plural: str):
        super().__init__()
        self.kind, self.plural = kind, plural

    def register(self, cls: type) -> type:
        """Class decorator: add ``cls`` under ``cls.name``; a second class with the same name is an error."""
        name = getattr(cls, "name", None)
        if not isinstance(name, str) or not name:
            raise TypeError(f"{cls.__name__} needs a non-empty class attribute 'name'")
        if name in self:
            raise ValueError(f"{self.kind} name {name!r} is already registered by {self[name].__name__}")
        self[name] = cls
        return cls

    def classes(self, names: Iterable[str]) -> tuple[type, ...]:
        """The classes of ``names``, in the order given (UserError for unknown or repeated names)."""
        names = tuple(names)
        unknown = [n for n in names if n not in self]
        if unknown:
            raise UserError(f"unknown {self.plural} {', '.join(map(repr, unknown))}; known: {', '.join(self)}")
        dupes = sorted({n for n in names if names.count(n) > 1})
        if dupes:
            raise UserError(f"{self.plural} listed twice: {', '.join(map(repr, dupes))}")
        return tuple(self[n] for n in names)
