# Calibration of the four friction breakouts of the Coulomb truck (design/catalog/coulomb.yaml,
# thesis Table 2) to synthetic traces of its own curve entry: the 150 ft spiral into the
# 2.5 degree curve at 50 ft/s, 6 s, five channels sampled every 10 ms with Gaussian noise of
# 2 % of each channel's RMS (seed 1; synthetic/traces.csv, made by
# `truckopt synth design/catalog/coulomb.yaml --channels ... --noise 0.02 --seed 1`).
# Every start is 50 % off the truth (Table 2), alternately high and low; the bounds
# bracket Table 2's values by a factor 4 either way; `truth` (Table 2) is only reported. Regenerate with
# scripts/calibration_study.sh.
name: Coulomb truck friction breakouts from a curve entry
base: coulomb
parameters:
  - {name: F_Y0, path: vehicle.secondary.lateral_breakout, lower: "917 lbf", upper: "14676 lbf", start: "5503.5 lbf", truth: "3669 lbf"}
  - {name: F_Z0, path: vehicle.secondary.vertical_breakout, lower: "875 lbf", upper: "14000 lbf", start: "1750 lbf", truth: "3500 lbf"}
  - {name: T_W0, path: vehicle.secondary.warp_breakout, lower: "1172 lbf*ft", upper: "18748 lbf*ft", start: "7030.5 lbf*ft", truth: "4687 lbf*ft"}
  - {name: T_CP0, path: vehicle.secondary.centreplate_breakout, lower: "151.5 lbf*ft", upper: "2424 lbf*ft", start: "303 lbf*ft", truth: "606 lbf*ft"}
scenarios:
  - name: 2.5 degree curve entry at 50 ft/s
    trace: synthetic/traces.csv
    # DECIDED: the calibration is a check of the fit on the model's own traces, on the
    # catalog's elastic contact (since issue 19: issue 17 had kept the thesis's rigid table,
    # whose fit took minutes where the elastic contact's took most of an hour; on BDF the
    # elastic fit takes about 40 s, and a user calibrates on the contact they design with).
    # DECIDED (issue 19): the fit runs BDF at 1e-7, not the case's Dormand-Prince at 1e-6:
    # five times faster (19 s against 93 s a fit over the eight noise seeds), with the same
    # coverage (results/calibration/README.md). Central differences of 0.1 % divide the
    # integrator's noise by 1e-3: at BDF's default 3e-4 the fit did not move from its start,
    # and at 1e-6 the unseen F_Y0 came out "determined", its interval far from the truth.
    # The traces stay the case's own run (Dormand-Prince), so the fit also meets another
    # integrator's error, as a fit to a test would meet the model's.
    set: {run.integrator: bdf, run.bdf_relative_tolerance: 1e-7, run.bdf_displacement_tolerance: 1e-9,
          run.bdf_rate_tolerance: 1e-7}
fit: {loss: huber, loss_scale: 3, max_iterations: 40}
threads: 1
