# Analytic controller gains (eq. A1), from: serl tune --goals data/goals/tune20.csv --sim ode --robot data/robots/default.yaml
# cost 6.4472 s -> 5.4112 s over 20 goals in 40 evaluations
position_gain_per_s: 2.3005208143747953
heading_gain_per_s: 1.0963276452169073
