"""The dem3d kernel's shared structures and codes: Setup (the run's constants, a namedtuple of scalars
built by api.setup), the counters a run carries (Tally, Rows, Flight: namedtuples of scalars, which live
in registers), RESULT (the record each ball writes at its end, a numpy structured dtype), and the
numbers that name a contact's partner, the energy ledger's channels, a ball's status and its error.
"""
import collections

import numpy as np

Setup = collections.namedtuple("Setup", [
    "dt", "R", "mass", "inertia", "gx", "gy", "gz",            # the ball and gravity
    "k", "eta", "kt", "etat", "mu", "law", "clip",             # the contact law (contact.py)
    "mu_roll", "kr0", "cr0", "lever",                          # rolling resistance
    "top", "sheet", "plane_length", "overlap_max",             # the walls and the strip
    "skin", "rmax", "zgmax", "width", "x0", "cx", "cy", "nx", "ny", "list_cap",   # the grid
    "v_stop", "t_rest", "t_hold", "n_max", "sample_every", "stop_rule", "jumps",  # the run
    "flight_min",                                              # the shortest flight the statistics count
])

# what the ball has done so far: collisions, steps by kind, jumps, list builds, and (ledger on) the
# contacts and listed grains summed over evaluations
Tally = collections.namedtuple("Tally", [
    "collisions", "air_steps", "contact_steps", "free_steps", "jumps", "jumped_steps", "list_builds",
    "contacts", "listed",
])
# the rows written so far into the samples, events and flights tables, the step of the next sample,
# and whether a table ran out of rows
Rows = collections.namedtuple("Rows", ["samples", "next_sample", "events", "flights", "overflow"])
# the last takeoff, and the flights of at least flight_min: their number and summed x length
Flight = collections.namedtuple("Flight", ["takeoff_t", "takeoff_x", "n_long", "long_length"])

RESULT = np.dtype([
    ("status", np.int64), ("steps", np.int64), ("rest_steps", np.int64), ("error", np.int64),
    ("n_collisions", np.int64), ("air_steps", np.int64), ("contact_steps", np.int64),
    ("free_steps", np.int64), ("jumps", np.int64), ("jumped_steps", np.int64), ("list_builds", np.int64),
    ("n_samples", np.int64), ("n_events", np.int64), ("n_flights", np.int64), ("overflow", np.int64),
    ("contacts_at_end", np.int64), ("contacts", np.int64), ("listed", np.int64),   # over evaluations, ledger on
    ("x", np.float64), ("y", np.float64), ("z", np.float64), ("error_value", np.float64),
    ("error_partner", np.float64), ("takeoff_x", np.float64),
    # the energy ledger (J) and flight statistics; ledger.py says how they close
    ("kinetic_start", np.float64), ("kinetic_end", np.float64), ("gravity_work", np.float64),
    ("elastic_start", np.float64), ("elastic_end", np.float64),
    ("loss_normal_dashpot", np.float64), ("loss_tangential_dashpot", np.float64), ("loss_sliding", np.float64),
    ("loss_rolling_friction", np.float64), ("loss_rolling_dashpot", np.float64),
    ("kinetic_off_sheet", np.float64), ("x_off_sheet", np.float64), ("z_off_sheet", np.float64),
    ("n_flights_long", np.int64), ("flight_long_length", np.float64), ("n_grains_touched", np.int64),
])

MAXC = 16  # the contact arrays' length: a ball holds up to MAXC - 1 contacts, MAXC or more is an error
# the energy ledger's dissipative channels (ledger.py)
NORMAL_DASHPOT, TANGENTIAL_DASHPOT, SLIDING, ROLLING_FRICTION, ROLLING_DASHPOT = range(5)
N_CHANNELS = 5
LEVER_BALL, LEVER_REDUCED = 0, 1
ST_TRAPPED, ST_ESCAPED, ST_TIMEOUT, ST_ERROR = 0, 1, 2, 3
ERR_NONE, ERR_NAN, ERR_OVERLAP, ERR_LIST, ERR_CONTACTS = 0, 1, 2, 3, 4
BASE, SHEET = -1, -2     # a contact's partner: a grain's index, or one of these
NEVER = 1 << 60          # steps to an event that cannot happen
