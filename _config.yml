# Jupyter Book 1 configuration. Build with `make book` (see Makefile), never by hand:
# the Makefile prepares the local MathJax copy and invalidates the execution cache
# when auvlib/ or data/ change.
#
# Offline policy: the built HTML must not make a single request outside the book.
#   * MathJax is served from _static/mathjax/ (copied from node_modules by `make mathjax`),
#     not from the jsDelivr CDN that Sphinx uses by default.
#   * No launch buttons (Binder/JupyterHub/Colab/Deepnote/Thebe), no repository buttons,
#     no analytics, no comments (hypothesis/utterances).
#   * nb_ipywidgets_js is emptied so myst-nb never injects require.js / embed-amd.js from
#     cdnjs/jsDelivr, even if a notebook stores widget state.
#   * No intersphinx_mapping (it would download objects.inv at build time).
#   * _ext/offline_assets.py turns any external <script>/<link> into a build warning
#     (fatal under -W). tests_browser/ checks the rendered pages in headless Chromium.

title: "Robust H∞ depth control of an AUV — a reproducible study"
author: "The reproducible-study authors"
copyright: "2026"
logo: ""

only_build_toc_files: true
exclude_patterns:
  - _build
  - .venv
  - node_modules
  - README.md
  - tests
  - tests_browser
  - benchmarks
  - auvlib
  - data
  - _ext
  - _static
  - .ci
  - "**/.ipynb_checkpoints"
  - .pytest_cache
  - .ruff_cache

execute:
  execute_notebooks: cache   # cache lives in _build/.jupyter_cache (cleared by make on auvlib/data change)
  timeout: 300
  allow_errors: false
  raise_on_error: true
  stderr_output: show

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - linkify
    - substitution
  myst_dmath_double_inline: true

html:
  favicon: ""
  use_edit_page_button: false
  use_repository_button: false
  use_issues_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  baseurl: ""
  extra_footer: ""
  announcement: ""
  analytics:
    google_analytics_id: ""
    plausible_analytics_domain: ""
  comments:
    hypothesis: false
    utterances: false

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""
  deepnote_url: ""

repository:
  url: ""
  path_to_book: ""
  branch: main

latex:
  latex_engine: pdflatex

# Bibliography: sphinxcontrib-bibtex (pinned in requirements.lock); cited with {cite}`key`.
bibtex_bibfiles:
  - book/references.bib

# The appendix "API reference" (book/api/) is built from the docstrings of auvlib: autodoc
# and autosummary, numpydoc for the docstrings' sections; _ext/api_reference.py fits the
# generated pages (book/api/generated/, written at build time, git-ignored) to the toc.
sphinx:
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.autosummary
    - numpydoc
  local_extensions:
    offline_assets: _ext
    api_reference: _ext
    bibliography_style: _ext
  config:
    # Served from _build/html/_static/mathjax/ (relative paths are resolved against _static/).
    mathjax_path: mathjax/tex-chtml.js
    html_static_path: ["_static"]
    # _static/study.css: code at 88 columns and tables that fit the content column.
    html_css_files: ["study.css"]
    nb_ipywidgets_js: {}
    nb_merge_streams: true
    # Markdown outputs (Markdown(...) in a cell) are MyST, so {ref} and {numref} work in them.
    nb_render_markdown_format: myst
    numfig: true
    bibtex_reference_style: author_year
    # _ext/bibliography_style.py: the list's labels read as the citations do ("Fossen, 2011")
    bibtex_default_style: study
    # --- API reference (book/api/)
    templates_path: ["_ext/templates"]
    autosummary_generate: true
    autosummary_generate_overwrite: true
    autodoc_default_options:
      member-order: bysource
    # A default is shown as written (DEFAULT_BACKOFF), not as its value.
    autodoc_preserve_defaults: true
    autodoc_typehints: signature
    # hinf_design(G=None, ...), not auvlib.control.hinf_design(G=None, ...)
    add_module_names: false
    # A class's page documents its methods and properties itself (autodoc's :members: in
    # _ext/templates/autosummary/class.rst); numpydoc's member tables would link to pages of
    # their own for every method.
    numpydoc_show_class_members: false
    numpydoc_class_members_toctree: false
    # The types in Parameters / Returns are text; the signature's annotations are links.
    numpydoc_xref_param_type: false
    # No intersphinx (it would download objects.inv): a reference to another package's
    # object cannot resolve. Those packages (and the standard-library modules that the
    # signatures and base classes name) are ignored by name; a reference to an auvlib
    # name that does not resolve stays an error.
    nitpick_ignore_regex:
      - ["py:.*", "(numpy|np|scipy|pandas|pd|control|ct|matplotlib|mpl|plt|cvxpy|cp|numba|slycot|clarabel|distributed|dask|tqdm|threadpoolctl)(\\..*)?"]
      - ["py:.*", "(enum|pathlib|collections|numbers)\\..*"]
