"""The built archives: layout, exported symbols, imported DLLs and GUID stability of each
FMU, for every platform it carries (linux64 and win64)."""

import re
import subprocess
import zipfile

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import ROOT, fmu_path

FMUS = ["InputShaper", "OverheadCrane", "MotionProfile"]

# FMI 2.0 (fmi2Functions.h): the functions common to both interface types, then those of
# co-simulation and of Model Exchange. Every FMU exports all of them (one export macro;
# InputShaper refuses to be instantiated for Model Exchange), and nothing else.
COMMON = """
    GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment
    EnterInitializationMode ExitInitializationMode Terminate Reset
    GetReal GetInteger GetBoolean GetString SetReal SetInteger SetBoolean SetString
    GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate
    DeSerializeFMUstate GetDirectionalDerivative
"""
CO_SIMULATION = """
    SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep
    GetStatus GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus
"""
MODEL_EXCHANGE = """
    EnterEventMode NewDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep
    SetTime SetContinuousStates GetDerivatives GetEventIndicators GetContinuousStates
    GetNominalsOfContinuousStates
"""
FMI2_FUNCTIONS = {"fmi2" + name for name in (COMMON + CO_SIMULATION + MODEL_EXCHANGE).split()}


PLATFORMS = {"linux64": "so", "win64": "dll"}


def library(name, platform):
    return f"binaries/{platform}/{name}.{PLATFORMS[platform]}"


@pytest.mark.parametrize("name", FMUS)
def test_archive_holds_exactly_the_description_one_library_per_platform_and_the_documentation(name):
    with zipfile.ZipFile(fmu_path(name)) as z:
        names = z.namelist()
        libraries = [library(name, p) for p in PLATFORMS]
        assert sorted(names) == sorted(["modelDescription.xml", *libraries, "documentation/index.html"])
        assert not any("\\" in n for n in names)
        assert f'modelIdentifier="{name}"' in z.read("modelDescription.xml").decode()
        elf = z.read(library(name, "linux64"))[:20]
        pe = z.read(library(name, "win64"))
        documentation = z.read("documentation/index.html").decode()
    # ELF, 64-bit, little endian, a shared object (ET_DYN) for x86-64: what linux64 means.
    assert elf[:4] == b"\x7fELF" and elf[4] == 2 and elf[5] == 1
    assert int.from_bytes(elf[16:18], "little") == 3 and int.from_bytes(elf[18:20], "little") == 62
    # PE (MZ stub, then "PE\0\0" at e_lfanew), machine x86-64 (0x8664), a DLL
    # (IMAGE_FILE_DLL, 0x2000 in the characteristics): what win64 means.
    pe_offset = int.from_bytes(pe[0x3C:0x40], "little")
    assert pe[:2] == b"MZ" and pe[pe_offset : pe_offset + 4] == b"PE\0\0"
    assert int.from_bytes(pe[pe_offset + 4 : pe_offset + 6], "little") == 0x8664
    assert int.from_bytes(pe[pe_offset + 22 : pe_offset + 24], "little") & 0x2000
    # The documentation lists the platforms the archive carries.
    for platform in PLATFORMS:
        assert f"<li>{platform}: <code>{library(name, platform)}</code></li>" in documentation


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_validates_the_fmu_and_sees_both_platforms(name):
    assert validate_fmu(str(fmu_path(name))) == []
    from fmpy import supported_platforms

    assert set(supported_platforms(str(fmu_path(name)))) >= set(PLATFORMS)


def elf_exports(path, nm="nm"):
    """The dynamic symbols an ELF library defines (`nm` of its architecture)."""
    listing = subprocess.run(
        [nm, "-D", "--defined-only", path], check=True, capture_output=True, text=True
    ).stdout
    return {line.split()[-1] for line in listing.splitlines() if line.strip()}


def pe_tables(path):
    """The exported names and imported DLLs of a PE file, from mingw's objdump."""
    listing = subprocess.run(
        ["x86_64-w64-mingw32-objdump", "-p", path], check=True, capture_output=True, text=True
    ).stdout
    imports = {m.lower() for m in re.findall(r"^\s*DLL Name: (\S+)$", listing, re.M)}
    names = listing.split("[Ordinal/Name Pointer] Table", 1)[1]
    exports = set(re.findall(r"^\s*\[\s*\d+\] (\S+)$", names.split("\n\n", 1)[0], re.M))
    return exports, imports


@pytest.mark.parametrize("platform", PLATFORMS)
@pytest.mark.parametrize("name", FMUS)
def test_library_exports_exactly_the_fmi2_functions(name, platform, tmp_path):
    assert len(FMI2_FUNCTIONS) == 44
    with zipfile.ZipFile(fmu_path(name)) as z:
        path = z.extract(library(name, platform), tmp_path)
    symbols = elf_exports(path) if platform == "linux64" else pe_tables(path)[0]
    assert symbols - FMI2_FUNCTIONS == set(), "exported beyond FMI 2.0"
    assert FMI2_FUNCTIONS - symbols == set(), "FMI 2.0 functions missing"


# DLLs that every 64-bit Windows 10 and 11 has in system32 (the api-ms-win-* names are
# API sets the loader resolves itself). A mingw runtime DLL (libgcc_s_seh-1.dll,
# libwinpthread-1.dll, libstdc++-6.dll) would have to ship next to the FMU's DLL and is
# not allowed.
WINDOWS_10_SYSTEM_DLLS = {
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
}


@pytest.mark.parametrize("name", FMUS)
def test_the_dll_needs_only_dlls_that_every_windows_10_has(name, tmp_path):
    with zipfile.ZipFile(fmu_path(name)) as z:
        path = z.extract(library(name, "win64"), tmp_path)
    imports = pe_tables(path)[1]
    assert "kernel32.dll" in imports  # the listing was read
    assert imports - WINDOWS_10_SYSTEM_DLLS == set(), "imports a DLL Windows does not ship"


def fnv1a_128(data):
    h = 0x6C62272E07BB014262B821756295C58D
    for byte in data:
        h = ((h ^ byte) * 0x0000000001000000000000000000013B) % (1 << 128)
    return h


@pytest.mark.parametrize("name", FMUS)
def test_guid_is_the_checked_in_one_and_a_hash_of_the_description(name):
    with zipfile.ZipFile(fmu_path(name)) as z:
        built = z.read("modelDescription.xml")
    assert built == (ROOT / "modelDescription" / f"{name}.xml").read_bytes()
    # The GUID is FNV-1a (128 bit) of the description written with guid="": the same
    # interface always gives the same GUID, and any change to it a new one.
    guid = re.search(rb'guid="(\{[0-9a-f-]{36}\})"', built).group(1)
    digits = f"{fnv1a_128(built.replace(guid, b'', 1)):032x}"
    parts = [digits[0:8], digits[8:12], digits[12:16], digits[16:20], digits[20:32]]
    assert guid.decode() == "{" + "-".join(parts) + "}"


@pytest.mark.parametrize("name", FMUS)
def test_archive_contents_do_not_depend_on_the_build(name):
    """Fixed timestamps and nothing from the build machine: building twice gives the same
    description and documentation bytes."""
    with zipfile.ZipFile(fmu_path(name)) as z:
        assert {info.date_time for info in z.infolist()} == {(1980, 1, 1, 0, 0, 0)}
        documentation = z.read("documentation/index.html").decode()
        text = documentation + z.read("modelDescription.xml").decode()
    # The documentation is written from the interface: one row per variable.
    for v in read_model_description(str(fmu_path(name))).modelVariables:
        assert f"<code>{v.name}</code>" in documentation
    assert str(ROOT) not in text and "generationDateAndTime" not in text
    assert not re.search(r"20\d\d-\d\d-\d\d", text)
