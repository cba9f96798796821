"""Correct the "[docs]" links of the highlighted source pages (``sphinx.ext.viewcode``).

viewcode keeps one documented module name per *defining* module (the first page that
documented one of its objects) and builds every back link of that module's source page as
``<page>#<that name>.<object>``.  Here objects of one module are documented under different
names (``predinfo_theory.closed_form.mi_gaussian`` as ``predinfo_theory.mi_gaussian``, an
``information._core`` class as ``predinfo_theory.information.Estimator``), so those links
pointed at anchors that do not exist (42 of them, found by ``tests/test_docs_browser.py``'s
crawl).  This extension records, for each object, the module it is documented under on the
page viewcode links to, and rewrites the back links of each source page to those anchors.
May import: sphinx.
"""

from __future__ import annotations

from sphinx import addnodes
from sphinx.ext.viewcode import OUTPUT_DIRNAME, _get_full_modname

_KEY = "_viewcodelinks"


def _docname(env) -> str:
    current = getattr(env, "current_document", None)  # Sphinx >= 8.2
    return current.docname if current is not None else env.docname


def _record(app, doctree) -> None:
    env = app.env
    table = env.__dict__.setdefault(_KEY, {})
    for objnode in doctree.findall(addnodes.desc):
        if objnode.get("domain") != "py":
            continue
        for sig in objnode:
            if not isinstance(sig, addnodes.desc_signature) or not sig.get("module"):
                continue
            documented, fullname = sig["module"], sig.get("fullname")
            defining = _get_full_modname(documented, fullname) or documented
            anchor = sig["ids"][0] if sig.get("ids") else f"{documented}.{fullname}"
            # the last page wins, as in viewcode's own table of used names
            table[(defining, fullname)] = (_docname(env), anchor)


def _purge(app, env, docname) -> None:
    table = env.__dict__.get(_KEY, {})
    for k in [k for k, (doc, _) in table.items() if doc == docname]:
        del table[k]


def _merge(app, env, docnames, other) -> None:
    env.__dict__.setdefault(_KEY, {}).update(other.__dict__.get(_KEY, {}))


def _fix(app, pagename, templatename, context, doctree) -> None:
    prefix = OUTPUT_DIRNAME + "/"
    if not pagename.startswith(prefix) or "body" not in context:
        return
    modname = pagename[len(prefix):].replace("/", ".")
    entry = getattr(app.env, "_viewcode_modules", {}).get(modname)
    if not entry:
        return
    _, _, used, refname = entry
    table = app.env.__dict__.get(_KEY, {})
    body = context["body"]
    for name, docname in used.items():
        _, anchor = table.get((modname, name), (docname, f"{refname}.{name}"))
        if anchor != f"{refname}.{name}":
            uri = app.builder.get_relative_uri(pagename, docname)
            body = body.replace(f'href="{uri}#{refname}.{name}"', f'href="{uri}#{anchor}"')
    context["body"] = body


def setup(app):
    app.setup_extension("sphinx.ext.viewcode")
    app.connect("doctree-read", _record, priority=600)
    app.connect("env-purge-doc", _purge)
    app.connect("env-merge-info", _merge)
    app.connect("html-page-context", _fix)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
