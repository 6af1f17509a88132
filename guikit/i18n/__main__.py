"""``python -m guikit.i18n extract|init|update|compile|check``: the catalog tools (see tools.py).

The demo's catalogs, from the checkout's root::

    python -m guikit.i18n extract --domain demo --folder demo/data/locale demo states
    python -m guikit.i18n update  --domain demo --folder demo/data/locale
    # translate the new entries in demo/data/locale/<lang>/LC_MESSAGES/demo.po
    python -m guikit.i18n compile --domain demo --folder demo/data/locale
    python -m guikit.i18n check   --domain demo --folder demo/data/locale demo states
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from guikit.i18n import tools


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m guikit.i18n", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=("extract", "init", "update", "compile", "check"))
    parser.add_argument("args", nargs="*", help="extract/check: the source folders; init: the "
                        "language codes")
    parser.add_argument("--domain", required=True, help="the catalogs' name (demo.po)")
    parser.add_argument("--folder", required=True, type=Path,
                        help="where <domain>.pot and <lang>/LC_MESSAGES/ lie")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run one command; 0 when it succeeded (check: when no problem was found)."""
    options = _parser().parse_intermixed_args(argv)
    layout = tools.Layout(options.folder, options.domain)
    command = options.command
    if command in ("extract", "check") and not options.args:
        print(f"{command} needs the source folders to scan", file=sys.stderr)
        return 2
    if command == "extract":
        changed = tools.write_template(layout, options.args)
        print(f"{layout.template}: {'written' if changed else 'unchanged'}")
    elif command == "init":
        for language in options.args:
            print(f"{tools.init_language(layout, language)}: started")
    elif command == "update":
        for path in tools.update(layout):
            print(f"{path}: updated")
    elif command == "compile":
        for path in tools.compile_all(layout):
            print(f"{path}: compiled")
    else:
        problems = tools.check(layout, options.args)
        for problem in problems:
            print(problem)
        print(f"{len(problems)} problem(s) in {layout.folder} ({layout.domain})")
        return 1 if problems else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
