# %% [markdown]
# # Reproduce this study
#
# Everything this book shows is computed from the repository it is built from: the library
# `auvlib/` (models, weights, synthesis, analysis, simulation, the book's tables and figures),
# the paper's inputs and reported values in `data/`, the chapters in `book/` (each written as a
# cell script in `book/src/`) and the tests. This page says how to rebuild the book, how to check
# it, and how to re-run the study for other parameters.
#
# ## Install, build and check: two commands
#
# On Linux with Python 3.11 and `make`, from the repository's root:
#
# ```sh
# make book   # the environment, then the book: _build/html/index.html
# make test   # lint, the notebooks against their stored outputs, the book with -W,
#             # the unit tests and doctests, and every page in a headless browser
# ```
#
# Both first create the environment: a virtual environment `.venv` from the pinned
# `requirements.lock` (packages from PyPI) and a local MathJax from `package-lock.json` (npm).
# What is not a Python or npm package (Node.js and npm for MathJax and, for the tests, Debian's
# Chromium) is installed with `apt-get` when it is missing and you are root; otherwise one line
# names the packages to install. After that nothing needs the network: the pages load no script,
# font or image from another host.
#
# How long they take, on a two-core machine: a first `make book` executes every chapter, several
# minutes, most of them the nonlinear Monte Carlo of the chapter
# {doc}`Robust performance on the vehicle <robust_vehicle>`; a `make book` with nothing changed,
# seconds. `make test` from a fresh clone takes about a quarter of an hour. Open
# `_build/html/index.html` in a browser, or serve the folder:
#
# ```sh
# .venv/bin/python -m http.server -d _build/html 8000 --bind 127.0.0.1
# ```
#
# The notebooks print each number only to the digits every processor computes alike, so the stored
# outputs compare equal on any machine. A developer can check that under three more OpenBLAS
# kernels (about fifteen minutes each):
#
# ```sh
# make test-portable   # or PORTABLE_KERNELS="Haswell Sandybridge" for some of them
# ```
#
# ## The parameters a reader may change
#
# The design chapters share six parameters. Their defaults are the paper's weights (eq. 18) and
# speed (eq. 11), the study's back-off and a fin travel typical of a small vehicle, read from
# `data/weights.json`:

# %% tags=hide-input
from auvlib.book import parameter_table, styled

styled(parameter_table(), wrap=("Meaning",))

# %% [markdown]
# A weight is an expression in $s$ (`^` or `**` for powers) or a number. Each value is checked
# before anything is computed: a weight must be proper and stable, and $W_1 S$ and $W_3 T$
# realisable on the integrating plant; the speed positive and within the model's range; the
# back-off at least 1; the fin travel in (0, 90] degrees. A bad value stops with one line that
# names the parameter and says what is wrong.
#
# ## One design from the command line
#
# ```sh
# .venv/bin/python -m auvlib design --json             # the paper's H∞ design, verified
# .venv/bin/python -m auvlib design --W2 0.01 --speed 2 --json      # another design
# .venv/bin/python -m auvlib design --method h2 --json # the LQG (H2) design
# .venv/bin/python -m auvlib design --export K.json    # the controller as {A, B, C, D}
# ```
#
# Each of these returns in about a second; the JSON has $\gamma_\mathrm{opt}$, $\gamma$, the closed-loop
# norms and the verification of the controller on the exact plant. The other subcommands
# (`--help` lists their options):
#
# ```sh
# # the reproduction table, and the Section 6 box: seconds each
# .venv/bin/python -m auvlib reproduce
# .venv/bin/python -m auvlib robust --samples 2000 --json
# # 1000 verified designs over a grid of weights: tens of seconds
# .venv/bin/python -m auvlib sweep --W1-scale 0.25:4:40:log --W2 0.0003:0.03:25:log \
#     --out space.csv
# # one depth change on the nonlinear REMUS 100, and the Monte Carlo over its box
# .venv/bin/python -m auvlib simulate --autopilot study --speed 1 --step 10 --json
# .venv/bin/python -m auvlib simulate --samples 1000 --workers 2 --json
# ```
#
# ## One chapter for other parameters (papermill)
#
# Every chapter whose content depends on the design has the same cell tagged `parameters`, so
# papermill can execute it with other values; the executed notebook is written beside it:
#
# ```sh
# .venv/bin/papermill book/results.ipynb out.ipynb -p W2 0.01 --cwd book
# ```
#
# ## The whole book for other parameters
#
# ```sh
# make rerun NAME=w2 W2=0.01             # also W1=… W3=… SPEED=… BACKOFF=… FIN_LIMIT=…
# make rerun NAME=mine PARAMS=mine.json  # a JSON object with some of the six parameters
# ```
#
# The parameters are checked first, with the command line's messages. The design chapters, and a
# page comparing this design with the paper's, are executed into `_build/rerun/NAME/`, the other
# chapters copied, and a second book is built at `_build/rerun/NAME/html/index.html`, each page
# with a banner naming what differs from the paper's parameters; the same browser check as the main
# book's opens every page. The main book is not touched. A variant takes about a minute, plus half a
# minute for its browser check.
