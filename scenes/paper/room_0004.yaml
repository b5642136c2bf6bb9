format: pipetool/scene-1
name: room_0004
cell: 0.1
room: [5.9, 8.6, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.6]
- kind: column
  min: [0.0, 8.1, 0.0]
  max: [0.5, 8.6, 3.6]
- kind: column
  min: [0.0, 4.1, 0.0]
  max: [0.5, 4.6, 3.6]
- kind: column
  min: [5.4, 0.0, 0.0]
  max: [5.9, 0.5, 3.6]
- kind: column
  min: [5.4, 8.1, 0.0]
  max: [5.9, 8.6, 3.6]
- kind: column
  min: [5.4, 4.1, 0.0]
  max: [5.9, 4.6, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [5.9, 0.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 8.3, 2.9]
  max: [5.9, 8.6, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.3, 8.6, 3.6]
  role: main
- kind: beam
  min: [5.6, 0.0, 2.9]
  max: [5.9, 8.6, 3.6]
  role: main
- kind: beam
  min: [0.0, 4.2, 2.9]
  max: [5.9, 4.5, 3.6]
  role: main
- kind: beam
  min: [2.6, 0.0, 3.2]
  max: [2.8, 8.6, 3.6]
  role: secondary
pipes:
- id: p1
  start: [0.0, 7.15, 2.05]
  end: [2.25, 0.0, 0.45]
  diameter: 0.1
