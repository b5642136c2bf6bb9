format: pipetool/scene-1
name: room_0020
cell: 0.1
room: [7.0, 9.1, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 4.0]
- kind: column
  min: [0.0, 8.5, 0.0]
  max: [0.6, 9.1, 4.0]
- kind: column
  min: [0.0, 3.9, 0.0]
  max: [0.6, 4.5, 4.0]
- kind: column
  min: [6.4, 0.0, 0.0]
  max: [7.0, 0.6, 4.0]
- kind: column
  min: [6.4, 8.5, 0.0]
  max: [7.0, 9.1, 4.0]
- kind: column
  min: [6.4, 3.9, 0.0]
  max: [7.0, 4.5, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [7.0, 0.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 8.8, 3.2]
  max: [7.0, 9.1, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.3, 9.1, 4.0]
  role: main
- kind: beam
  min: [6.7, 0.0, 3.2]
  max: [7.0, 9.1, 4.0]
  role: main
- kind: beam
  min: [0.0, 4.1, 3.2]
  max: [7.0, 4.4, 4.0]
  role: main
- kind: beam
  min: [0.0, 3.3, 3.4]
  max: [7.0, 3.5, 4.0]
  role: secondary
- kind: beam
  min: [0.0, 6.2, 3.4]
  max: [7.0, 6.4, 4.0]
  role: secondary
pipes:
- id: p1
  start: [7.0, 1.45, 2.45]
  end: [6.15, 0.0, 0.25]
  diameter: 0.1
