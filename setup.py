"""Package layout: guikit, plus the demo installed under a guikit-prefixed name.

The repository keeps the demo's `demo/` and `states/` as top-level folders (so
`python -m demo` runs from a checkout), but a wheel must not put generic
top-level names such as `demo` or `states` into site-packages: they would clash
with other projects and with a user's own `states.py`. So demo/ installs as
`guikit_demo` and states/ as `guikit_demo.states`. Everything else is in
pyproject.toml; this file only computes the package list, which pyproject's
static tables cannot do for renamed folders.
"""

from setuptools import find_packages, setup

DEMO_FOLDERS = {"guikit_demo": "demo", "guikit_demo.states": "states"}


def packages() -> list[str]:
    """guikit and its subpackages, then the demo's packages under their installed names."""
    found = find_packages(include=["guikit", "guikit.*"])
    for name, folder in DEMO_FOLDERS.items():
        found.append(name)
        found.extend(f"{name}.{sub}" for sub in find_packages(folder)
                     if f"{name}.{sub}" not in DEMO_FOLDERS)
    return found


setup(packages=packages(), package_dir=DEMO_FOLDERS)
