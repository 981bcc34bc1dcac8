"""fmu-build's command line. `fmu-build merge` on the built FMUs: an FMU split into a linux64-only and a win64-only
archive (as if built on two machines) merges back into the original, which fmpy validates
and runs; inputs that are not builds of the same FMU, or carry a platform twice, are
refused with a message and no output is written. `--platforms` names what it does not
know."""

import re
import subprocess
import zipfile

import pytest
from fmpy import simulate_fmu, supported_platforms
from fmpy.validation import validate_fmu

from conftest import ROOT, fmu_path

FMU_BUILD = ROOT / "target" / "release" / "fmu-build"


def fmu_build(*args):
    if not FMU_BUILD.is_file():
        pytest.fail(f"{FMU_BUILD} is missing: build it with scripts/build-fmus")
    return subprocess.run([str(FMU_BUILD), *map(str, args)], capture_output=True, text=True)


def merge(*args):
    return fmu_build("merge", *args)


def only(source, platform, out):
    """A copy of `source` as a build for `platform` alone: without the binaries of the
    other platforms, and with a documentation page that lists only its own."""
    with zipfile.ZipFile(source) as z, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as w:
        for info in z.infolist():
            data = z.read(info.filename)
            if info.filename.startswith("binaries/") and not info.filename.startswith(f"binaries/{platform}/"):
                continue
            if info.filename == "documentation/index.html":
                page = data.decode()
                others = re.findall(r"<li>(\w+): <code>[^<]*</code></li>\n", page)
                assert set(others) == {"linux64", "win64"}
                page = re.sub(rf"<li>(?!{platform}:)\w+: <code>[^<]*</code></li>\n", "", page)
                data = page.encode()
            w.writestr(info, data)
    return out


def contents(path):
    with zipfile.ZipFile(path) as z:
        return {name: z.read(name) for name in z.namelist()}


def test_two_single_platform_builds_merge_into_the_original(tmp_path):
    original = fmu_path("InputShaper")
    linux = only(original, "linux64", tmp_path / "linux.fmu")
    windows = only(original, "win64", tmp_path / "windows.fmu")
    assert supported_platforms(str(linux)) == ["linux64"]
    assert b"binaries/win64" not in contents(linux)["documentation/index.html"]
    out = tmp_path / "InputShaper.fmu"
    done = merge(linux, windows, "-o", out)
    assert done.returncode == 0, done.stderr
    assert "platforms linux64, win64" in done.stdout
    # The same files with the same bytes, the documentation's platform list included.
    assert contents(out) == contents(original)
    assert validate_fmu(str(out)) == []
    result = simulate_fmu(str(out), stop_time=1.0, output_interval=0.1)
    assert len(result) == 11


def test_descriptions_that_differ_are_refused(tmp_path):
    linux = only(fmu_path("InputShaper"), "linux64", tmp_path / "shaper.fmu")
    windows = only(fmu_path("OverheadCrane"), "win64", tmp_path / "crane.fmu")
    out = tmp_path / "out.fmu"
    done = merge(linux, windows, "-o", out)
    assert done.returncode != 0
    assert "are not builds of the same FMU" in done.stderr and "GUID {" in done.stderr
    assert not out.exists()


def test_a_platform_in_two_inputs_is_refused(tmp_path):
    full = fmu_path("MotionProfile")
    linux = only(full, "linux64", tmp_path / "linux.fmu")
    out = tmp_path / "out.fmu"
    done = merge(full, linux, "-o", out)
    assert done.returncode != 0
    assert "platform linux64 is in both" in done.stderr
    assert not out.exists()


def test_usage_errors_say_what_is_wanted(tmp_path):
    done = merge(fmu_path("MotionProfile"), fmu_path("MotionProfile"))
    assert done.returncode != 0 and "-o" in done.stderr
    done = merge(tmp_path / "missing.fmu", fmu_path("MotionProfile"), "-o", tmp_path / "x.fmu")
    assert done.returncode != 0 and "missing.fmu" in done.stderr


def test_an_unknown_platform_is_named_with_the_known_ones():
    done = fmu_build("--platforms", "linux64,win32")
    assert done.returncode != 0
    assert "unknown platform 'win32'" in done.stderr
    assert "linux64, win64, aarch64-linux, darwin64" in done.stderr
