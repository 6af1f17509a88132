# The documentation site: MkDocs with Material for MkDocs, the API reference made by
# mkdocstrings-python from the docstrings (docs/hooks/reference.py writes its pages and
# fails a strict build on a public name with no docstring). Build: pip install -e ".[docs]"
# && mkdocs build --strict (CI does); preview: mkdocs serve. docs/about.md says why MkDocs.
site_name: guikit
site_description: A retained-mode game GUI framework for Python on SDL2 and OpenGL
site_url: https://guikit.readthedocs.io/
repo_url: https://github.com/guikit/guikit
edit_uri: edit/main/docs/
docs_dir: docs
site_dir: build/site
strict: true

exclude_docs: |
  hooks/

hooks:
  - docs/hooks/reference.py

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: slate
      primary: amber
      accent: amber
      toggle: {icon: material/brightness-4, name: Light theme}
    - scheme: default
      primary: amber
      accent: amber
      toggle: {icon: material/brightness-7, name: Dark theme}

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

plugins:
  - search
  - autorefs
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: google
            # guikit's docstrings give several parameters one line ("x, y: the position"),
            # which griffe reads as one unknown name: its two warnings for that are off.
            docstring_options:
              warn_unknown_params: false
              warn_missing_types: false
            show_source: false
            members_order: source
            merge_init_into_class: true
            separate_signature: true
            show_signature_annotations: true
            signature_crossrefs: true
            show_root_heading: true
            show_root_full_path: false
            show_symbol_type_heading: true
            show_symbol_type_toc: true
            filters: ["!^_"]

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Guides:
      - How the GUI fits together: architecture.md
      - Widgets: widgets.md
      - Layout: layout.md
      - Focus and input: focus-and-input.md
      - Rendering: rendering.md
      - Themes: themes.md
      - Text: text.md
      - Translations and right to left: i18n.md
      - The state stack: states.md
      - Motion, transitions, windows and drag-and-drop: motion.md
      - Embedding: embedding.md
      - Testing: testing.md
      - The SSAO scene: ssao.md
      - The baker: bake.md
      - Robustness: robustness.md
      - Accessibility: accessibility.md
  - Writing a widget: writing-a-widget.md
  - Gallery: gallery.md
  - API reference: reference/index.md
  - Changelog: changelog.md
  - About these docs: about.md
