"""The bibliography's style (a Sphinx extension listed in ``_config.yml``; ``bibtex_default_style: ppps``).

pybtex's ``plain`` style, with two changes a reader of the references page expects:

- a title is printed as the entry writes it: ``plain`` lowercases every word of a title but the
  first ("Jupyter book", "Self-motion of the 3-PPPS parallel robot with delta-shaped base"), unless
  each word is braced in ``book/references.bib``;
- an author list that ends in ``and others`` (a work whose co-authors could not be checked) ends in
  "et al.", not in the words "and others": in the list of references (:class:`Style`) and in the
  author-year labels of the text (:class:`CitedNames`, the reference style ``ppps`` that
  ``bibtex_reference_style`` names: "Caro et al., 2012", not "Caro and others, 2012");
- the list is sorted by the authors' names as printed (:class:`Sorting`): an organisation written in
  braces (``{The Singular team}``) takes its place in the alphabet, not after every person.

Examples
--------
>>> from pybtex.database import Entry, Person
>>> entry = Entry("misc", fields={"title": "Working Modes of the {Agile} Eye", "year": "2012"},
...               persons={"author": [Person("Caro, Stéphane"), Person("others")]})
>>> Style().format_entry("caro", entry).text.render_as("text")
'Stéphane Caro et al. Working Modes of the Agile Eye. 2012.'
"""
from __future__ import annotations

from pybtex.plugin import register_plugin
from pybtex.style.formatting.plain import Style as _Plain
from pybtex.style.sorting.author_year_title import SortingStyle as _AuthorYearTitle
from dataclasses import dataclass, field as dataclass_field

from pybtex.richtext import Text
from pybtex.style.template import FieldIsMissing, field, first_of, join, node, optional, sentence, tag
from sphinxcontrib.bibtex.plugin import register_plugin as register_reference_style
from sphinxcontrib.bibtex.style.referencing import PersonStyle
from sphinxcontrib.bibtex.style.referencing.author_year import AuthorYearReferenceStyle
from sphinxcontrib.bibtex.style.template import join as join_et_al

__all__ = ["Style", "Sorting", "CitedNames", "ReferenceStyle", "setup"]

#: the name ``_config.yml`` gives the style (``bibtex_default_style``)
STYLE_NAME = "ppps"


@node
def _names_et_al(children, context, role, **kwargs):
    """The persons of ``role`` joined as pybtex's ``names`` joins them, a final "others" written "et al."."""
    if children:
        raise ValueError(children)
    persons = list(context["entry"].persons.get(role, []))
    style = context["style"]
    others = bool(persons) and str(persons[-1]) == "others"
    named = [style.format_name(person, style.abbreviate_names) for person in (persons[:-1] if others else persons)]
    text = join(**kwargs)[named].format_data(context)
    return join(sep=" ")[text, "et al."].format_data(context) if others else text


class Sorting(_AuthorYearTitle):
    """pybtex's author-year-title order, the braces that keep an organisation's name whole ignored.

    Examples
    --------
    >>> from pybtex.database import Person
    >>> sorted(["{The Singular team}", "Zein, Mazen", "Chen, Chao"], key=lambda n: Sorting().person_key(Person(n)))
    ['Chen, Chao', '{The Singular team}', 'Zein, Mazen']
    """

    def person_key(self, person):
        return super().person_key(person).replace("{", "").replace("}", "")


class Style(_Plain):
    """``plain``, with titles as written, "et al." for an author list that ends in ``others``, and the
    entries in :class:`Sorting`'s order."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.sorting_style = Sorting()
        self.sort = self.sorting_style.sort

    def format_names(self, role, as_sentence=True):
        formatted = _names_et_al(role, sep=", ", sep2=" and ", last_sep=", and ")
        return sentence[formatted] if as_sentence else formatted

    def format_title(self, e, which_field, as_sentence=True):
        formatted = field(which_field)
        return sentence[formatted] if as_sentence else formatted


@node
def _cited_names(children, data, role, **kwargs):
    """The persons of ``role`` as a label in the text names them: sphinxcontrib-bibtex's ``names``, with
    a final "others" dropped from the list and written as the abbreviation (``other``, "et al.")."""
    if children:
        raise ValueError(children)
    try:
        persons = list(data["entry"].persons[role])
    except KeyError:
        raise FieldIsMissing(role, data["entry"]) from None
    person = data["style"].person
    others = bool(persons) and str(persons[-1]) == "others"
    named = [person.style_plugin.format(p, person.abbreviate) for p in (persons[:-1] if others else persons)]
    text = join_et_al(**kwargs)[named].format_data(data)
    abbreviated = kwargs.get("other") is not None and len(named) > 2  # join wrote "First et al." already
    return Text(text, kwargs.get("other") or person.other) if others and not abbreviated else text


@dataclass
class CitedNames(PersonStyle):
    """The authors in a citation label (sphinxcontrib-bibtex's person style), "others" read as "et al."."""

    def names(self, role, full):
        return _cited_names(role=role, sep=self.sep, sep2=self.sep2, last_sep=self.last_sep,
                            other=None if full else self.other)

    def author_or_editor_or_title(self, full):
        options = dict(sep=self.sep, sep2=self.sep2, last_sep=self.last_sep, other=None if full else self.other)
        return first_of[optional[_cited_names("author", **options)], optional[_cited_names("editor", **options)],
                        tag("em")[field("title")]]


@dataclass
class ReferenceStyle(AuthorYearReferenceStyle):
    """Author-year citations in the text, their authors as :class:`CitedNames` writes them.

    Examples
    --------
    >>> from pybtex.database import Entry, Person
    >>> entry = Entry("misc", fields={"year": "2012"}, persons={"author": [Person("Caro, S."), Person("others")]})
    >>> style = ReferenceStyle()
    >>> _cited_names("author", sep=", ", sep2=" and ", other=style.person.other).format_data(
    ...     {"entry": entry, "style": style}).render_as("text")
    'Caro et al.'
    """

    person: PersonStyle = dataclass_field(default_factory=CitedNames)


def setup(app):
    """Register :class:`Style` with pybtex and :class:`ReferenceStyle` with sphinxcontrib-bibtex, both
    under :data:`STYLE_NAME` (Sphinx calls this when it loads the extension)."""
    register_plugin("pybtex.style.formatting", STYLE_NAME, Style)
    register_reference_style("sphinxcontrib.bibtex.style.referencing", STYLE_NAME, ReferenceStyle)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
