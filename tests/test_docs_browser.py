"""The built documentation site as a reader sees it: pages loaded in headless Chromium.

The site is the one ``tests/test_docs.py`` builds (``docs/_ext/sitebuild.py`` shares one
build per source state between the two), served from ``127.0.0.1`` by a thread of this test
and loaded by Debian's Chromium through its chromedriver (selenium, no browser download).
The browser has no network: every request that is not to the local server goes to a
proxy on a closed port and fails, so a CDN asset would be missing (and is also caught by
the static checks below).

Checked: the equations typeset by the bundled MathJax (every ``.math`` element holds
MathJax output, no raw TeX left in the text), every image and notebook figure loaded
(``naturalWidth > 0``), no failed request, search finds the API page of
``exact_mutual_information``, the report page's table with the run's rows and readable
columns, no Sphinx role shown as raw text; and, over every page of the site (parsed, not
rendered), no broken internal link or anchor and no asset from outside.  Screenshots of
the index, an API page, a notebook and the report page are written to
``build/docs_browser/`` (the path is printed and recorded as a property).

Skipped, with the reason, where selenium, Chromium or chromedriver is missing
(``.ci/run`` installs Debian's ``chromium`` and ``chromium-driver`` where it can).
"""

import functools
import html.parser
import http.server
import json
import re
import shutil
import sys
import tempfile
import threading
import time
import urllib.parse
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import sitebuild  # noqa: E402

# the shared build may be running in another worker (or run here, executing notebooks the
# notebook tests have not reached yet): more than the suite's 600 s per test
pytestmark = [pytest.mark.slow, pytest.mark.timeout(1500)]

SHOTS = ROOT / "build" / "docs_browser"
API_PAGE = "api/generated/predinfo_theory.exact_mutual_information.html"
CHROME_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                "--no-first-run", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--window-size=1280,1000",
                # no network: all but loopback (bypassed by Chrome) goes to a closed port
                "--proxy-server=http://127.0.0.1:9"]
# raw TeX a reader would see where MathJax did not run: \( \) \[ \], $$, or a $...$ pair
# holding TeX (a backslash, ^, _ or braces); code, pre and MathJax's output are left out
RAW_TEX = re.compile(r"\\\(|\\\)|\\\[|\\\]|\$\$|\$[^$\n]*[\\^_{}][^$\n]*\$")


def _browser_paths():
    chrome = next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome")
                   if shutil.which(n)), None)
    driver = shutil.which("chromedriver")
    return chrome, driver


@pytest.fixture(scope="module")
def site():
    build = sitebuild.build()
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-6000:]
    return build


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def base_url(site):
    handler = functools.partial(_Quiet, directory=str(site.html))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}/"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="module")
def browser():
    webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")
    from selenium.webdriver.chrome.service import Service

    chrome, driver = _browser_paths()
    if chrome is None or driver is None:
        pytest.skip("no Chromium and chromedriver on PATH (Debian: apt-get install chromium "
                    "chromium-driver)")
    opts = webdriver.ChromeOptions()
    opts.binary_location = chrome
    profile = tempfile.mkdtemp(prefix="chromium-profile-")
    for flag in [*CHROME_FLAGS, f"--user-data-dir={profile}"]:
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(driver), options=opts)
    d.set_page_load_timeout(120)
    d.set_script_timeout(120)
    yield d
    d.quit()
    shutil.rmtree(profile, ignore_errors=True)


# --- the static crawl of every page ---------------------------------------------------

class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs, self.ids = [], set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"])
        if tag == "a" and a.get("name"):
            self.ids.add(a["name"])
        for key in ("href", "src"):
            if a.get(key) and not (tag == "link" and a.get("rel") in ("canonical",)):
                self.refs.append((tag, key, a[key]))


@functools.cache
def _parse(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8"))
    return p


def _external(url: str) -> bool:
    return urllib.parse.urlsplit(url).scheme in ("http", "https") or url.startswith("//")


def test_every_internal_link_and_anchor_resolves_and_no_asset_comes_from_outside(site):
    # the pages (not the theme's templates that Sphinx copies into _static/)
    pages = sorted(p for p in site.html.rglob("*.html") if p.parts[len(site.html.parts)]
                   != "_static")
    assert len(pages) > 50, len(pages)
    broken, outside, checked = [], [], 0
    for page in pages:
        for tag, key, url in _parse(page).refs:
            if _external(url):
                if key == "src" or tag == "link":  # scripts, images, styles must be local
                    outside.append(f"{page.relative_to(site.html)}: <{tag} {key}={url}>")
                continue
            parts = urllib.parse.urlsplit(url)
            if parts.scheme in ("mailto", "data", "javascript") or not (parts.path
                                                                      or parts.fragment):
                continue
            target = (page.parent / urllib.parse.unquote(parts.path)).resolve() \
                if parts.path else page
            if target.is_dir():
                target = target / "index.html"
            checked += 1
            where = f"{page.relative_to(site.html)}: {url}"
            if not target.exists():
                broken.append(where)
            elif parts.fragment and target.suffix == ".html" and \
                    urllib.parse.unquote(parts.fragment) not in _parse(target).ids:
                broken.append(where + " (no such anchor)")
    assert checked > 1000, checked
    assert not broken, f"{len(broken)} broken internal links, e.g. {broken[:20]}"
    assert not outside, f"assets loaded from outside the site: {outside[:20]}"
    # every page with maths loads the bundled MathJax, not a CDN copy
    mathjax = [p for p in pages if 'class="math' in p.read_text(encoding="utf-8")]
    assert len(mathjax) > 10
    for p in mathjax:
        scripts = [u for tag, _, u in _parse(p).refs if tag == "script" and "mathjax" in u]
        assert scripts and all(not _external(u) and (p.parent / u.split("?")[0]).resolve()
                               .exists() for u in scripts), (p, scripts)


# --- what the browser shows -----------------------------------------------------------

_WAIT_MATH_AND_IMAGES = """
const done = arguments[arguments.length - 1];
// the driver may hand over before the page has loaded: wait for its load event first
(document.readyState === "complete" ? Promise.resolve()
 : new Promise(r => window.addEventListener("load", r))).then(() => {
const imgs = Array.from(document.images);
imgs.forEach(i => { i.loading = "eager"; });
const loaded = Promise.all(imgs.map(i => i.complete ? null :
    new Promise(r => { i.addEventListener("load", r); i.addEventListener("error", r); })));
// MathJax (a deferred script) may still be starting: wait for its startup promise
const started = new Promise(r => {
  const t0 = Date.now();
  (function poll() {
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) r(true);
    else if (!document.querySelector(".math") || Date.now() - t0 > 60000) r(false);
    else setTimeout(poll, 100);
  })();
});
const typeset = started.then(ok => ok
    ? MathJax.startup.promise.then(() => "typeset", e => "mathjax error: " + e)
    : (document.querySelector(".math") ? "no MathJax after 60 s ("
       + document.readyState + ", scripts: " + performance.getEntriesByType("resource")
         .filter(e => e.name.includes("mathjax")).map(e => e.name).join(" ") + ")"
       : "no maths"));
Promise.all([loaded, typeset]).then(([_, math]) => {
  const clone = (document.querySelector("main") || document.body).cloneNode(true);
  clone.querySelectorAll("pre, code, script, style, mjx-container, mjx-assistive-mml, "
                         + "textarea, .highlight").forEach(e => e.remove());
  const maths = Array.from(document.querySelectorAll(".math"));
  done({
    math: math,
    n_math: maths.length,
    untypeset: maths.filter(m => !m.querySelector("mjx-container"))
                    .map(m => m.textContent.slice(0, 80)),
    n_mjx: document.querySelectorAll("mjx-container").length,
    // a Sphinx role left as text (e.g. rewritten inside a literal doctest block)
    roles: (document.body.textContent.match(
        /:(ref|func|class|meth|mod|obj|math|doc|data|attr):`[^`]*`/g) || []).slice(0, 5),
    text: clone.innerText,
    images: imgs.map(i => [i.getAttribute("src"), i.naturalWidth]),
    title: document.title,
    href: location.href,
    ready: document.readyState,
    n_elements: document.getElementsByTagName("*").length,
  });
});
});
"""


def _failures(entries) -> list[str]:
    """Requests that failed and uncaught errors in the console (the theme's console.error
    notes and the favicon the site does not have are not failures)."""
    return [e["message"] for e in entries if e["level"] == "SEVERE"
            and ("Failed to load resource" in e["message"] or "Uncaught" in e["message"])
            and "favicon.ico" not in e["message"]]


def _load(browser, url: str) -> dict:
    browser.get(url)
    state = browser.execute_async_script(_WAIT_MATH_AND_IMAGES)
    state["log"] = _failures(browser.get_log("browser"))
    return state


def _shot(browser, name: str) -> Path:
    SHOTS.mkdir(parents=True, exist_ok=True)
    height = browser.execute_script("return document.documentElement.scrollHeight")
    browser.set_window_size(1280, min(max(int(height), 800), 8000))
    path = SHOTS / f"{name}.png"
    browser.save_screenshot(str(path))
    browser.set_window_size(1280, 1000)
    assert path.stat().st_size > 20_000, f"{path}: a blank screenshot?"
    return path


def _pages(site) -> list[str]:
    import nbcache

    nbs = [f"notebooks/{src.stem}.html" for src in nbcache.sources()]
    return ["index.html", "paper.html", "checks.html", "api/index.html", API_PAGE,
            "report/index.html", *nbs]


def test_pages_render_equations_and_figures_offline(browser, site, base_url, record_property):
    t0 = time.perf_counter()
    problems, figures = [], 0
    for rel in _pages(site):
        s = _load(browser, base_url + rel)
        figures += sum(w > 0 for _, w in s["images"])
        if s["n_math"] and s["math"] != "typeset":
            problems.append(f"{rel}: {s['math']}")
        if s["untypeset"]:
            problems.append(f"{rel}: {len(s['untypeset'])} maths not typeset, e.g. "
                            f"{s['untypeset'][:3]}")
        raw = RAW_TEX.findall(s["text"])
        if raw:
            problems.append(f"{rel}: raw TeX in the text {raw[:5]}")
        if s["roles"]:
            problems.append(f"{rel}: roles shown as text {s['roles']}")
        missing = [src for src, w in s["images"] if not w]
        if missing:
            problems.append(f"{rel}: images not loaded {missing}")
        if s["log"]:
            problems.append(f"{rel}: console errors {s['log'][:5]}")
        if rel in ("index.html", "paper.html") or rel.startswith("notebooks/"):
            if not s["n_mjx"]:
                problems.append(f"{rel}: no MathJax output")
    assert not problems, "\n".join(problems)
    assert figures >= len(_pages(site)) - 5, figures  # each notebook has figures
    record_property("docs_browser_pages_seconds", round(time.perf_counter() - t0, 1))


def test_search_finds_the_api_page(browser, base_url):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait

    browser.get(base_url + "search.html?q=exact_mutual_information")
    link = WebDriverWait(browser, 90).until(lambda d: next(
        (a for a in d.find_elements(By.CSS_SELECTOR, "#search-results a")
         if a.get_attribute("href").split("#")[0].endswith(API_PAGE)), None))
    link.click()
    WebDriverWait(browser, 30).until(lambda d: d.current_url.split("#")[0].endswith(API_PAGE))
    assert "exact_mutual_information" in browser.title


def test_report_table_and_screenshots(browser, site, base_url, record_property):
    s = _load(browser, base_url + "report/index.html")
    rows = json.loads((site.report / "results.json").read_text())["checks"]
    cells = browser.execute_script(
        "return Array.from(document.querySelectorAll('table tbody tr'))"
        ".map(r => r.innerText)")
    assert len(cells) >= len(rows), cells
    # the prose columns (claim, derived / measured) are readable, not one word wide
    widths = browser.execute_script(
        "return Array.from(document.querySelectorAll('#rows table thead th'))"
        ".map(h => h.getBoundingClientRect().width)")
    assert len(widths) == 8 and min(widths[4:6]) >= 200, widths
    for r in rows:
        assert any(r["id"] in c for c in cells), r["id"]
    assert not [src for src, w in s["images"] if not w]
    import nbcache

    shots = {"index": "index.html", "api": API_PAGE,
             "notebook": f"notebooks/{nbcache.sources()[0].stem}.html",
             "report": "report/index.html"}
    paths = []
    for name, rel in shots.items():
        _load(browser, base_url + rel)
        paths.append(_shot(browser, name))
    print("docs screenshots:", *paths, sep="\n  ")
    record_property("docs_screenshots", str(SHOTS))
