! *************************************************
! ***        SIMPACK Rail-Wheel Profile         ***
! *************************************************
! File Name      : MBench_S1002_v3.prw
! Creation Date  : 2011-03-11 11:19:17

! *************************************************
! ***               Header Data                 ***
! *************************************************
  header.begin
    version       =  1                       ! Version flag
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