"""Every dependency installs as a wheel on Windows, macOS and Linux, Python 3.11 to 3.13 (issue 23).

For each dependency of pyproject.toml and what they need in turn (glcontext, multipledispatch),
the package index's file list (the Simple API's JSON, PEP 691: what pip reads) must have a
wheel whose tags fit each target, of a release at or above pyproject.toml's floor that admits
that Python (Requires-Python), as ``pip download --only-binary=:all: --platform P
--python-version V`` picks one: the newest such release is named in a failure. Asking the
index for the file names only (11 requests) takes seconds; pip download would fetch some
300 MB of wheels. Skipped only when no package index answers; nothing is cached.
"""

from __future__ import annotations

import json
import os
import tomllib
import urllib.error
import urllib.request
from importlib import metadata
from pathlib import Path

import pytest

packaging = pytest.importorskip("packaging")
from packaging import tags  # noqa: E402
from packaging.requirements import Requirement  # noqa: E402
from packaging.specifiers import SpecifierSet  # noqa: E402
from packaging.utils import canonicalize_name, parse_wheel_filename  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
INDEX = os.environ.get("PIP_INDEX_URL", "https://pypi.org/simple").rstrip("/")
PYTHONS = [(3, 11), (3, 12), (3, 13)]
MANYLINUX = [f"manylinux_2_{m}_x86_64" for m in range(28, 16, -1)] + ["manylinux2014_x86_64"]
TARGETS = {
    "win_amd64": ["win_amd64"],
    "macosx_arm64": list(tags.mac_platforms((14, 0), "arm64")),
    "macosx_x86_64": list(tags.mac_platforms((14, 0), "x86_64")),
    "manylinux_x86_64": MANYLINUX,
}


def _requirements() -> dict[str, Requirement]:
    """The dependencies and, as installed here, what each needs (no extras), by canonical name."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    todo = [Requirement(r) for r in project["dependencies"]]
    seen: dict[str, Requirement] = {}
    while todo:
        req = todo.pop(0)
        name = canonicalize_name(req.name)
        if name in seen:
            continue
        seen[name] = req
        try:
            requires = metadata.requires(name) or []
        except metadata.PackageNotFoundError:
            requires = []
        todo += [Requirement(r) for r in requires if "extra ==" not in r and "extra==" not in r]
    return dict(sorted(seen.items()))


def _files(name: str) -> list[str]:
    req = urllib.request.Request(f"{INDEX}/{name}/", headers={"Accept": "application/vnd.pypi.simple.v1+json"})
    with urllib.request.urlopen(req, timeout=30) as r:
        return [(f["filename"], f.get("requires-python") or "") for f in json.load(r)["files"] if not f.get("yanked")]


@pytest.fixture(scope="module")
def index_files():
    try:
        return {name: (req, _files(name)) for name, req in _requirements().items()}
    except (urllib.error.URLError, OSError, ValueError) as e:
        pytest.skip(f"no package index answers ({INDEX}: {e})")


def _supported(python: tuple[int, int], platforms: list[str]) -> set:
    abi = f"cp{python[0]}{python[1]}"
    return set(tags.cpython_tags(python, abis=[abi, "abi3", "none"], platforms=platforms)) | set(
        tags.compatible_tags(python, abi, platforms=platforms))


def _wheels(files, req: Requirement, python: tuple[int, int]):
    """(version, tags) of the wheels of releases ``req`` allows that admit ``python``."""
    out = []
    for name, requires_python in files:
        if not name.endswith(".whl"):
            continue
        _, version, _, wheel_tags = parse_wheel_filename(name)
        if version.is_prerelease or (req.specifier and version not in req.specifier):
            continue
        if requires_python and f"{python[0]}.{python[1]}" not in SpecifierSet(requires_python):
            continue
        out.append((version, wheel_tags))
    return out


#: Found by this test: imgui-bundle's last macOS x86_64 (Intel Mac) wheels are 1.92.5's; the tutor
#: needs 1.92.600 (RunnerParams.ini_disable) and its window tests 1.92.700 (immapp.testing).
INTEL_MAC = pytest.mark.xfail(strict=True, reason="imgui-bundle has no macOS x86_64 wheel after 1.92.5")


@pytest.mark.parametrize("target", [pytest.param(t, marks=INTEL_MAC) if t == "macosx_x86_64" else t for t in sorted(TARGETS)])
def test_every_dependency_has_a_wheel_for_python_311_to_313(index_files, target):
    missing, picked = [], []
    for name, (req, files) in index_files.items():
        for python in PYTHONS:
            ok = _supported(python, TARGETS[target])
            fits = [v for v, wheel_tags in _wheels(files, req, python) if wheel_tags & ok]
            if fits:
                picked.append(f"{name} {max(fits)} (Python {python[0]}.{python[1]})")
            else:
                missing.append(f"{req}: no wheel for Python {python[0]}.{python[1]} on {target}")
    print(f"{target}: " + ", ".join(picked))
    assert not missing, "\n".join(missing)


def test_the_check_tells_a_missing_wheel():
    """The check can fail: a file list with a Linux wheel only, or one below the floor."""
    files = [("moderngl-5.13.0-cp313-cp313-manylinux_2_17_x86_64.whl", ">=3.8"), ("moderngl-5.13.0.tar.gz", ">=3.8"),
             ("moderngl-5.7.0-cp313-cp313-win_amd64.whl", ">=3.8")]
    req = Requirement("moderngl>=5.8")
    fits = lambda python, target: [v for v, t in _wheels(files, req, python) if t & _supported(python, TARGETS[target])]  # noqa: E731
    assert [str(v) for v in fits((3, 13), "manylinux_x86_64")] == ["5.13.0"]
    assert fits((3, 13), "win_amd64") == [] and fits((3, 12), "manylinux_x86_64") == []
    assert _wheels([("numpy-2.5.5-cp311-cp311-win_amd64.whl", ">=3.12")], Requirement("numpy"), (3, 11)) == []
