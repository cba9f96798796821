"""The built wheel is complete: installed into a fresh venv it runs checks and a notebook.

``python -m build`` makes the sdist and, from the unpacked sdist, the wheel (so both are
exercised).  The wheel is installed, without dependencies and not editable, into a new
virtual environment whose third-party packages come from the running environment by a
path line in a ``.pth`` file: such a line adds the directory but does not run the
``.pth`` files inside it, so the editable-install finder of the development environment
(``__editable__...pth``) stays inactive and ``import predinfo_theory`` can only find the
wheel.  Then, from a directory outside the repository, ``predinfo check --only eq9,eq25``
and notebook 01 must run, and the test asserts that ``predinfo_theory.__file__`` lies in
the new venv.
"""

import json
import os
import shutil
import site
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

import build  # noqa: E402,F401  (test dependencies: the builder and the notebook runner)
import nbclient  # noqa: E402,F401


def _run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)
    assert r.returncode == 0, f"{cmd}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r


@pytest.mark.slow
def test_wheel_installs_and_runs_outside_the_repo(tmp_path):
    dist = tmp_path / "dist"
    _run([sys.executable, "-m", "build", "--no-isolation", "--outdir", str(dist), str(ROOT)])
    wheels, sdists = list(dist.glob("*.whl")), list(dist.glob("*.tar.gz"))
    assert len(wheels) == 1 and len(sdists) == 1, list(dist.iterdir())

    import predinfo_theory

    assert f"-{predinfo_theory.__version__}-" in wheels[0].name
    # the MIT licence text ships in both (sdist: MANIFEST.in; wheel: dist-info, by
    # setuptools' default license-files patterns)
    licence = (ROOT / "LICENSE").read_text()
    assert licence.startswith("MIT License") and "2026 The predinfo_theory developers" in licence
    with tarfile.open(sdists[0]) as tar:
        top = sdists[0].name.removesuffix(".tar.gz")
        assert tar.extractfile(f"{top}/LICENSE").read().decode() == licence
    with zipfile.ZipFile(wheels[0]) as whl:
        found = [n for n in whl.namelist() if ".dist-info/" in n and n.endswith("LICENSE")]
        assert len(found) == 1, whl.namelist()
        assert whl.read(found[0]).decode() == licence
        meta = whl.read(next(n for n in whl.namelist() if n.endswith(".dist-info/METADATA")))
        assert b"License: MIT" in meta

    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    py = venv / "bin" / "python"
    purelib = Path(_run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()"
                         "['purelib'])"]).stdout.strip())
    outer = [p for p in {*site.getsitepackages(), sysconfig.get_paths()["purelib"]}
             if Path(p).is_dir()]
    (purelib / "_outer_env.pth").write_text("\n".join(outer) + "\n")

    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env["MPLBACKEND"] = "Agg"
    _run([str(py), "-m", "pip", "install", "--no-deps", "--no-index", "--ignore-installed",
          "--no-compile", "-q", str(wheels[0])], env=env, cwd=tmp_path)

    work = tmp_path / "elsewhere"
    work.mkdir()
    where = _run([str(py), "-c", "import predinfo_theory, paper_checks; "
                  "print(predinfo_theory.__file__); print(paper_checks.__file__); "
                  "print(predinfo_theory.__version__)"], env=env, cwd=work).stdout.split()
    assert all(Path(p).is_relative_to(purelib) for p in where[:2]), where
    assert where[2] == predinfo_theory.__version__

    predinfo = venv / "bin" / "predinfo"
    r = _run([str(predinfo), "check", "--quick", "--only", "eq9,eq25", "--no-progress"],
             env=env, cwd=work)
    assert "summary:" in r.stdout and "eq25" in r.stdout, r.stdout
    rows = json.loads((work / "build" / "paper_checks" / "results.json").read_text())["checks"]
    assert rows and {r["id"].split(".")[0] for r in rows} == {"eq9", "eq25"}
    assert not [r["id"] for r in rows if r["status"] == "failed"]
    assert all(r["source"].startswith("paper_checks/") for r in rows), rows[0]["source"]

    nb = work / "01_sensorimotor_loop.ipynb"
    shutil.copy(ROOT / "notebooks" / nb.name, nb)
    code = (
        "import nbformat, nbclient, sys\n"
        f"nb = nbformat.read({str(nb)!r}, as_version=4)\n"
        "nb.cells.append(nbformat.v4.new_code_cell("
        "'import predinfo_theory, sys; print(predinfo_theory.__file__)')) \n"
        "nbclient.NotebookClient(nb, timeout=300, kernel_name='python3').execute()\n"
        "print(nb.cells[-1].outputs[0]['text'].strip())\n")
    out = _run([str(py), "-c", code], env=env, cwd=work).stdout.strip().splitlines()[-1]
    assert Path(out).is_relative_to(purelib), out
