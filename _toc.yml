# Table of contents (Jupyter Book 1, sphinx-external-toc format).
format: jb-book
root: book/intro
chapters:
  - file: book/notation
  - file: book/modelling
  - file: book/uncertainty
  - file: book/hinf_theory
  - file: book/mixed_sensitivity
  - file: book/results
  - file: book/mixed_h2hinf
  - file: book/robustness
  - file: book/beyond
  - file: book/reproduction
  - file: book/references
