format: pipetool/scene-1
name: room_0009
cell: 0.1
room: [6.2, 6.8, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.4]
- kind: column
  min: [0.0, 6.4, 0.0]
  max: [0.4, 6.8, 3.4]
- kind: column
  min: [5.8, 0.0, 0.0]
  max: [6.2, 0.4, 3.4]
- kind: column
  min: [5.8, 6.4, 0.0]
  max: [6.2, 6.8, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [6.2, 0.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 6.4, 2.7]
  max: [6.2, 6.8, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.4, 6.8, 3.4]
  role: main
- kind: beam
  min: [5.8, 0.0, 2.7]
  max: [6.2, 6.8, 3.4]
  role: main
- kind: beam
  min: [2.7, 0.0, 3.1]
  max: [2.9, 6.8, 3.4]
  role: secondary
pipes:
- id: p1
  start: [6.2, 3.25, 0.45]
  end: [3.25, 6.8, 0.85]
  diameter: 0.1
