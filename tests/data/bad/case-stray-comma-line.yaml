# yaml-cpp 0.7 reads endless empty documents from text that starts with ", " (fuzz_case_yaml
# found it in the catalog baseline cut after its first comment line: 5 GB in 15 s).
, all bodies centred.
name: stray comma
