name: bad study
base: baseline
set: {run.duration: "1 s", run.speed: fast}
grid:
  track.spiral_length: ["50 ft", "150 ft"]
threads: 1
