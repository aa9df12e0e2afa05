name: bad study
base: baseline
set: {run.duration: "1 s"}
grid:
  run.speed: ["50 ft/s", "1e6 m/s"]
threads: 1
