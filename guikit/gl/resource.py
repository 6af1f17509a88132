"""The base of every GL wrapper: an id, an idempotent release, context-manager use."""

from __future__ import annotations

from types import TracebackType
from typing import Self


class GLObject:
    """Owns one GL object name. `release()` deletes it and is safe to call twice.

    Subclasses set ``self._id`` and implement `_release()`. Deleting needs the
    context the object was made in, so release explicitly (or use ``with``);
    there is no finaliser, because one could run on the wrong thread or after
    the context is gone.
    """

    _id: int = 0

    def __init__(self) -> None:
        self._id = 0
        self._released = False

    @property
    def id(self) -> int:
        """The GL name of the object.

        Raises:
            RuntimeError: after `release()`, naming the object.
        """
        if self._released:
            raise RuntimeError(f"{type(self).__name__} was released and cannot be used")
        return self._id

    @property
    def released(self) -> bool:
        """True once `release()` has run."""
        return self._released

    def release(self) -> None:
        """Delete the GL object. Calling it again does nothing."""
        if self._released:
            return
        self._released = True
        if self._id:
            self._release()
        self._id = 0

    def _release(self) -> None:
        raise NotImplementedError

    def __enter__(self) -> Self:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        traceback: TracebackType | None,
    ) -> None:
        self.release()

    def __repr__(self) -> str:
        state = "released" if self._released else f"id={self._id}"
        return f"<{type(self).__name__} {state}>"
