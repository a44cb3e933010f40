"""The autopilot interface under its first name.

Other simulators drive the autopilots through ``from auvlib.autopilot import
make_autopilot``; that import keeps working. The module lives in
:mod:`auvlib.vehicle.autopilot`, and this name is the same module object, so
that an attribute set or patched through either name is seen through both.
"""

import sys

from .vehicle import autopilot as _autopilot

sys.modules[__name__] = _autopilot
