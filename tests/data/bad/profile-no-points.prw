! A synthetic wheel profile in SIMPACK's spline format, written for the malformed-input
! corpus (not measured data).
  header.begin
    version       =  1
    type          =  1
  header.end
  spline.begin
    approx.smooth  = +0.000000000000000e+00
    units.len.f    = +1.000000000000000e+03
    units.ang.f    = +1.000000000000000e+00
    point.begin
    -6.000000000e+01  -3.000000000e+00
