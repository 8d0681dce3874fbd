"""The moving disk's state between events, and the codes the kernel reports.

Public: Ball, FLIGHT, ARC, SLIDE, the error codes ERR_* and ERROR_REASONS. Statuses are incline.records'.
"""
from collections import namedtuple

FLIGHT, ARC, SLIDE = 0, 1, 2   # free flight, sliding on a grain's arc, sliding on a flat

# mode: FLIGHT, ARC or SLIDE; m: the profile piece it is on or over; (x, z, vx, vz): the centre (SI);
# (psi, om): the angle from the vertical of the arc's radius to the centre and its rate (ARC only)
Ball = namedtuple("Ball", "mode m x z vx vz psi om")

ERR_NONE, ERR_MAX_EVENTS, ERR_T_MAX, ERR_MISSED, ERR_ZENO, ERR_NAN, ERR_STUCK = range(7)
ERROR_REASONS = {
    ERR_MAX_EVENTS: "max_events reached",
    ERR_T_MAX: "t_max reached",
    ERR_MISSED: "flight left the profile (missed collision)",
    ERR_ZENO: "stuck in zero-time events",
    ERR_NAN: "non-finite state",
    ERR_STUCK: "at rest on an unstable top",
}
