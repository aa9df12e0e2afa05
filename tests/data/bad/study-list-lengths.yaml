name: bad study
list:
  run.speed: ["40 ft/s", "50 ft/s"]
  track.spiral_length: ["0 ft"]
