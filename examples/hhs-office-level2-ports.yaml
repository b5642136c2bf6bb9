# Ten pipes across Level 2 of the HHS office model, in the model's coordinates (millimetres).
# Used by `make demo-ifc`; see the README's IFC section. Both drainage pipes fall at least 1 %.
coords: model
pipes:
- id: dra1
  start: [-12602.9, 5701.2, 6850.0]
  end: [53097.1, 10801.2, 5250.0]
  diameter: 0.15
  system: drainage
  min_slope: 0.01
- id: wat2
  start: [27747.1, -12848.8, 6750.0]
  end: [18947.1, 41051.2, 6750.0]
  diameter: 0.1
  system: water
- id: hea3
  start: [-12602.9, 2401.2, 6550.0]
  end: [53097.1, -2898.8, 6550.0]
  diameter: 0.1
  system: heating
  clearance: 0.05
- id: spr4
  start: [32047.1, -12848.8, 6850.0]
  end: [34747.1, 41051.2, 6850.0]
  diameter: 0.1
  system: sprinkler
- id: wat5
  start: [-12602.9, 11701.2, 6650.0]
  end: [53097.1, 8701.2, 6650.0]
  diameter: 0.1
  system: water
- id: dra6
  start: [15347.1, -12848.8, 6350.0]
  end: [15947.1, 41051.2, 5250.0]
  diameter: 0.1
  system: drainage
  min_slope: 0.01
- id: gas7
  start: [-12602.9, 22401.2, 6750.0]
  end: [53097.1, 18401.2, 6750.0]
  diameter: 0.1
  system: gas
- id: hea8
  start: [-6652.9, -12848.8, 6450.0]
  end: [-3352.9, 41051.2, 6450.0]
  diameter: 0.1
  system: heating
  clearance: 0.05
- id: cab9
  start: [-12602.9, 28401.2, 6850.0]
  end: [53097.1, 3301.2, 6850.0]
  diameter: 0.1
  system: cable
- id: wat10
  start: [29547.1, -12848.8, 6550.0]
  end: [32347.1, 41051.2, 6550.0]
  diameter: 0.2
  system: water
