# Three more pipes for Level 2 of the HHS office model, in the model's coordinates (millimetres): with
# hhs-office-level2-ports.yaml, the scene `make demo-keep` routes with --keep, the demo's ten routes kept.
coords: model
pipes:
- id: wat11
  start: [-12602.9, 15001.2, 6650.0]
  end: [53097.1, 14001.2, 6650.0]
  diameter: 0.1
  system: water
- id: hea12
  start: [22047.1, -12848.8, 6550.0]
  end: [23047.1, 41051.2, 6550.0]
  diameter: 0.1
  system: heating
  clearance: 0.05
- id: spr13
  start: [-12602.9, -6898.8, 6750.0]
  end: [53097.1, -1898.8, 6750.0]
  diameter: 0.1
  system: sprinkler
