name: bad study
base: baseline
set: {run.duration: "1 s"}
grid:
  track.spiral_lenght: ["50 ft", "150 ft"]
