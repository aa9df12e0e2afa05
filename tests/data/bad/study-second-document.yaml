name: bad study
base: baseline
set: {run.duration: "1 s"}
grid:
  track.spiral_length: ["50 ft", "150 ft"]
threads: 1
---
grid:
  run.speed: ["40 ft/s", "60 ft/s"]
