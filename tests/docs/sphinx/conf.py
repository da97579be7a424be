# The README's Sphinx recipe (tests/docs/sphinx.test.mjs): the element files in
# _static/flexlab/ (make embed-dist), loaded as a module on every page by html_js_files.
project = "Flexlab course notes"
html_theme = "furo"  # the test also builds with -D html_theme=alabaster (light only)
html_static_path = ["_static"]  # prepare() puts the element files in _static/flexlab/
html_js_files = [("flexlab/flexlab-view.js", {"type": "module"})]
html_favicon = "favicon.svg"  # (else the browser asks for /favicon.ico: a 404 in the test)
exclude_patterns = ["_build", "node_modules"]
