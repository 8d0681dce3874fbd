"""Soft-sphere DEM of one steel ball on a fixed bed of grains (Dippel et al., PRE 54 6845, PRE 56 3645).

Public: Params, trace, run_batch, launch_state, contact_constants, rolling_constants,
effective_restitution, STATUS_NAMES, ROLL_LEVERS.
Units are SI; the frame is the plane's: x downhill, y across the slope (periodic with the bed's
width), z normal to the plane; gravity is g (sin θ, 0, -cos θ).

Contacts: the bed's grains (fixed spheres), the flat base z = 0, and the smooth launch sheet, a
half-plane at the grain-top height covering x < 0 whose edge (x = 0) acts as a line contact, so the
ball rolls over the edge as over a corner. The contact law (normal, tangential, rolling) is in
contact.py; the parameters in params.py; the bed's cell grid and neighbour list in grid.py; the time
stepper in kernel.py; the functions below in api.py.
"""
from incline.dem3d.api import STATUS_NAMES, launch_state, run_batch, trace
from incline.dem3d.contact import contact_constants, effective_restitution, rolling_constants
from incline.dem3d.params import ROLL_LEVERS, Params

__all__ = ["Params", "trace", "run_batch", "launch_state", "contact_constants", "rolling_constants",
           "effective_restitution", "STATUS_NAMES", "ROLL_LEVERS"]
