"""Resource holders (the book's ResourceHolder<Resource, Identifier>) and images.

A holder maps identifiers (an enum member, a string: anything hashable) to
loaded resources. `get` of an unknown id raises KeyError naming it and the
ids that are loaded, instead of the book's assert.

`Picture` is the backend-neutral picture a renderer draws: RGBA pixels in numpy,
row 0 at the top. The GL renderer packs it into its skin atlas; a software
renderer blits it. Neither this module nor `Picture` touches GL. (`Picture` was called
`Image`, a name it shared with the widget `guikit.Image`; the old name works for one
release, with a DeprecationWarning.)
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Callable, Hashable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any, Generic, TypeVar

import numpy as np

from guikit._deprecated import renamed
from guikit.text.font import Font

if TYPE_CHECKING:
    from guikit.imageio import ImageLimits

Id = TypeVar("Id", bound=Hashable)
R = TypeVar("R")

_IMAGE_KEYS = itertools.count(1)


class Picture:
    """An RGBA picture held in numpy, usable by any renderer (the widget showing one is
    `guikit.Image`).

    Args:
        pixels: uint8 array (height, width, 4), straight (not premultiplied) alpha,
            row 0 at the top; (height, width, 3) gets an opaque alpha channel.
        name: shown in messages (usually the file it came from).

    Raises:
        ValueError: when `pixels` is not such an array.
    """

    def __init__(self, pixels: np.ndarray, *, name: str = "<image>") -> None:
        array = np.asarray(pixels)
        if array.dtype != np.uint8 or array.ndim != 3 or array.shape[2] not in (3, 4):
            raise ValueError(f"{name}: an image is a uint8 array (h, w, 3 or 4), "
                             f"got {array.dtype} {array.shape}")
        if array.shape[2] == 3:
            alpha = np.full((*array.shape[:2], 1), 255, np.uint8)
            array = np.concatenate([array, alpha], axis=2)
        self._pixels = np.ascontiguousarray(array)
        self._pixels.setflags(write=False)
        self._premultiplied: np.ndarray | None = None
        self.name = name
        # Renderers cache packed copies under this key; it never repeats in a process.
        self.key = next(_IMAGE_KEYS)

    @property
    def pixels(self) -> np.ndarray:
        """The straight-alpha RGBA pixels (read-only)."""
        return self._pixels

    @property
    def width(self) -> int:
        """Width in pixels."""
        return int(self._pixels.shape[1])

    @property
    def height(self) -> int:
        """Height in pixels."""
        return int(self._pixels.shape[0])

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels."""
        return self.width, self.height

    def premultiplied(self) -> np.ndarray:
        """The pixels with colour multiplied by alpha (what the GL renderer blends)."""
        if self._premultiplied is None:
            rgba = self._pixels.astype(np.uint16)
            rgba[..., :3] = (rgba[..., :3] * rgba[..., 3:4] + 127) // 255
            self._premultiplied = rgba.astype(np.uint8)
            self._premultiplied.setflags(write=False)
        return self._premultiplied

    @classmethod
    def load(cls, path: str | os.PathLike[str], *, limits: ImageLimits | None = None) -> Picture:
        """Read a PNG (or another format SDL2_image reads).

        Args:
            path: the file.
            limits: the largest image to decode; None: `guikit.imageio.limits`
                (16384 pixels a side, 2**28 in all, unless changed).

        Raises:
            FileNotFoundError: naming the path when there is no such file.
            guikit.errors.ImageTooLargeError: (a ValueError) naming the file and its
                size when it is over the limits; checked before decoding.
            ValueError: naming the file when it is not an image.
        """
        from guikit.imageio import load_image

        source = Path(path)
        if not source.is_file():
            raise FileNotFoundError(f"image file not found: {source}")
        return cls(load_image(source, limits=limits), name=str(source))

    def __repr__(self) -> str:
        return f"<Picture {self.name} {self.width}x{self.height}>"


class ResourceHolder(Generic[Id, R]):
    """Loads resources once and hands them out by identifier.

    Args:
        loader: makes a resource from a path plus any extra arguments `load` is given.
        kind: what the resources are, for messages ("font", "texture").
    """

    def __init__(self, loader: Callable[..., R], *, kind: str = "resource") -> None:
        self._loader = loader
        self._kind = kind
        self._resources: dict[Id, R] = {}

    def load(self, identifier: Id, path: str | os.PathLike[str], *args: Any, **kwargs: Any) -> R:
        """Load the file at `path` and keep it under `identifier`.

        Args:
            identifier: the key for `get`; must not be loaded already.
            path: the file.
            *args: passed on to the loader after the path.
            **kwargs: passed on to the loader.

        Returns:
            The loaded resource.

        Raises:
            ValueError: when `identifier` is already loaded, or the file is not a valid one.
            FileNotFoundError: naming the path when there is no such file.
        """
        if identifier in self._resources:
            raise ValueError(f"{self._kind} {identifier!r} is already loaded")
        source = Path(path)
        if not source.is_file():
            raise FileNotFoundError(f"{self._kind} file not found: {source}")
        resource = self._loader(source, *args, **kwargs)
        self._resources[identifier] = resource
        return resource

    def insert(self, identifier: Id, resource: R) -> R:
        """Keep an already made resource (a generated image, a default font) under `identifier`.

        Raises:
            ValueError: when `identifier` is already loaded.
        """
        if identifier in self._resources:
            raise ValueError(f"{self._kind} {identifier!r} is already loaded")
        self._resources[identifier] = resource
        return resource

    def get(self, identifier: Id) -> R:
        """The resource loaded under `identifier`.

        Raises:
            KeyError: naming the identifier and the ones that are loaded.
        """
        try:
            return self._resources[identifier]
        except KeyError:
            loaded = ", ".join(repr(key) for key in self._resources) or "none"
            raise KeyError(f"no {self._kind} {identifier!r} is loaded (loaded: {loaded})") from None

    def __getitem__(self, identifier: Id) -> R:
        return self.get(identifier)

    def __contains__(self, identifier: object) -> bool:
        return identifier in self._resources

    def __len__(self) -> int:
        return len(self._resources)

    def __iter__(self) -> Iterator[Id]:
        return iter(self._resources)

    def unload(self, identifier: Id) -> None:
        """Forget a resource.

        Raises:
            KeyError: naming the identifier when it is not loaded.
        """
        self.get(identifier)
        del self._resources[identifier]


class FontHolder(ResourceHolder[Hashable, Font]):
    """Fonts by identifier; `load(id, path)` reads a TrueType / OpenType file."""

    def __init__(self) -> None:
        super().__init__(Font, kind="font")


class TextureHolder(ResourceHolder[Hashable, Picture]):
    """Pictures by identifier; `load(id, path)` reads a PNG into a `Picture`."""

    def __init__(self) -> None:
        super().__init__(Picture.load, kind="texture")

if TYPE_CHECKING:
    Image = Picture
    """Deprecated: `Picture` (the widget of that name is `guikit.Image`)."""
else:
    __getattr__ = renamed("guikit.resources", "Image", "Picture", Picture,
                          "the widget keeps the name guikit.Image")
