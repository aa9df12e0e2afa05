! *************************************************
! ***        SIMPACK Rail-Wheel Profile         ***
! *************************************************
! File Name      : MBench_S1002_v3.prw
! Creation Date  : 2011-03-11 11:19:17

! *************************************************
! ***               Header Data                 ***
! *************************************************
  header.begin
    versoin       =  1                       ! Version flag
    type          =  1                       ! 0=rail profile, 1=wheel profile
  header.end

! *************************************************
! ***    Processing Data and Profile Points     ***
! *************************************************
  spline.begin
    approx.smooth  = +0.000000000000000e+00   ! Approximation smoothing value
    file           = 'S1002_v3.whe.txt'                      ! Original data file
    file.mtime     =  0                       ! Time of last modification in seconds since (00:00:00 1970-01-01 UTC)
    comment        = 'S1002 wheel profile v3 for Manchester Contact Benchmark'                      ! Comment
    type           =  0                       ! Original data file type
    point.dist.min = +0.000000000000000e+00   ! 1: Minimum point distance... (in lengths unit)
    shift.y        = +0.000000000000000e+00   ! 2: y shift of data ......... (in lengths unit)
    shift.z        = +0.000000000000000e+00   ! 2: z shift of data ......... (in lengths unit)
    rotate         = +0.000000000000000e+00   ! 3: Rotation angle about x .. (in angles unit)
    bound.y.min    = +1.000000000000000e+00   ! 4: y boundary min .......... (in lengths unit)
    bound.y.max    = +0.000000000000000e+00   ! 4: y boundary max .......... (in lengths unit)
    bound.z.min    = +1.000000000000000e+00   ! 4: z boundary min .......... (in lengths unit)
    bound.z.max    = +0.000000000000000e+00   ! 4: z boundary max .......... (in lengths unit)
    mirror.y       =  1                       ! 5: y mirror mode (0=no mirroring; 1=mirrored)
    mirror.z       =  0                       ! 5: z mirror mode (0=no mirroring; 1=mirrored)
    inversion      =  1                       ! 6: Inversion of data order (0=no inversion; 1=inversion)
!   units.len      = 'mm'                      ! 7: Unit name for lengths
!   units.ang      = 'rad'                    ! 7: Unit name for angles
    units.len.f    = +1.000000000000000e+03   ! 7: Unit factor for lengths (l[User] / l[m])
    units.ang.f    = +1.000000000000000e+00   ! 7: Unit factor for angles (a[User] / a[rad])
    point.begin
    ! 
    ! y value (lengths unit)  z value (lengths unit)    weight (default=1.0)
    ! ----------------------  ----------------------  ----------------------
!7.0000000E+01	9.5192593E+00
6.9612628E+01	1.3485642E+01
6.9225256E+01	1.5101756E+01
6.8837884E+01	1.6323393E+01
6.8450512E+01	1.7337705E+01
6.8063140E+01	1.8217525E+01
6.7675768E+01	1.9000370E+01
6.7288396E+01	1.9708615E+01
6.6901024E+01	2.0356896E+01
6.6513652E+01	2.0955414E+01
6.6126280E+01	2.1511624E+01
6.5738908E+01	2.2031168E+01
6.5351536E+01	2.2518444E+01
6.4964164E+01	2.2976957E+01
6.4576792E+01	2.3409556E+01
6.4189420E+01	2.3818593E+01
6.3802048E+01	2.4206036E+01
6.3414676E+01	2.4573554E+01
6.3027304E+01	2.4922572E+01
6.2639932E+01	2.5253725E+01
6.2252560E+01	2.5560354E+01
6.1865188E+01	2.5842215E+01
6.1477816E+01	2.6101381E+01
6.1090444E+01	2.6339559E+01
6.0703072E+01	2.6558171E+01
6.0315700E+01	2.6758407E+01
5.9928328E+01	2.6941279E+01
5.9540957E+01	2.7107642E+01
5.9153585E+01	2.7258230E+01
5.8766213E+01	2.7393667E+01
5.8378841E+01	2.7514488E+01
5.7991469E+01	2.7621150E+01
5.7604097E+01	2.7714038E+01
5.7216725E+01	2.7793478E+01
5.6829353E+01	2.7859742E+01
5.6441981E+01	2.7913047E+01
5.6054609E+01	2.7953569E+01
    point.end
  spline.end

! *************************************************
! ***                 E n d                     ***
! *************************************************

