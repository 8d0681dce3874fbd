"""The force evaluation of a dem3d step in two phases, each a composition of the named pieces of
step.py, events.py and ledger.py (docs/kernel.md lists every piece); kernel.run_ball calls them in turn:
  find_contacts   the listed grains the ball overlaps, the flat base and the launch sheet;
  contact_forces  per contact: its springs carried over, its force and torques, its ledger charges,
                  the static hold's test, its springs kept for the next step, its event if it is new.
The state travels as tuples of scalars (a tuple lives in registers): h and u are the half-step and
the predicted velocities (v, ω); layout's Tally and Rows count what the run has done and written.
"""
from numba import njit

from incline.dem3d import events as ev
from incline.dem3d import ledger as lg
from incline.dem3d import step as st
from incline.dem3d.layout import BASE, MAXC, SHEET


@njit(cache=True, inline="always")
def find_contacts(s, pos, R, reduced, nl, lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, cid, clv):
    """The contacts at the new position, written into the contact arrays (MAXC long): the listed grains,
    the base, the sheet (its edge a line contact; lever 0: no rolling resistance). Returns (their number,
    on the sheet, too many: as many as the arrays hold, or more). The arrays' room is read after the
    walls' writes, on every path: that last use keeps their refcounts out of the step loop, where a last
    use in a branch would not (docs/kernel.md)."""
    px, py, pz = pos
    nn = st.grain_contacts(px, py, pz, R, reduced, nl, lx, ly, lz, lr, lid, cnx, cny, cnz, cdl, cid, clv)
    too_many = nn > MAXC
    nn = min(nn, MAXC)
    on_base, on_sheet, snx, snz, sdl = st.wall_contacts(px, pz, R, s.top, s.sheet, nn)
    if on_base:
        st.put_contact(cnx, cny, cnz, cdl, cid, clv, nn, 0.0, 0.0, 1.0, R - pz, BASE, R)
        nn += 1
    if on_sheet:
        st.put_contact(cnx, cny, cnz, cdl, cid, clv, nn, snx, 0.0, snz, sdl, SHEET, 0.0)
        nn += 1
    room = min(cnx.size, cny.size, cnz.size, cdl.size, cid.size, clv.size)
    return nn, on_sheet, too_many or nn >= room


@njit(cache=True, inline="always")
def contact_forces(s, rolling, hold_need, nn, nl, n_old, old, new, u, h, dts, t, px, cid, cdl, cnx, cny, cnz, clv,
                   tab_id, tab_xi, events, touched, book, worst_id, tally, rows):
    """Every contact's force and torques, from the springs it carries over from the last step (slot old of
    the spring tables; its springs go to slot new); with the ledger on (touched not None), its charges,
    and the stored energy of the contacts that ended. Returns (the summed force and torques, the worst
    overlap and its partner, whether the static hold still holds, book, tally, rows)."""
    total, worst = st.no_forces(), 0.0
    still = nn == n_old    # a contact made or lost is no static hold
    if touched is not None:
        book, tally = lg.fresh_book(book), ev.count_listed(tally, nn, nl)
    for c in range(nn):
        pid, delta, ncx, ncy, ncz, lever = cid[c], cdl[c], cnx[c], cny[c], cnz[c], clv[c]
        q = st.carried_slot(tab_id, old, n_old, pid, c)
        if delta > worst:
            worst, worst_id = delta, pid
        forces = st.one_contact(s, rolling, ncx, ncy, ncz, delta, lever, q < 0, u, h,
                                st.carried_springs(tab_xi, old, q), dts)
        total = st.add_forces(total, forces)
        if touched is not None:
            book = lg.charge_one(book, touched, tab_xi, old, new, q, c, pid, s, rolling, delta, ncx, ncy, ncz,
                                 forces)
        if hold_need > 0 and still:
            still = not st.mobilised(s, ncx, ncy, ncz, lever, q < 0, forces)
        st.keep_springs(tab_id, tab_xi, new, c, pid, forces)
        if q < 0:
            row, tally, rows = ev.contact_begins(tally, rows, events.shape[0], pid)
            if row >= 0:
                ev.put_row(events, row, t, px, pid)
    if touched is not None:
        book = lg.charge_ended(book, tab_xi, old, n_old)
    return total, worst, worst_id, still, book, tally, rows
