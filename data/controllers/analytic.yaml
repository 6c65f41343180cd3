# Analytic controller gains (eq. A1), from: serl tune --goals data/goals/tune20.csv --sim ode --robot data/robots/default.yaml
# cost 5.7419 s -> 3.7769 s over 20 goals in 52 evaluations
# (the tuner before its grid stage, until commit 7aed211; kept as the reference of serl compare
# and of the residual presets' base: docs/control.md "Tuning")
position_gain_per_s: 4.6940033052197032
heading_gain_per_s: 9.9513274219364298
