"""Collects the error and warning texts a VTK object emits, for the Python and pvpython tests
(observers keep them off the console)."""
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand


class Messages:
    def __init__(self, algorithm):
        self.errors, self.warnings = [], []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)
        algorithm.AddObserver(vtkCommand.WarningEvent, self.on_warning)

    @calldata_type(VTK_STRING)
    def on_error(self, caller, event, text):
        self.errors.append(text.strip())

    @calldata_type(VTK_STRING)
    def on_warning(self, caller, event, text):
        self.warnings.append(text.strip())

    def clear(self):
        self.errors.clear()
        self.warnings.clear()
