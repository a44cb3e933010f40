"""The bibliography's labels in the form the citations take.

The chapters cite by author and year (``bibtex_reference_style: author_year``: "[Fossen,
2011]"), but pybtex's styles label the list by number or by an abbreviation ("[Fos11]"), so
a reader could not match a citation to its entry at a glance. This extension registers the
formatting style ``study`` (pybtex's ``plain``, sorted by author and year) whose labels are
the citations' own text: the surname for one author, "A and B" for two, "A et al." for more,
then the year; two entries with the same label get "a", "b" after the year.
"""

from __future__ import annotations

from collections import Counter

from pybtex.plugin import register_plugin
from pybtex.style.formatting.plain import Style as Plain
from pybtex.style.labels import BaseLabelStyle


def _surname(person) -> str:
    return " ".join(person.last_names).replace("{", "").replace("}", "")


def author_year_label(entry) -> str:
    """ "Surname, year" as the author_year citations print it."""
    persons = entry.persons.get("author") or entry.persons.get("editor") or []
    names = [_surname(p) for p in persons]
    if not names:
        who = entry.fields.get("title", entry.key)
    elif len(names) == 1:
        who = names[0]
    elif len(names) == 2:
        who = f"{names[0]} and {names[1]}"
    else:
        who = f"{names[0]} et al."
    return f"{who}, {entry.fields.get('year', 'n.d.')}"


class AuthorYearLabels(BaseLabelStyle):
    def format_labels(self, sorted_entries):
        entries = list(sorted_entries)
        labels = [author_year_label(e) for e in entries]
        count, seen = Counter(labels), Counter()
        for label in labels:
            if count[label] > 1:
                seen[label] += 1
                label = f"{label}{'abcdefghijklmnopqrstuvwxyz'[seen[label] - 1]}"
            yield label


class StudyStyle(Plain):
    default_label_style = AuthorYearLabels
    default_sorting_style = "author_year_title"


def setup(app):
    register_plugin("pybtex.style.formatting", "study", StudyStyle)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
