"""Catalog tools on Babel: extract messages, update and compile catalogs, check them.

Babel is a development tool here, not a run-time dependency (the game reads the
compiled `.mo` files with the standard library's gettext): ``pip install babel``,
or the checkout's ``pip install -e ".[test]"``. The same steps from the shell::

    python -m guikit.i18n extract --domain demo --folder demo/data/locale demo states
    python -m guikit.i18n init    --domain demo --folder demo/data/locale fr
    python -m guikit.i18n update  --domain demo --folder demo/data/locale
    python -m guikit.i18n compile --domain demo --folder demo/data/locale
    python -m guikit.i18n check   --domain demo --folder demo/data/locale demo states

They are what ``pybabel extract -k tr -k Msg -k N_ -k ntr:1,2 -k PluralMsg:1,2``,
``pybabel init``, ``pybabel update`` and ``pybabel compile`` do, with three
differences that keep the catalogs' diffs small and the game's catalogs honest:
locations are written without line numbers (moving code does not touch every
catalog), a template whose messages did not change is not rewritten (its date
would be the only change), and ``check`` fails on anything a player would see
untranslated or wrong.
"""

from __future__ import annotations

import io
import os
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from guikit.i18n.pseudo import MARKUP_TAG

KEYWORDS: dict[str, Any] = {"tr": None, "Msg": None, "N_": None, "ntr": (1, 2),
                            "PluralMsg": (1, 2)}
"""The calls whose string arguments are messages (Babel's keyword table: None means the
first argument; (1, 2) the singular and plural of a plural message)."""

COMMENT_TAG = "TRANSLATORS:"
"""A comment on the line before a message that starts with this goes to the translators."""

_PROJECT = "guikit"


def _babel() -> Any:
    try:
        import babel.messages.catalog
        import babel.messages.extract
        import babel.messages.mofile
        import babel.messages.pofile
    except ImportError:
        raise SystemExit("the catalog tools need Babel: pip install babel (or the checkout's "
                         "pip install -e \".[test]\")") from None
    import babel

    return babel


@dataclass(frozen=True)
class Layout:
    """Where a domain's files are: `<folder>/<domain>.pot` and `<folder>/<lang>/LC_MESSAGES/
    <domain>.po` and `.mo`."""

    folder: Path
    domain: str

    @property
    def template(self) -> Path:
        """The extracted messages (the .pot)."""
        return self.folder / f"{self.domain}.pot"

    def po(self, language: str) -> Path:
        """A language's editable catalog."""
        return self.folder / language / "LC_MESSAGES" / f"{self.domain}.po"

    def mo(self, language: str) -> Path:
        """A language's compiled catalog, which the game reads."""
        return self.po(language).with_suffix(".mo")

    def languages(self) -> list[str]:
        """The languages that have a .po file, sorted."""
        if not self.folder.is_dir():
            return []
        return sorted(entry.name for entry in self.folder.iterdir()
                      if (entry / "LC_MESSAGES" / f"{self.domain}.po").is_file())


def extract(sources: Sequence[str | os.PathLike[str]], base: Path | None = None) -> Any:
    """Every message in the Python files under `sources`, as a Babel Catalog (the template).

    Args:
        sources: folders (or single files) to scan.
        base: locations are written relative to this folder (None: the current one).
    """
    _babel()
    from babel.messages.catalog import Catalog
    from babel.messages.extract import extract_from_dir, extract_from_file

    base = Path.cwd() if base is None else base
    catalog = Catalog(project=_PROJECT, fuzzy=False)
    for source in sources:
        path = Path(source)
        if path.is_file():
            found: Iterable[tuple[Any, ...]] = (
                (path.name, *entry) for entry in extract_from_file(
                    "python", path, keywords=KEYWORDS, comment_tags=(COMMENT_TAG,),
                    strip_comment_tags=True))
            root = path.parent
        elif path.is_dir():
            found = extract_from_dir(path, keywords=KEYWORDS, comment_tags=(COMMENT_TAG,),
                                     strip_comment_tags=True)
            root = path
        else:
            raise FileNotFoundError(f"no such folder or file to extract from: {path}")
        for filename, lineno, message, comments, context in found:
            where = os.path.relpath(root / filename, base).replace(os.sep, "/")
            catalog.add(message, None, [(where, lineno)], auto_comments=comments,
                        context=context)
    return catalog


def _po_text(catalog: Any) -> bytes:
    from babel.messages.pofile import write_po

    buffer = io.BytesIO()
    write_po(buffer, catalog, width=100, include_lineno=False, sort_by_file=False)
    return buffer.getvalue()


def _read(path: Path, locale: str | None = None) -> Any:
    from babel.messages.pofile import read_po

    with path.open("rb") as file:
        return read_po(file, locale=locale, abort_invalid=True)


def _without_dates(text: bytes) -> bytes:
    return b"\n".join(line for line in text.split(b"\n")
                      if not line.startswith((b'"POT-Creation-Date:', b'"PO-Revision-Date:')))


def write_template(layout: Layout, sources: Sequence[str | os.PathLike[str]],
                   base: Path | None = None) -> bool:
    """Extract the messages into the .pot; returns whether the file changed (a template
    whose messages are the same is left as it is)."""
    catalog = extract(sources, base)
    path = layout.template
    if path.is_file():
        _keep_header(_read(path), catalog)
    text = _po_text(catalog)
    if path.is_file() and _without_dates(path.read_bytes()) == _without_dates(text):
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(text)
    return True


def _keep_header(old: Any, new: Any) -> None:
    """The project's name, version, copyright and header comment carry over to a new
    extraction (Babel would write its placeholders)."""
    new.project, new.version = old.project, old.version
    new.copyright_holder, new.msgid_bugs_address = old.copyright_holder, old.msgid_bugs_address
    new.header_comment = old.header_comment


def init_language(layout: Layout, language: str) -> Path:
    """Start a language's .po from the template (its plural rule from Babel's CLDR data).

    Raises:
        FileExistsError: when the language has a .po already (use `update`).
    """
    _babel()
    from babel.messages.catalog import Catalog

    path = layout.po(language)
    if path.exists():
        raise FileExistsError(f"{path} exists; run update to bring it up to date")
    template = _read(layout.template)
    catalog = Catalog(locale=language, project=template.project, version=template.version,
                      copyright_holder=template.copyright_holder,
                      msgid_bugs_address=template.msgid_bugs_address, fuzzy=False)
    catalog.update(template, no_fuzzy_matching=True)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(_po_text(catalog))
    return path


def update(layout: Layout) -> list[Path]:
    """Merge the template into every language's .po: new messages are added untranslated
    (or fuzzy, from a similar old one), gone ones become obsolete; returns the files
    that changed."""
    _babel()
    template = _read(layout.template)
    changed = []
    for language in layout.languages():
        path = layout.po(language)
        catalog = _read(path, locale=language)
        catalog.update(template, update_creation_date=False)
        text = _po_text(catalog)
        if _without_dates(path.read_bytes()) != _without_dates(text):
            path.write_bytes(text)
            changed.append(path)
    return changed


def compiled(path: Path, language: str) -> bytes:
    """A .po file compiled as the game reads it (fuzzy entries left out)."""
    from babel.messages.mofile import write_mo

    buffer = io.BytesIO()
    write_mo(buffer, _read(path, locale=language), use_fuzzy=False)
    return buffer.getvalue()


def compile_all(layout: Layout) -> list[Path]:
    """Compile every language's .po into its .mo; returns the files that changed."""
    _babel()
    changed = []
    for language in layout.languages():
        data = compiled(layout.po(language), language)
        target = layout.mo(language)
        if not target.is_file() or target.read_bytes() != data:
            target.write_bytes(data)
            changed.append(target)
    return changed


def _ids(catalog: Any) -> dict[str, Any]:
    return {message.id if isinstance(message.id, str) else message.id[0]: message.id
            for message in catalog if message.id}


def check(layout: Layout, sources: Sequence[str | os.PathLike[str]] | None,
          base: Path | None = None) -> list[str]:
    """Every problem a player would meet, one line each (empty: all is well):

    - the template lacks a message the code has, or keeps one it dropped (run extract);
    - a language's .po misses a message, has it untranslated or fuzzy (needing review),
      has the wrong number of plural forms, or a translation whose `{fields}` differ from
      its message's;
    - a .mo file is missing or older than its .po (run compile).

    `sources` None checks the catalogs alone, not against the code.
    """
    _babel()
    from guikit.i18n.fields import mismatch
    from guikit.i18n.localizer import default

    direction = default.direction

    problems: list[str] = []
    if not layout.template.is_file():
        return [f"{layout.template}: missing (run extract)"]
    template_ids = _ids(_read(layout.template))
    code_ids = template_ids if sources is None else _ids(extract(sources, base))
    for key in sorted(code_ids.keys() - template_ids.keys()):
        problems.append(f"{layout.template}: lacks {key!r}, which the code has (run extract)")
    for key in sorted(template_ids.keys() - code_ids.keys()):
        problems.append(f"{layout.template}: keeps {key!r}, which the code dropped (run "
                        "extract)")
    for language in layout.languages():
        po = layout.po(language)
        catalog = _read(po, locale=language)
        entries = {key: catalog.get(full) for key, full in template_ids.items()}
        for key, message in entries.items():
            where = f"{po}: {key!r}"
            if message is None:
                problems.append(f"{where} is missing (run update)")
                continue
            if message.fuzzy:
                problems.append(f"{where} is fuzzy (review it, then drop the fuzzy flag)")
            problems.extend(_translation_problems(where, message, catalog.num_plurals,
                                                  mismatch))
            if direction(language) == "rtl":
                problems.extend(_rtl_start_problems(where, message))
        mo = layout.mo(language)
        if not mo.is_file():
            problems.append(f"{mo}: missing (run compile)")
        elif mo.read_bytes() != compiled(po, language):
            problems.append(f"{mo}: differs from {po.name} (run compile)")
    return problems


def _rtl_start_problems(where: str, message: Any) -> list[str]:
    """A right-to-left translation must start right to left: one that starts with a field
    or a Latin word ("{key} ...", "Esc ...") would lay out left to right, its words in the
    wrong order, unless it starts with U+200F (RIGHT-TO-LEFT MARK)."""
    from guikit.text.bidi import strong_direction

    texts = [message.string] if isinstance(message.string, str) else list(message.string or ())
    for text in texts:
        if not text or text.startswith("\u200f"):
            continue
        # A message written in markup shows none of its tags: "[b]..." starts with its text.
        text = MARKUP_TAG.sub("", text)
        bare = re.sub(r"\{[^}]*\}", "", text)
        if text.lstrip().startswith("{") or strong_direction(bare) != "rtl":
            return [f"{where}: the translation starts left to right; begin it with U+200F "
                    "(the right-to-left mark)"]
    return []


def _translation_problems(where: str, message: Any, plurals: int, mismatch: Any) -> list[str]:
    if not message.pluralizable:
        if not message.string:
            return [f"{where} is not translated"]
        problem = mismatch(message.id, message.string)
        return [f"{where}: the translation {problem}"] if problem else []
    forms = list(message.string) if isinstance(message.string, list | tuple) else []
    if len(forms) != plurals or not all(forms):
        return [f"{where} needs {plurals} plural form(s), has "
                f"{sum(1 for form in forms if form)}"]
    singular, plural = message.id
    out = []
    for index, form in enumerate(forms):
        problem = mismatch(singular, form, plural=plural)
        if problem:
            out.append(f"{where}: plural form {index} {problem}")
    return out


__all__ = ["COMMENT_TAG", "KEYWORDS", "Layout", "check", "compile_all", "compiled", "extract",
           "init_language", "update", "write_template"]
