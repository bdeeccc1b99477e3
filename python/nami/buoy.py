"""nami.buoy: see help(nami.buoy) for the functions and classes, each documented with its units."""
from ._core.buoy import *  # noqa: F401,F403
from ._core import buoy as _compiled

__doc__ = _compiled.__doc__
__all__ = [name for name in dir(_compiled) if not name.startswith("_")]
