"""Build a notebook from a cell script (book/src/*.py): cells separated by "# %% [markdown]" and "# %%" lines.

A code cell that makes a figure starts with its caption, as MyST-NB cell metadata
(``mystnb.figure``: a numbered figure that ``{numref}`` can point to)::

    # %%
    #| name: fig-hinf-step
    #| caption: Nominal step of the H∞ loop (the paper's Fig. 4).
    #|   Continuation lines are indented.

Usage: python tools/cells_to_notebook.py book/src/NAME.py book/NAME.ipynb
"""

import sys

import nbformat

src, out = sys.argv[1], sys.argv[2]
text = open(src).read()
cells = []
cur, kind, tags = [], None, []


def _figure_options(lines):
    """Split the leading ``#| key: value`` lines (with ``#|   `` continuations) off a code cell."""
    options, key = {}, None
    while lines and lines[0].startswith("#|"):
        line = lines.pop(0)[2:]
        if line.startswith("   ") and key:
            options[key] += " " + line.strip()
            continue
        key, _, value = line.strip().partition(":")
        if key not in ("name", "caption"):
            sys.exit(f"{src}: unknown figure option {key!r} (name, caption)")
        options[key] = value.strip()
    return options, lines


def flush():
    if kind is None:
        return
    body = "\n".join(cur).strip("\n")
    if kind == "md":
        body = "\n".join(
            ln[2:] if ln.startswith("# ") else (ln[1:] if ln.startswith("#") else ln) for ln in body.splitlines()
        )
        cells.append(nbformat.v4.new_markdown_cell(body))
    else:
        figure, lines = _figure_options(body.splitlines())
        c = nbformat.v4.new_code_cell("\n".join(lines).strip("\n"))
        if figure:
            c.metadata["mystnb"] = {"figure": figure}
        if tags:
            c.metadata["tags"] = tags
        cells.append(c)


for line in text.splitlines():
    if line.startswith("# %%"):
        flush()
        cur = []
        kind = "md" if "[markdown]" in line else "code"
        tags = line.split("tags=")[1].split(",") if "tags=" in line else []
        continue
    cur.append(line)
flush()
nb = nbformat.v4.new_notebook(cells=cells)
nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
nb.metadata["language_info"] = {"name": "python"}
nbformat.write(nb, out)
