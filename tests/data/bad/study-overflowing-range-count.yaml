name: bad study
grid:
  track.spiral_length: {from: 0, to: 300, count: 1e30, unit: ft}
