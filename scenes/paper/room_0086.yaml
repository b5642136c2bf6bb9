format: pipetool/scene-1
name: room_0086
cell: 0.1
room: [7.6, 9.2, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 4.0]
- kind: column
  min: [0.0, 8.8, 0.0]
  max: [0.4, 9.2, 4.0]
- kind: column
  min: [0.0, 4.1, 0.0]
  max: [0.4, 4.5, 4.0]
- kind: column
  min: [7.2, 0.0, 0.0]
  max: [7.6, 0.4, 4.0]
- kind: column
  min: [7.2, 8.8, 0.0]
  max: [7.6, 9.2, 4.0]
- kind: column
  min: [7.2, 4.1, 0.0]
  max: [7.6, 4.5, 4.0]
- kind: column
  min: [3.5, 0.0, 0.0]
  max: [3.9, 0.4, 4.0]
- kind: column
  min: [3.5, 8.8, 0.0]
  max: [3.9, 9.2, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [7.6, 0.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 8.9, 3.2]
  max: [7.6, 9.2, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.3, 9.2, 4.0]
  role: main
- kind: beam
  min: [7.3, 0.0, 3.2]
  max: [7.6, 9.2, 4.0]
  role: main
- kind: beam
  min: [3.6, 0.0, 3.2]
  max: [3.9, 9.2, 4.0]
  role: main
- kind: beam
  min: [0.0, 4.2, 3.2]
  max: [7.6, 4.5, 4.0]
  role: main
- kind: beam
  min: [3.5, 0.0, 3.4]
  max: [3.7, 9.2, 4.0]
  role: secondary
- kind: beam
  min: [6.1, 0.0, 3.4]
  max: [6.3, 9.2, 4.0]
  role: secondary
pipes:
- id: p1
  start: [0.45, 9.2, 0.25]
  end: [3.25, 0.0, 0.45]
  diameter: 0.1
