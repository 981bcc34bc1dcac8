"""Shared fixtures: the built FMUs and a low-level master that captures log messages."""

import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"
sys.path.insert(0, str(ROOT / "examples"))

from cosim import Slave  # noqa: E402


def fmu_path(name: str) -> pathlib.Path:
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build the FMUs first with scripts/build-fmus")
    return path


class Master(Slave):
    """A Slave of the built FMU called `name` (of its Model Exchange interface with
    `model_exchange`)."""

    def __init__(self, name: str, instance_name: str = "instance", model_exchange: bool = False):
        super().__init__(fmu_path(name), instance_name, model_exchange)


@pytest.fixture
def master():
    """A factory of Masters that are freed after the test."""
    created = []

    def make(name="InputShaper", instance_name="instance"):
        m = Master(name, instance_name)
        created.append(m)
        return m

    yield make
    for m in created:
        m.close()
