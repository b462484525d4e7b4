"""Sphinx settings of the course website (built by ``python3 course.py site``; see site/build.py).

The pages are the committed notebooks, read by myst-nb with their saved outputs: nothing is
executed. The theme is furo (MIT), which uses the system's fonts and follows the reader's
light or dark preference, and MathJax comes from this folder's npm package, so that a built
page loads nothing from another host.
"""

project = "geolab"
author = "geolab developers"
copyright = "geolab developers, MIT licence"

extensions = ["myst_nb"]

# The sources are staged by build.py: README as index.md, notebooks/, exercises/, notation.md.
exclude_patterns = ["_build", "**.ipynb_checkpoints"]
root_doc = "index"
# the lessons go from their title (H1) to the notation table (H3): the notebooks' choice
suppress_warnings = ["myst.header"]

# -- notebooks: the saved outputs, never a kernel ---------------------------------------------
nb_execution_mode = "off"
# build.py has already replaced each widget by its saved picture and dropped the notebook's
# widget state; an empty table here also keeps myst-nb from adding its require.js/embed
# scripts, which it would fetch from a CDN.
nb_ipywidgets_js = {}
nb_merge_streams = True

# -- Markdown ---------------------------------------------------------------------------------
myst_enable_extensions = ["dollarmath", "amsmath"]
# the README's "#for-instructors-…" links and the hints' links to lesson sections
myst_heading_anchors = 4

# -- mathematics: MathJax 3 from npm, copied into _static/mathjax by build.py -----------------
mathjax_path = "mathjax/tex-mml-chtml.js"
mathjax3_config = {"tex": {"inlineMath": [["\\(", "\\)"]], "displayMath": [["\\[", "\\]"]]}}

# -- HTML -------------------------------------------------------------------------------------
html_theme = "furo"
html_title = "geolab: geometric modeling, step by step"
html_static_path = ["_static"]
html_css_files = ["geolab.css"]
html_copy_source = False
html_show_sourcelink = False
# furo's light/dark switch follows prefers-color-scheme by default ("auto")
pygments_style = "default"
pygments_dark_style = "monokai"
