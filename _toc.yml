# Table of contents (Jupyter Book 1, sphinx-external-toc format).
format: jb-book
root: book/intro
# Chapters are numbered, so that figures read "Fig. 6.1" (chapter 6, first figure) and
# are not mistaken for the paper's figure numbers, which the captions quote.
defaults:
  numbered: true
parts:
  - chapters:
      - file: book/reproduction
      - file: book/notation
      - file: book/modelling
      - file: book/uncertainty
      - file: book/hinf_theory
      - file: book/mixed_sensitivity
      - file: book/results
      - file: book/mixed_h2hinf
      - file: book/robustness
      - file: book/beyond
      - file: book/robust_vehicle
      - file: book/reproduce
      - file: book/references
  # The appendix comes last and is not numbered (nor are its pages), so that the chapter
  # numbers, and the figure numbers "Fig. N.M" derived from them, stay as they are.
  - caption: Appendix
    numbered: false
    chapters:
      - file: book/api/index
        subtrees:
          - numbered: false
            sections:
              - file: book/api/base
              - file: book/api/control
              - file: book/api/uncertain
              - file: book/api/vehicle
              - file: book/api/study
              - file: book/api/book
              - file: book/api/cli
