"""The language in use, the loaded catalogs, and turning a message into text.

One `Localizer` (`default`) serves the whole process, as Godot's
TranslationServer does: a game has one language at a time. The module
functions of `guikit.i18n` are its methods.
"""

from __future__ import annotations

import math
import os
import warnings
import weakref
from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import contextmanager
from numbers import Integral
from pathlib import Path
from typing import Any

from guikit.errors import shown
from guikit.i18n.catalogs import Catalog, Domain, fallbacks, normal_code
from guikit.i18n.fields import FieldError, field_names, mismatch
from guikit.i18n.pseudo import pseudolocalize

SOURCE_LANGUAGE = "en"
"""The language the msgids are written in."""

PSEUDO = "pseudo"
"""The pseudolocalized language (see `guikit.i18n.pseudo`)."""

RTL_LANGUAGES = frozenset({"ar", "he", "fa", "ur", "ps", "sd", "ug", "yi", "dv", "ckb", "ku"})
"""Languages written right to left (by their ISO 639 code; `ku` means Sorani here)."""


class TranslationWarning(UserWarning):
    """A catalog is missing, unreadable, or has a message that cannot be used."""


def _warn(text: str) -> None:
    warnings.warn(f"guikit.i18n: {text}", TranslationWarning, stacklevel=4)


class _Listener:
    """A language-change callback, held weakly when it is a bound method."""

    __slots__ = ("__weakref__", "_call")

    def __init__(self, callback: Callable[[str], object]) -> None:
        if hasattr(callback, "__self__") and hasattr(callback, "__func__"):
            method = weakref.WeakMethod(callback)
            self._call: Callable[[], Callable[[str], object] | None] = method
        else:
            self._call = lambda: callback

    def __call__(self, language: str) -> bool:
        callback = self._call()
        if callback is None:
            return False
        callback(language)
        return True


class Subscription:
    """What `on_language_change` returns: `cancel()` stops the calls (safe twice)."""

    __slots__ = ("_listener", "_owner")

    def __init__(self, owner: Localizer, listener: _Listener) -> None:
        self._owner = weakref.ref(owner)
        self._listener = listener

    @property
    def active(self) -> bool:
        """Whether the callback is still called on a language change."""
        owner = self._owner()
        return owner is not None and self._listener in owner._listeners

    def cancel(self) -> None:
        """Stop calling the callback."""
        owner = self._owner()
        if owner is not None and self._listener in owner._listeners:
            owner._listeners.remove(self._listener)


class Localizer:
    """Loaded catalogs per domain, the current language, and message lookup.

    Messages are looked up in the domains in the order they were loaded; the first
    domain whose catalog translates a message wins.
    """

    def __init__(self) -> None:
        self._domains: dict[str, Domain] = {}
        self._language = SOURCE_LANGUAGE
        self._templates: dict[str, str] = {}
        self._markup_templates: dict[str, str] = {}  # pseudo's, for messages shown as markup
        self._markup_depth = 0
        self._reported: set[tuple[str, ...]] = set()
        self._listeners: list[_Listener] = []
        self._relocalizers: list[Callable[[], None]] = []
        self._direction = "ltr"

    # -- catalogs -------------------------------------------------------------------------

    def load_catalogs(self, folder: str | os.PathLike[str], domain: str) -> list[str]:
        """Read the compiled catalogs of `domain` in `folder` (`<folder>/<lang>/LC_MESSAGES/
        <domain>.mo`), replacing that domain's earlier ones.

        A folder that does not exist, or holds no catalog of the domain, is reported with
        one `TranslationWarning` and the domain's messages show untranslated; so is each
        catalog that cannot be read (the others load).

        Returns:
            the languages found, sorted.

        Raises:
            TypeError: when folder is not a path or domain not a string.
            ValueError: when domain is empty or names a folder ("a/b").
        """
        if not isinstance(folder, str | os.PathLike):
            raise TypeError(f"load_catalogs: folder must be a path, got {shown(folder)}")
        if not isinstance(domain, str):
            raise TypeError(f"load_catalogs: domain must be a string, got {shown(domain)}")
        if not domain or any(sep in domain for sep in "/\\") or domain in (".", ".."):
            raise ValueError(f"load_catalogs: domain must be a file name without its .mo, "
                             f"got {domain!r}")
        path = Path(folder)
        read = Domain.read(path, domain)
        for reason in read.broken.values():
            self._report(("broken", reason), f"cannot read a catalog, left out: {reason}")
        if not read.catalogs:
            why = "does not exist" if not path.is_dir() else f"has no <language>/LC_MESSAGES/" \
                                                              f"{domain}.mo"
            self._report(("no catalogs", str(path), domain),
                         f"no catalogs for the domain {domain!r}: {path} {why}; its messages "
                         "show untranslated")
        self._domains.pop(domain, None)
        self._domains[domain] = read
        self._changed()
        return sorted(read.catalogs)

    def unload_catalogs(self, domain: str) -> None:
        """Forget `domain`'s catalogs (its messages show untranslated)."""
        if self._domains.pop(domain, None) is not None:
            self._changed()

    def available_languages(self) -> list[str]:
        """The languages `set_language` takes: the source language, "pseudo" and every
        language a loaded domain has a catalog for, sorted."""
        found = {SOURCE_LANGUAGE, PSEUDO}
        for domain in self._domains.values():
            found.update(domain.catalogs)
        return sorted(found)

    def check_catalogs(self) -> list[str]:
        """Every problem the loaded catalogs have, one line each: translations whose format
        fields differ from their message's, and files that could not be read."""
        problems = [f"unreadable catalog {reason}" for domain in self._domains.values()
                    for reason in domain.broken.values()]
        for domain in self._domains.values():
            for code, catalog in sorted(domain.catalogs.items()):
                problems.extend(_catalog_problems(domain.name, code, catalog))
        return problems

    # -- the language ---------------------------------------------------------------------

    def current_language(self) -> str:
        """The language messages are shown in ("en" until `set_language`)."""
        return self._language

    def set_language(self, code: str) -> None:
        """Show every message in `code`, at once: each live widget's `Msg` is resolved again
        (and the widgets whose text changed are laid out again), then the listeners
        given to `on_language_change` are called.

        Args:
            code: a language `available_languages` lists ("de"), or a regional variant of
                one ("de_AT", "de-AT": the "de" catalog serves it), or "pseudo".

        Raises:
            TypeError: when code is not a string.
            ValueError: when no loaded catalog serves `code`, listing the available ones.
        """
        language = self._checked_language(code)
        for domain in self._domains.values():
            if not domain.catalogs:
                continue  # reported once when it was loaded
            if language != PSEUDO and domain.catalog_for(language) is None \
                    and not _same_language(language, SOURCE_LANGUAGE):
                self._report(("missing", domain.name, language),
                             f"no {language!r} catalog for the domain {domain.name!r} "
                             f"({domain.expected_path(language)}); its messages show in the "
                             f"source language ({SOURCE_LANGUAGE})")
        if language == self._language:
            return
        self._language = language
        self._changed()

    def _checked_language(self, code: object) -> str:
        if not isinstance(code, str):
            raise TypeError(f"set_language: a language code is a string such as 'de', got "
                            f"{shown(code)}")
        available = self.available_languages()
        if code.strip().lower() == PSEUDO:
            return PSEUDO
        language = normal_code(code)
        if language is not None and any(candidate in available
                                        for candidate in fallbacks(language)):
            return language
        raise ValueError(f"unknown language {shown(code)}: the available languages are "
                         f"{', '.join(available)}")

    def direction(self, code: str | None = None) -> str:
        """"rtl" when `code` (None: the current language) is written right to left, else
        "ltr"."""
        if code is None:
            return self._direction  # asked on every layout run: kept, not worked out
        return _direction_of(normal_code(code) or "")

    def on_language_change(self, callback: Callable[[str], object]) -> Subscription:
        """Call `callback(language)` after every change of language (and after catalogs of
        the current language are loaded again). A bound method is held weakly: the
        subscription ends with its object.
        """
        if not callable(callback):
            raise TypeError(f"on_language_change takes a callable, got {shown(callback)}")
        listener = _Listener(callback)
        self._listeners.append(listener)
        return Subscription(self, listener)

    def add_relocalizer(self, relocalize: Callable[[], None]) -> None:
        """Run `relocalize()` first on every change (guikit.i18n.live resolves live
        widgets' messages here, before the listeners see the new language)."""
        self._relocalizers.append(relocalize)

    def reset(self) -> None:
        """Back to the source language with no catalogs and nothing reported (for tests and
        tools: a game sets its language instead)."""
        self._domains.clear()
        self._reported.clear()
        self._language = SOURCE_LANGUAGE
        self._changed()

    def _changed(self) -> None:
        self._templates.clear()
        self._markup_templates.clear()
        self._direction = _direction_of(self._language)
        for relocalize in self._relocalizers:
            relocalize()
        for listener in list(self._listeners):
            if not listener(self._language) and listener in self._listeners:
                self._listeners.remove(listener)

    # -- messages -------------------------------------------------------------------------

    @contextmanager
    def markup(self) -> Iterator[None]:
        """Resolve the messages asked for inside it as RichText markup (a RichText's
        markup setter does): pseudolocalization then brackets each one with ``[lb]`` and
        ``[rb]``, never a bare bracket, also a message whose markup comes only from its
        fields. Other languages are the same inside and out."""
        self._markup_depth += 1
        try:
            yield
        finally:
            self._markup_depth -= 1

    def tr(self, message: str, fields: Mapping[str, Any]) -> str:
        """`message` in the current language, its `{fields}` filled in."""
        if self._markup_depth and self._language == PSEUDO:
            template = self._markup_templates.get(message)
            if template is None:
                template = self._markup_templates[message] = _pseudo(message, markup=True)
            return self._format(template, message, fields)
        template = self._templates.get(message)
        if template is None:
            template = self._templates[message] = self._template(message)
        return self._format(template, message, fields)

    def ntr(self, singular: str, plural: str, n: Any, fields: Mapping[str, Any]) -> str:
        """The form of a plural message the current language's rule picks for `n`."""
        if not isinstance(n, Integral):
            if isinstance(n, float) and math.isfinite(n) and n.is_integer():
                n = int(n)
            else:
                raise TypeError(f"ntr({singular!r}): n must be a whole number, got {shown(n)}")
        fields = {"n": n, **fields}
        source = singular if n == 1 else plural
        if self._language == PSEUDO:
            pseudo = _pseudo(source, markup=self._markup_depth > 0)
            return self._format(pseudo, source, fields, singular, plural)
        for catalog in self._catalogs():
            form = catalog.lookup_plural(singular, int(n))
            if form is None:
                continue
            problem = mismatch(singular, form, plural=plural)
            if problem is not None:
                self._report_field_problem(singular, problem)
                break
            return self._format(form, source, fields, singular, plural)
        return self._format(source, source, fields, singular, plural)

    def _catalogs(self) -> Iterable[Catalog]:
        language = self._language
        for domain in self._domains.values():
            catalog = domain.catalog_for(language)
            if catalog is not None:
                yield catalog

    def _template(self, message: str) -> str:
        if self._language == PSEUDO:
            return _pseudo(message)
        for catalog in self._catalogs():
            text = catalog.lookup(message)
            if text is None:
                continue
            problem = mismatch(message, text)
            if problem is None:
                return text
            self._report_field_problem(message, problem)
            break
        return message

    def _format(self, template: str, message: str, fields: Mapping[str, Any],
                *sources: str) -> str:
        _check_given(sources or (message,), fields)
        if template is message or template == message:
            return _fill(message, fields)
        try:
            return _fill(template, fields)
        except (TypeError, FieldError, AttributeError, KeyError) as exc:
            # The names agreed but their use does not ("{score:d}" given a string): the
            # catalog's fault, so the message shows as written.
            self._report_field_problem(message, f"cannot be filled in ({exc})")
            return _fill(message, fields)

    def _report_field_problem(self, message: str, problem: str) -> None:
        self._report(("fields", self._language, message),
                     f"the {self._language!r} translation of {message!r} {problem}; showing "
                     "the message untranslated")

    def _report(self, key: tuple[str, ...], text: str) -> None:
        if key not in self._reported:
            self._reported.add(key)
            _warn(text)


def _check_given(sources: tuple[str, ...], fields: Mapping[str, Any]) -> None:
    """A field the message uses but the caller did not give is the caller's bug, in every
    language (so it shows in English too, not only once a translation is used)."""
    for source in sources:
        try:
            needed = field_names(source)
        except FieldError as exc:
            raise FieldError(f"the message {source!r}: {exc}") from None
        missing = needed.difference(fields)
        if missing:
            given = ", ".join(sorted(fields)) or "none"
            raise TypeError(f"the message {source!r} needs the field"
                            f"{'s' if len(missing) > 1 else ''} "
                            f"{', '.join(f'{{{name}}}' for name in sorted(missing))} "
                            f"(given: {given})")


def _fill(text: str, fields: Mapping[str, Any]) -> str:
    """`text` with its fields filled in (a `Msg` among them resolves as it is formatted)."""
    if "{" not in text and "}" not in text:
        return text
    try:
        return text.format_map(fields)
    except (IndexError, ValueError) as exc:
        raise FieldError(f"{text!r} cannot be filled in: {exc}") from None


def _pseudo(message: str, *, markup: bool = False) -> str:
    try:
        return pseudolocalize(message, markup=markup or None)
    except FieldError:
        return message  # _fill reports the malformed message itself


def _direction_of(language: str) -> str:
    return "rtl" if language.split("_", 1)[0].split("@", 1)[0] in RTL_LANGUAGES else "ltr"


def _same_language(a: str, b: str) -> bool:
    return a.split("_", 1)[0] == b.split("_", 1)[0]


def _catalog_problems(domain: str, code: str, catalog: Catalog) -> list[str]:
    problems = []
    for message, translation in catalog.entries():
        if isinstance(translation, str):
            problem = mismatch(message, translation)
            if problem:
                problems.append(f"{domain} ({code}): the translation of {message!r} {problem}")
            continue
        # A .mo file keeps a plural entry's msgid_plural only inside its key, which
        # GNUTranslations drops: the forms are checked against the singular's fields
        # (each form may add or leave out the count {n}).
        for index, form in enumerate(translation):
            problem = mismatch(message, form, plural=message)
            if problem:
                problems.append(f"{domain} ({code}): plural form {index} of {message!r} "
                                f"{problem}")
    return problems


default = Localizer()
"""The process's localizer; `guikit.i18n`'s functions use it."""


__all__ = ["PSEUDO", "RTL_LANGUAGES", "SOURCE_LANGUAGE", "Localizer", "Subscription",
           "TranslationWarning", "default"]
