format: pipetool/scene-1
name: room_0058
cell: 0.1
room: [8.9, 9.6, 3.0]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.0]
- kind: column
  min: [0.0, 9.1, 0.0]
  max: [0.5, 9.6, 3.0]
- kind: column
  min: [0.0, 4.1, 0.0]
  max: [0.5, 4.6, 3.0]
- kind: column
  min: [8.4, 0.0, 0.0]
  max: [8.9, 0.5, 3.0]
- kind: column
  min: [8.4, 9.1, 0.0]
  max: [8.9, 9.6, 3.0]
- kind: column
  min: [8.4, 4.1, 0.0]
  max: [8.9, 4.6, 3.0]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.1, 0.5, 3.0]
- kind: column
  min: [4.6, 9.1, 0.0]
  max: [5.1, 9.6, 3.0]
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [8.9, 0.4, 3.0]
  role: main
- kind: beam
  min: [0.0, 9.2, 2.4]
  max: [8.9, 9.6, 3.0]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [0.4, 9.6, 3.0]
  role: main
- kind: beam
  min: [8.5, 0.0, 2.4]
  max: [8.9, 9.6, 3.0]
  role: main
- kind: beam
  min: [4.6, 0.0, 2.4]
  max: [5.0, 9.6, 3.0]
  role: main
- kind: beam
  min: [0.0, 4.1, 2.4]
  max: [8.9, 4.5, 3.0]
  role: main
- kind: beam
  min: [3.0, 0.0, 2.6]
  max: [3.2, 9.6, 3.0]
  role: secondary
- kind: beam
  min: [5.8, 0.0, 2.6]
  max: [6.0, 9.6, 3.0]
  role: secondary
pipes:
- id: p1
  start: [8.05, 0.0, 2.05]
  end: [8.9, 5.75, 0.65]
  diameter: 0.1
