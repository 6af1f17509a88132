"""Compiled gettext catalogs (.mo files) and the folders they are found in.

A domain's catalogs lie in the standard gettext layout, as `pybabel compile`
writes them::

    <folder>/de/LC_MESSAGES/<domain>.mo
    <folder>/ar/LC_MESSAGES/<domain>.mo
    <folder>/ja/LC_MESSAGES/<domain>.mo

The folder's sub-folders name the languages (`de`, `pt_BR`). A catalog is read
with the standard library's `gettext.GNUTranslations`, which also reads its
`Plural-Forms` header into the plural rule.
"""

from __future__ import annotations

import gettext
import re
import struct
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

_CODE = re.compile(r"^([A-Za-z]{2,3})(?:[-_]([A-Za-z0-9]{2,8}))?(?:@([A-Za-z0-9]+))?$")


def normal_code(code: str) -> str | None:
    """`code` written as gettext's folders are ("de", "pt_BR", "sr_RS@latin"), or None
    when it is not a language code at all."""
    found = _CODE.match(code.strip())
    if found is None:
        return None
    language, region, modifier = found.groups()
    text = language.lower()
    if region:
        text += "_" + (region.upper() if len(region) == 2 else region.title())
    if modifier:
        text += "@" + modifier.lower()
    return text


def fallbacks(code: str) -> list[str]:
    """The catalogs to try for `code`, most specific first (pt_BR, then pt)."""
    chain = [code]
    base = code.split("@", 1)[0]
    if base != code:
        chain.append(base)
    language = base.split("_", 1)[0]
    if language not in chain:
        chain.append(language)
    return chain


class Catalog(gettext.GNUTranslations):
    """One language's compiled messages of one domain (a `.mo` file).

    `GNUTranslations` reads the file and its plural rule; this adds lookups that
    tell a missing message apart from one translated as itself, and the list of
    every plural form, which the field checks need.
    """

    # What GNUTranslations fills in (its documented extension point, `_parse`).
    _catalog: dict[Any, str]
    _info: dict[str, str]
    plural: Callable[[int], int]

    def __init__(self, path: Path) -> None:
        self.path = path
        with path.open("rb") as file:
            super().__init__(file)

    @property
    def nplurals(self) -> int:
        """How many plural forms the catalog's language has (from its header; 2 without)."""
        header = self._info.get("plural-forms", "")
        found = re.search(r"nplurals\s*=\s*(\d+)", header)
        return int(found.group(1)) if found else 2

    def lookup(self, message: str) -> str | None:
        """The translation of `message`, or None when the catalog has none."""
        text = self._catalog.get(message)
        return text if text else None

    def lookup_plural(self, singular: str, n: int) -> str | None:
        """The plural form the catalog's rule picks for `n`, or None when untranslated."""
        text = self._catalog.get((singular, self.plural(n)))
        return text if text else None

    def plural_forms(self, singular: str) -> list[str]:
        """Every form of a plural message (empty when it is not translated)."""
        forms = []
        for index in range(self.nplurals):
            text = self._catalog.get((singular, index))
            if text is None:
                break
            forms.append(text)
        return forms

    def entries(self) -> list[tuple[str, str | list[str]]]:
        """(msgid, translation or plural forms) for every translated message."""
        singles = [(key, value) for key, value in self._catalog.items()
                   if isinstance(key, str) and key and value]
        plurals = sorted({key[0] for key in self._catalog if isinstance(key, tuple)})
        return singles + [(key, self.plural_forms(key)) for key in plurals]


@dataclass
class Domain:
    """A domain's folder and the catalogs found in it, per language.

    Attributes:
        name: the domain ("demo" reads `demo.mo` files).
        folder: where its language folders lie.
        catalogs: language code -> its catalog.
        broken: language code -> why its file could not be read.
    """

    name: str
    folder: Path
    catalogs: dict[str, Catalog] = field(default_factory=dict)
    broken: dict[str, str] = field(default_factory=dict)

    @classmethod
    def read(cls, folder: Path, name: str) -> Domain:
        """Every `<folder>/<language>/LC_MESSAGES/<name>.mo`; a file that cannot be read
        goes into `broken` with the reason, the others load."""
        domain = cls(name, folder)
        if not folder.is_dir():
            return domain
        for language_folder in sorted(folder.iterdir()):
            code = normal_code(language_folder.name)
            path = language_folder / "LC_MESSAGES" / f"{name}.mo"
            if code is None or not path.is_file():
                continue
            try:
                domain.catalogs[code] = Catalog(path)
            except (OSError, ValueError, LookupError, SyntaxError, RecursionError,
                    struct.error) as exc:
                # gettext raises OSError for a bad magic number or a truncated file,
                # ValueError or SyntaxError for a bad plural rule, UnicodeDecodeError or
                # LookupError for a wrong charset, struct.error for a cut header.
                domain.broken[code] = f"{path}: {type(exc).__name__}: {exc}"
        return domain

    def catalog_for(self, code: str) -> Catalog | None:
        """The most specific catalog for `code` (pt_BR, else pt), or None."""
        for candidate in fallbacks(code):
            catalog = self.catalogs.get(candidate)
            if catalog is not None:
                return catalog
        return None

    def expected_path(self, code: str) -> Path:
        """Where `code`'s catalog would be."""
        return self.folder / code / "LC_MESSAGES" / f"{self.name}.mo"


__all__ = ["Catalog", "Domain", "fallbacks", "normal_code"]
