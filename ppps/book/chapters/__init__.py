"""The wording of the chapters: small functions that turn a chapter's computed results into its sentences.

Each chapter template keeps its prose in markdown cells and brings computed values in with MyST-NB's
``glue``; where the wording depends on the result (a count, which case applies to the design), it
calls one of these functions.  One module per chapter: :mod:`~ppps.book.chapters.geometry`
(chapter 1), :mod:`~ppps.book.chapters.direct_kinematics` (chapter 2),
:mod:`~ppps.book.chapters.singularities` (chapter 3), :mod:`~ppps.book.chapters.orientations`
(chapter 4), :mod:`~ppps.book.chapters.layout` (the atlas profiles) and
:mod:`~ppps.book.chapters.atlas_page` (the atlas).
"""
