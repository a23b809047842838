# Jupyter Book 1.x configuration of the 3-PPPS self-motion study.
# Pages live in book/; paths below are relative to book/.
title: "Self-motion of the 3-PPPS robot: a reproducible study"
author: "The 3-PPPS study contributors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: ["_build", "**.ipynb_checkpoints", "*.records.json"]

execute:
  # papermill has already executed every notebook (python -m ppps.book); never re-execute here.
  execute_notebooks: "off"

bibtex_bibfiles:
  - references.bib

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution
    - attrs_inline   # [exact]{.ppps-badge}: verdicts as styled words in the ledger and key results

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: false
  home_page_in_navbar: false   # the sidebar's title already links to the introduction: the title once
  favicon: "_static/favicon.png"
  extra_footer: "Re-derivation of arXiv:1806.03951 with open tools. Built by <code>python -m ppps.book</code>."

launch_buttons:
  notebook_interface: ""
  binderhub_url: ""
  colab_url: ""
  thebe: false

latex:
  use_jupyterbook_latex: false

# The repository's address: the one place it is set (header, footer, rerun boxes, PDF title page;
# tests/test_pdf.py checks the citation files against it).  The address below is a placeholder until
# the study is published on a forge: set it to the real repository before a release or deposit.
repository:
  url: https://github.com/3ppps-study/3ppps-self-motion
  branch: main

sphinx:
  extra_extensions:
    - sphinx-mathjax-offline
    - ppps.book.sphinx_offline   # drops sphinx-thebe's CDN script (live code is off; the book reads offline)
    - ppps.book.sphinx_bibstyle  # the bibliography's style (titles as written, 'et al.')
    - ppps.book.sphinx_cache     # highlighted code blocks and the API page's autodoc text kept between builds (_build/.cache)
    - sphinx.ext.autodoc         # the API reference (book/api.rst) from the docstrings
    - sphinx.ext.napoleon        # ... written in the NumPy style
    - sphinx.ext.viewcode        # ... with the source of each function
    - ppps.book.site             # header links (PDF, repository), footer authors, plotly.js for the 3-D views
    - ppps.book.provenance       # under each figure and table: the ppps function and notebook cell; rerun boxes
  recursive_update: true    # merge html_context below into Jupyter Book's settings, not replace them
  config:
    html_context:
      default_mode: light   # without it the theme logs "Got invalid theme mode" on a first visit
    html_theme_options:
      navbar_persistent: []   # the theme's top bar adds a second search box; the sidebar's one is kept
    numfig: true
    numfig_format:
      figure: "Figure %s"
      table: "Table %s"
    math_numfig: true
    bibtex_reference_style: ppps   # ppps.book.sphinx_bibstyle: author-year, 'Caro et al.' for an author list ending in 'and others'
    bibtex_default_style: ppps   # ppps.book.sphinx_bibstyle: plain, with titles as written and 'et al.'
    nb_output_stderr: remove-warn
    nb_render_markdown_format: myst
    html_last_updated_fmt: ""
    suppress_warnings: []
    autodoc_member_order: bysource
    toc_object_entries: false   # the API's functions are not sections: the sidebar of every page stays small
    autodoc_typehints: none
    autodoc_default_options: {members: true, undoc-members: true, no-value: true}
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_rtype: false
    napoleon_use_ivar: true   # dataclass fields once (autodoc), not again from the Attributes section
    nitpick_ignore_regex: [["py:class", "(?!ppps\\.).*"], ["py:obj", "(?!ppps\\.).*"], ["py:exc", ".*"], ["py:data", "(?!ppps\\.).*"]]
