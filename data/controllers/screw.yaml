# The screw law (eq. A2, docs/control.md) with the tuned gains of data/controllers/analytic.yaml:
# the whole gained error scaled to the wheel limit at once, every wheel driving while it steers.
# serl tune from law: screw finds lower heading gains (9.88, 8.43 /s on tune20), slower on test200
# (3.125 s against 3.100 s): its cost prices the heading A2 leaves at the tolerance's edge.
position_gain_per_s: 10
heading_gain_per_s: 9.9994999999999994
law: screw
