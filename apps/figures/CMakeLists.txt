# Reports and figures, rendered by gnuplot: a run's and a sweep's figures (the paper's Fig. 3-5),
# the comparison's pages, the calibration report.
serl_library(figures
  SOURCES gnuplot.cc run_figures.cc sweep_figures.cc comparison_figures.cc calibration_report.cc
  PUBLIC_DEPS serl::evaluation serl::io serl::kinematics_calibration)
