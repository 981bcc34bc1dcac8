"""A small co-simulation toolkit on fmpy's FMU2Slave (or FMU2Model, for Model Exchange):
one FMU instance with its log messages captured, values read and written by name. Used by
the paper's master and by the tests."""

import atexit
import pathlib
import shutil
import tempfile
from ctypes import byref

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException, calloc, free
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy


# fmpy's logger proxy (which formats the variadic message) keeps one Python logger for
# the whole process, so every Slave registers the same one, and the component environment
# (a number per Slave) routes each message to its Slave.
_SLAVES = {}


def _route(env, instance_name, status, category, message):
    slave = _SLAVES.get(env)
    if slave is not None:
        slave.messages.append((status, category.decode(), message.decode(), instance_name.decode()))


_ROUTE = fmi2CallbackLoggerTYPE(_route)

# Each FMU file is read and unpacked once per process and its folder shared by all its
# Slaves (instances of one FMU share its library anyway): (path, mtime, size) -> (model
# description, folder). The folders sit below one root, made here, so that worker
# processes forked from this one unpack below it too and one clean-up at exit removes all.
_UNPACKED = {}
_ROOT = tempfile.mkdtemp(prefix="cosim-")
atexit.register(shutil.rmtree, _ROOT, ignore_errors=True)


def _unpacked(path):
    """The model description and unpacked folder of the FMU at `path` (a changed file is
    unpacked again)."""
    stat = path.stat()
    key = (str(path.resolve()), stat.st_mtime_ns, stat.st_size)
    if key not in _UNPACKED:
        folder = extract(str(path), tempfile.mkdtemp(dir=_ROOT))
        _UNPACKED[key] = (read_model_description(str(path)), folder)
    return _UNPACKED[key]


class Slave:
    """One instance of the co-simulation FMU at `path` (with `model_exchange`, of its Model
    Exchange interface: `slave` is then fmpy's FMU2Model).

    `messages` collects (status, category, text, instance name) of every log call.
    """

    def __init__(self, path, instance_name="instance", model_exchange=False):
        self.path = pathlib.Path(path)
        self.description, self.directory = _unpacked(self.path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.vr = {name: v.valueReference for name, v in self.variables.items()}
        self.messages = []
        interface = (model_exchange and self.description.modelExchange) or self.description.coSimulation
        self.slave = (FMU2Model if model_exchange else FMU2Slave)(
            guid=self.description.guid,
            unzipDirectory=self.directory,
            modelIdentifier=interface.modelIdentifier,
            instanceName=instance_name,
        )
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _ROUTE
        self.callbacks.componentEnvironment = id(self)
        _SLAVES[id(self)] = self
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))

    def instantiate(self, logging_on=False):
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        return self

    def start(self, parameters=None, start_time=0.0, stop_time=None):
        """Instantiate, set `parameters` (name -> value) and initialize."""
        self.instantiate()
        self.slave.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.slave.enterInitializationMode()
        for name, value in (parameters or {}).items():
            self.set(name, value)
        self.slave.exitInitializationMode()
        return self

    def set(self, name, value):
        kind = self.variables[name].type
        if kind == "Real":
            self.slave.setReal([self.vr[name]], [float(value)])
        elif kind == "Boolean":
            self.slave.setBoolean([self.vr[name]], [bool(value)])
        else:
            self.slave.setInteger([self.vr[name]], [int(value)])

    def real(self, *names):
        values = self.slave.getReal([self.vr[n] for n in names])
        return values[0] if len(names) == 1 else values

    def integer(self, name):
        return self.slave.getInteger([self.vr[name]])[0]

    def boolean(self, name):
        return bool(self.slave.getBoolean([self.vr[name]])[0])

    def errors(self):
        """The messages logged with status fmi2Error or worse."""
        return [m for m in self.messages if m[0] >= 3]

    def close(self):
        try:
            self.slave.freeInstance()
        finally:
            _SLAVES.pop(id(self), None)


__all__ = ["Slave", "FMICallException"]
