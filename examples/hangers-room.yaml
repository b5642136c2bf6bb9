# A small plant room: two water pipes (0.1 and 0.2 m), a heating pipe and a sprinkler network of three heads,
# under a beam and past a column. Used by `make demo-order` (hangers, bill of materials) and its README picture.
format: pipetool/scene-1
name: hangers-room
cell: 0.1
room:
- 6.0
- 4.0
- 2.5
supports:
- beam
- column
- wall
- ceiling
obstacles:
- kind: column
  min:
  - 2.5
  - 1.0
  - 0.0
  max:
  - 2.9
  - 1.4
  - 2.5
- kind: beam
  min:
  - 0.0
  - 2.4
  - 2.2
  max:
  - 6.0
  - 2.6
  - 2.5
pipes:
- id: w1
  start:
  - 0.0
  - 1.15
  - 1.95
  end:
  - 6.0
  - 0.55
  - 1.95
  system: water
- id: w2
  start:
  - 0.0
  - 3.25
  - 1.95
  end:
  - 6.0
  - 3.55
  - 1.55
  system: water
  diameter: 0.2
- id: h1
  start:
  - 0.0
  - 0.35
  - 1.55
  end:
  - 6.0
  - 1.95
  - 1.55
  system: heating
- id: s1
  start:
  - 3.05
  - 0.0
  - 2.05
  ends:
  - - 3.05
    - 4.0
    - 2.05
  - - 6.0
    - 3.05
    - 2.05
  - - 0.0
    - 2.05
    - 2.15
  system: sprinkler
