# Analytic controller gains (eq. A1), from: serl tune --goals data/goals/tune20.csv --sim ode --robot data/robots/default.yaml
# cost 5.7419 s -> 3.5165 s over 20 goals in 39 evaluations
position_gain_per_s: 10
heading_gain_per_s: 9.9994999999999994
