name: bad study
base: baseline
