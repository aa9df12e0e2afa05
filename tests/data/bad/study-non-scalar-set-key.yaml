name: bad study
base: baseline
set: {run.duration: "1 s", [track, curve]: "2 deg"}
grid:
  track.spiral_length: ["50 ft", "150 ft"]
