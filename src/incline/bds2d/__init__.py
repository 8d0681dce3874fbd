"""2D stochastic model: a disk going down a random line of fixed disks (after Batrouni, Dippel, Samson).

Public: Line, RegularLine, Params, run_batch, trace, profile.

This is a *reconstruction*. The original text (G. G. Batrouni, S. Dippel, L. Samson, PRE 53, 6496
(1996)) is not available to us; docs/bds2d_reconstruction.md states the model we implement and every
choice that the description leaves open. Units are SI, angles in degrees; the frame is the line's:
x downhill along the line, z normal to it, gravity g (sin θ, -cos θ).

The package, by physics:
  params    Params: restitution, friction, gravity, the contact threshold and the run's limits
  line      the random line of disks (uniform radii, uniform random spacings at a fixed coverage)
  envelope  the profile the disk's centre runs on (arcs and flats) and its basins
  flight    free flight on exact parabolas and its next contact (quartic roots)
  contact   sliding on arcs and flats (elliptic-integral times), and the collision rule
  state     the disk's state between events, and the error codes
  kernel    one disk's event loop with the stop test; the parallel loop over a batch
  api       run_batch, trace, profile

Geometry. The line's grains are disks resting on a flat base (centre height = radius r). The moving
disk (radius R = D/2) starts on the launch sheet, a flat at the mean grain-top height h_s = r_min + r_max
covering x < 0, whose edge (0, h_s) is a corner the disk rolls over. Its centre stays above the
*profile*: the upper envelope of the circles of radius R + r around the grains, of the sheet, and of the
base (reached only through gaps wider than the disk).

Dynamics (event driven, no time step). Between contacts the centre flies on the exact parabola; the
next contact is the first root of |P(t) - C|² = (R + r)² over the pieces the flight passes. A collision
reverses the normal velocity times e_n; the tangential velocity loses at most μ (1 + e_n) |v_n|
(rotation ignored, as in the paper; μ = 0 disables it). If the outgoing normal speed is below
v_contact the disk stays in contact and slides without friction along the arc of the grain it touches,
ψ̈ = g sin(ψ + θ)/ρ with ρ = R + r, exactly (closed-form elliptic integrals). On the arc it detaches
when the normal force vanishes, it turns back where ψ̇ = 0, and at the arc's end it meets the next grain.

Trapping. Energy only leaves at collisions, so a disk whose energy (kinetic plus g × height) is
below both rims of the basin it is in can never leave it, and the valley's corner is the only rest
point inside: it is trapped there, at once (at θ = 0 a disk at rest on a level flat, where every point is
a rest point, stays where it is). The energy it would lose in the remaining, ever smaller
bounces is booked as dissipated, and its stop_time is the time of that collision (a slight
underestimate of the time to rest). A disk reaching the line's end (x = length) has escaped
(censored); t_max and max_events end a run as a timeout. Dissipated energy (per unit mass) is
accumulated at every collision, and at the contact cut-off, so that the gravitational work equals
ΔKE + dissipated energy to round-off.
"""
from .api import profile, run_batch, trace
from .line import Line, RegularLine
from .params import Params

__all__ = ["Line", "RegularLine", "Params", "run_batch", "trace", "profile"]
