format: pipetool/scene-1
name: room_0023
cell: 0.1
room: [5.3, 9.8, 3.2]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.2]
- kind: column
  min: [0.0, 9.1, 0.0]
  max: [0.7, 9.8, 3.2]
- kind: column
  min: [0.0, 4.5, 0.0]
  max: [0.7, 5.2, 3.2]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.3, 0.7, 3.2]
- kind: column
  min: [4.6, 9.1, 0.0]
  max: [5.3, 9.8, 3.2]
- kind: column
  min: [4.6, 4.5, 0.0]
  max: [5.3, 5.2, 3.2]
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [5.3, 0.3, 3.2]
  role: main
- kind: beam
  min: [0.0, 9.5, 2.6]
  max: [5.3, 9.8, 3.2]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.6]
  max: [0.3, 9.8, 3.2]
  role: main
- kind: beam
  min: [5.0, 0.0, 2.6]
  max: [5.3, 9.8, 3.2]
  role: main
- kind: beam
  min: [0.0, 4.7, 2.6]
  max: [5.3, 5.0, 3.2]
  role: main
- kind: beam
  min: [2.5, 0.0, 2.8]
  max: [2.7, 9.8, 3.2]
  role: secondary
pipes:
- id: p1
  start: [4.55, 9.8, 1.35]
  end: [0.0, 6.15, 0.25]
  diameter: 0.1
