format: pipetool/scene-1
name: room_0019
cell: 0.1
room: [6.5, 9.0, 4.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 4.0]
- kind: column
  min: [0.0, 8.5, 0.0]
  max: [0.5, 9.0, 4.0]
- kind: column
  min: [0.0, 3.8, 0.0]
  max: [0.5, 4.3, 4.0]
- kind: column
  min: [6.0, 0.0, 0.0]
  max: [6.5, 0.5, 4.0]
- kind: column
  min: [6.0, 8.5, 0.0]
  max: [6.5, 9.0, 4.0]
- kind: column
  min: [6.0, 3.8, 0.0]
  max: [6.5, 4.3, 4.0]
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [6.5, 0.3, 4.0]
  role: main
- kind: beam
  min: [0.0, 8.7, 3.3]
  max: [6.5, 9.0, 4.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.3]
  max: [0.3, 9.0, 4.0]
  role: main
- kind: beam
  min: [6.2, 0.0, 3.3]
  max: [6.5, 9.0, 4.0]
  role: main
- kind: beam
  min: [0.0, 3.9, 3.3]
  max: [6.5, 4.2, 4.0]
  role: main
- kind: beam
  min: [2.9, 0.0, 3.7]
  max: [3.1, 9.0, 4.0]
  role: secondary
pipes:
- id: p1
  start: [2.65, 9.0, 0.45]
  end: [0.85, 0.0, 0.65]
  diameter: 0.1
